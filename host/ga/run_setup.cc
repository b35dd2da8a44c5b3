#include "host/ga/run_setup.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/files.h"
#include "common/input_error.h"
#include "common/random.h"

namespace codi {

std::uint64_t StreamSeed(std::uint64_t seed, Stream s, std::uint64_t a, std::uint64_t b,
                         std::uint64_t c) {
  return DeriveSeed(DeriveSeed(DeriveSeed(DeriveSeed(seed, s), a), b), c);
}

std::uint64_t TrialNoiseSeed(std::uint64_t seed, int trial) {
  return StreamSeed(seed, kNoise, static_cast<std::uint64_t>(trial));
}

std::vector<LaneStart> TrialStarts(const robot::World& world, std::uint64_t seed, int trials) {
  std::vector<LaneStart> out;
  for (int t = 0; t < trials; ++t)
    out.push_back({TrialStart(world, seed, t), TrialNoiseSeed(seed, t), &world});
  return out;
}

int RandomSetOf(const EvolutionParams& p, int generation) {
  return p.random_every > 0 ? generation / p.random_every : 0;
}

std::uint64_t TrialSetSeed(std::uint64_t seed, int set) {
  return set == 0 ? seed : StreamSeed(seed, kTrialSet, static_cast<std::uint64_t>(set));
}

std::uint64_t RandomWorldSeed(std::uint64_t seed, int set, int k) {
  return StreamSeed(seed, kWorld, static_cast<std::uint64_t>(set), static_cast<std::uint64_t>(k));
}

namespace {

// Arena k of a set: shape k mod 4, the given widths and sizes, from `arena_seed`.
robot::World ArenaOfSet(std::uint64_t arena_seed, int k, const robot::RandomWorldOptions& arenas,
                        const std::string& name) {
  robot::RandomWorldOptions options = arenas;
  options.shape = static_cast<robot::ArenaShape>(1 + k % 4);
  return robot::ParseWorld(robot::RandomWorld(arena_seed, options).text, name);
}

}  // namespace

robot::World RunRandomWorld(std::uint64_t seed, int set, int k, const std::string& name,
                            const robot::RandomWorldOptions& arenas) {
  return ArenaOfSet(RandomWorldSeed(seed, set, k), k, arenas, name);
}

robot::World ValidationWorld(std::uint64_t seed, int k, const std::string& name,
                             const robot::RandomWorldOptions& arenas) {
  return ArenaOfSet(StreamSeed(seed, kValidationWorld, static_cast<std::uint64_t>(k)), k, arenas,
                    name);
}

std::uint64_t ValidationTrialSeed(std::uint64_t seed) {
  return StreamSeed(seed, kValidationTrial, 0);
}

robot::World ReadRunWorld(const std::string& path, std::string* digest) {
  const std::string text = ReadTextFile(path);
  if (digest) *digest = Digest(text);
  robot::World world = robot::ParseWorld(text, path);
  if (!robot::HasLoop(world)) {
    throw InputError(ShownPath(path) +
                     ": no loop round the centre from the start (a Khepera could not lap it)");
  }
  return world;
}

MachineParams ControllerMachine(const EvolutionParams& p) {
  MachineParams m;
  m.size = kControllerSize;
  m.threshold = p.threshold;
  m.dendrite = p.dendrite;
  return m;
}

double AggregateFitness(const std::vector<double>& per_world, Aggregate aggregate) {
  if (aggregate == Aggregate::kMin) return *std::min_element(per_world.begin(), per_world.end());
  double sum = 0;
  for (double f : per_world) sum += f;
  return sum / static_cast<double>(per_world.size());
}

robot::Pose TrialStart(const robot::World& world, std::uint64_t seed, int trial) {
  robot::Pose start = world.start();
  if (trial == 0) return start;
  SplitMix64 rng(StreamSeed(seed, kTrial, static_cast<std::uint64_t>(trial)));
  for (int attempt = 0; attempt < 100; ++attempt) {
    robot::Pose p = start;
    // One draw per statement: the order of a call's arguments is up to the compiler.
    const double dx = 40 * rng.uniform() - 20;
    const double dy = 40 * rng.uniform() - 20;
    p.p += robot::Vec2(dx, dy);
    p.heading += (30 * rng.uniform() - 15) * M_PI / 180;
    if (world.Clearance(p.p) > robot::kBodyRadius + 5) return p;
  }
  return start;
}

}  // namespace codi
