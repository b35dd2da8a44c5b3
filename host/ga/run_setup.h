// run_setup.h: what a run's parameters decide without an engine: its random streams, its
// trials' start poses and noise seeds, its random and validation arenas, its world files read
// and checked, its controllers' machine and the aggregate of a genome's per-world fitness.
// Every random number of a run derives from its seed through StreamSeed.
#ifndef CODI_HOST_GA_RUN_SETUP_H_
#define CODI_HOST_GA_RUN_SETUP_H_

#include <cstdint>
#include <string>
#include <vector>

#include "format/cell.h"
#include "host/ga/evolve_options.h"
#include "host/io/controller_io.h"
#include "robot/random_world.h"
#include "robot/world.h"

namespace codi {

// Stream tags, so that no two uses of (seed, generation, ...) share a stream.
enum Stream : std::uint64_t {
  kInit = 1,
  kSelect = 2,
  kChild = 3,
  kNoise = 4,
  kTrial = 5,
  kWorld = 6,
  kTrialSet = 7,
  kValidationWorld = 8,
  kValidationTrial = 9,
  kIsland = 10
};
// The seed of stream s of a run for (a, b, c).
std::uint64_t StreamSeed(std::uint64_t seed, Stream s, std::uint64_t a, std::uint64_t b = 0,
                         std::uint64_t c = 0);

// The start pose of trial t: the world's start for t = 0, else shifted up to 20 mm and turned
// up to 15 degrees, from the stream (seed, trial), never against a wall.
robot::Pose TrialStart(const robot::World& world, std::uint64_t seed, int trial);
// The seed of trial t's sensor and motor noise. It depends on the run's seed and the trial
// only: every genome of every generation of a set (below) meets the same noisy trials, so
// fitness values are comparable across those generations, and codi replay reproduces a trial
// of the first set from params.txt alone.
std::uint64_t TrialNoiseSeed(std::uint64_t seed, int trial);
// The lane starts of one genome's trials: TrialStart and TrialNoiseSeed of t = 0..trials-1, in
// world.
std::vector<LaneStart> TrialStarts(const robot::World& world, std::uint64_t seed, int trials);
// The set of generation g under --random-every K: g / K (0 for K = 0, one set for the run).
int RandomSetOf(const EvolutionParams& p, int generation);
// The seed of the trials (start poses and noise) of set `set`: the run's seed for set 0, so
// that a run with one set, and the first K generations of a run with new sets, meet the trials
// codi replay and codi evaluate reproduce; a seed of its own for each later set, so that new
// sets bring new start poses and new noise as well as new arenas.
std::uint64_t TrialSetSeed(std::uint64_t seed, int set);
// The seed of random arena k of set `set` (generations set*K .. of --random-every K).
std::uint64_t RandomWorldSeed(std::uint64_t seed, int set, int k);
// Random arena k of a run's set: shape k mod 4 (rectangle, convex polygon, L, notched
// rectangle, so that every set of four or more holds non-convex loops), the widths and sizes
// of `arenas` (--random-width-range, --random-size-range), from RandomWorldSeed.
robot::World RunRandomWorld(std::uint64_t seed, int set, int k, const std::string& name,
                            const robot::RandomWorldOptions& arenas = {});
// The validation set's arena k (--validation-worlds): shape k mod 4 and sizes as above, from a
// stream of its own, so that it is none of the training arenas.
robot::World ValidationWorld(std::uint64_t seed, int k, const std::string& name,
                             const robot::RandomWorldOptions& arenas = {});
// The seed of the validation trials' start poses and noise (TrialStarts), none of the
// training sets' (TrialSetSeed).
std::uint64_t ValidationTrialSeed(std::uint64_t seed);
// A world file of a run: read, and checked to hold a loop round its centre (robot::HasLoop);
// an InputError "PATH: ..." otherwise.
// With digest, also the Digest of the file's contents.
robot::World ReadRunWorld(const std::string& path, std::string* digest = nullptr);
// The machine of p's controllers: kControllerSize, p's threshold and dendrite mode.
MachineParams ControllerMachine(const EvolutionParams& p);
// The fitness of one genome from its per-world fitness values (each the mean over the trials).
double AggregateFitness(const std::vector<double>& per_world, Aggregate aggregate);

}  // namespace codi

#endif  // CODI_HOST_GA_RUN_SETUP_H_
