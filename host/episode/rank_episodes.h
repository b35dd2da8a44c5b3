// rank_episodes.h: an episode batch spread over the ranks a command runs on (mpi/ranks.h).
// Lanes are independent, so each rank runs its contiguous share of the batch on its own engine
// and the gathered results are exactly those of the whole batch on one engine.
#ifndef CODI_HOST_EPISODE_RANK_EPISODES_H_
#define CODI_HOST_EPISODE_RANK_EPISODES_H_

#include <memory>
#include <string>
#include <vector>

#include "host/episode/episodes.h"
#include "host/mpi/ranks.h"

namespace codi {

// RunEpisodes of genomes[i] from starts[i] on every rank at once: this rank runs its share
// (ranks.Share) on engine, which takes ranks.MaxShare(genomes.size()) episodes
// (RankEpisodeEngine), and every rank returns every result, in order. The batch is first
// checked to be the same on every rank (a digest of its genomes and starts). extras.clamp is
// per genome; extras.progress counts this rank's episodes, scaled to the whole batch. An
// observer or tracks watch one process's lanes: with more than one rank they are refused
// (std::invalid_argument), as is an early-end count (each rank's would be its share's).
std::vector<EpisodeResult> RunEpisodesOnRanks(
    Ranks& ranks, Engine& engine, const std::vector<Genome>& genomes, const robot::World& world,
    const std::vector<LaneStart>& starts, const EpisodeParams& params, const EpisodeExtras& extras);

// The engine for this rank's share of a batch of n episodes (MakeEpisodeEngine).
std::unique_ptr<Engine> RankEpisodeEngine(const Ranks& ranks, std::size_t n,
                                          const std::string& name, const MachineParams& params,
                                          EngineOptions options);

}  // namespace codi

#endif  // CODI_HOST_EPISODE_RANK_EPISODES_H_
