#include "host/episode/rank_episodes.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "common/files.h"

namespace codi {

namespace {

// Fnv1a over the bytes of what decides each lane: its genes, start pose and noise seed.
std::uint64_t BatchDigest(const std::vector<Genome>& genomes,
                          const std::vector<LaneStart>& starts) {
  std::uint64_t h = Fnv1a(nullptr, 0);
  auto add = [&h](const void* data, std::size_t n) { h = Fnv1a(data, n, h); };
  for (const Genome& g : genomes) add(g.genes.data(), g.genes.size());
  for (const LaneStart& s : starts) {
    const double pose[3] = {s.pose.p.x(), s.pose.p.y(), s.pose.heading};
    add(pose, sizeof pose);
    add(&s.noise_seed, sizeof s.noise_seed);
  }
  return h;
}

template <class T>
std::vector<T> Slice(const std::vector<T>& v, Ranks::Range r) {
  return std::vector<T>(v.begin() + static_cast<std::ptrdiff_t>(r.first),
                        v.begin() + static_cast<std::ptrdiff_t>(r.last));
}

}  // namespace

std::vector<EpisodeResult> RunEpisodesOnRanks(Ranks& ranks, Engine& engine,
                                              const std::vector<Genome>& genomes,
                                              const robot::World& world,
                                              const std::vector<LaneStart>& starts,
                                              const EpisodeParams& params,
                                              const EpisodeExtras& extras) {
  if (ranks.size() == 1) return RunEpisodes(engine, genomes, world, starts, params, extras);
  if (extras.observer || extras.tracks || extras.early_ends) {
    throw std::invalid_argument(
        "RunEpisodesOnRanks: an observer, tracks or an early-end count watch one process");
  }
  if (starts.size() != genomes.size() || (extras.clamp && extras.clamp->size() != genomes.size())) {
    throw std::invalid_argument("RunEpisodesOnRanks: one start (and clamp) per genome");
  }
  ranks.CheckSame(BatchDigest(genomes, starts), "the episode batch");
  const Ranks::Range mine = ranks.Share(genomes.size());
  EpisodeExtras share = extras;
  LaneInject clamp;
  if (extras.clamp) {
    clamp = Slice(*extras.clamp, mine);
    share.clamp = &clamp;
  }
  if (extras.progress && mine.size() > 0) {
    const double scale = static_cast<double>(genomes.size()) / static_cast<double>(mine.size());
    share.progress = [scale, progress = extras.progress](long ended) {
      progress(static_cast<long>(static_cast<double>(ended) * scale));
    };
  }
  std::vector<EpisodeResult> results;
  if (mine.size() > 0) {
    results = RunEpisodes(engine, Slice(genomes, mine), world, Slice(starts, mine), params, share);
  }
  return ranks.AllGather(results, genomes.size());
}

std::unique_ptr<Engine> RankEpisodeEngine(const Ranks& ranks, std::size_t n,
                                          const std::string& name, const MachineParams& params,
                                          EngineOptions options) {
  options.lanes = static_cast<int>(std::max<std::size_t>(1, ranks.MaxShare(n)));
  return MakeEpisodeEngine(name, params, options);
}

}  // namespace codi
