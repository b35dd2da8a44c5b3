// evolution.h: the genetic algorithm that evolves controller genomes (one byte per cell), a
// generation at a time, evaluating each generation as one batch of lanes (one per individual,
// world and trial). Every random number derives from the run's seed and (generation, individual,
// trial), so results depend on nothing else: not on lanes, threads, ranks or engine. With
// several islands (EvolutionParams::islands) the population is theirs, island by island.
#ifndef CODI_HOST_EVOLUTION_H_
#define CODI_HOST_EVOLUTION_H_

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "host/episode/episodes.h"
#include "host/episode/rank_episodes.h"
#include "host/ga/checkpoint.h"
#include "host/ga/evolve_options.h"
#include "host/ga/run_setup.h"
#include "robot/world.h"
#include "sim/engine.h"

namespace codi {

class Evolution {
 public:
  // With several ranks, every rank runs the same GA and runs its share of each generation's
  // lanes (RunEpisodesOnRanks), so every rank holds the whole run.
  explicit Evolution(const EvolutionParams& params, Ranks& ranks = Ranks::One());

  // Generation 0: seeded random genomes.
  void Start();
  // Evaluates the current population, logs it, keeps the best and breeds the next one.
  const GenerationLog& Step();
  // Step in two halves, so that several evolutions can share one batch (RunSweep): the lanes
  // of the current generation (genomes and starts, each start naming its world; the
  // population's, then the elite's validation lanes), then the episode results of exactly
  // those lanes, in that order.
  void GenerationLanes(std::vector<Genome>* lanes, std::vector<LaneStart>* starts);
  const GenerationLog& Consume(const std::vector<EpisodeResult>& results);
  bool Done() const;
  // Called during Step's batch with the episodes ended so far (EpisodeExtras::progress).
  void SetEpisodeProgress(std::function<void(long ended)> progress) {
    episode_progress_ = std::move(progress);
  }

  int generation() const { return state_.generation; }  // the next to evaluate
  const std::vector<GenerationLog>& log() const { return state_.log; }
  const Genome& best() const { return state_.best; }
  double best_fitness() const { return state_.best_fitness; }  // training fitness, best so far
  // The best genome's validation fitness (-1 without a validation set or before generation 0).
  double best_validation() const {
    return state_.log.empty() ? -1 : state_.log.back().best_validation;
  }
  const EvolutionParams& params() const { return params_; }
  // The worlds of the next generation: the files, then the random arenas of its set.
  const std::vector<robot::World>& worlds() const { return worlds_; }
  // Their names in the log: the files' stems, then random1, random2, ...
  const std::vector<std::string>& world_names() const { return world_names_; }
  // The validation set: the files, then validation1, validation2, ... (empty without one).
  const std::vector<robot::World>& validation_worlds() const { return validation_worlds_; }

  // The checkpoint (checkpoint.h): everything needed to continue exactly where the run
  // stopped. Restore throws InputError naming the file and line of anything inconsistent, and
  // naming what differs when the checkpoint's run is not this one (Identity).
  std::string Checkpoint() const;
  void Restore(const std::string& text, const std::string& name);
  // What decides this run's results: the parameters but generations, keep-going, engine and
  // threads (which say how far it runs and on what, not what it finds) and the worlds' paths,
  // then a digest of each world file's contents as it was read (a moved world is the same).
  std::vector<std::pair<std::string, std::string>> Identity() const;

 private:
  Genome Mutated(Genome g, SplitMix64& rng) const;
  // Island i's next generation from its genomes' fitness fit and their ranking order (best
  // first): the elite unchanged, then children of tournament winners, crossed over and mutated.
  std::vector<Genome> NextGeneration(int island, const std::vector<double>& fit,
                                     const std::vector<int>& order) const;
  // Draws the random arenas of generation g's set (if it is not the current one).
  void UseRandomWorlds(int generation);

  EvolutionParams params_;
  std::vector<robot::World> worlds_;
  std::vector<std::string> world_names_;
  std::vector<std::string> world_digests_;  // of the world files
  std::vector<robot::World> validation_worlds_;
  std::vector<LaneStart> validation_starts_;  // every validation world's trials, in order
  int random_set_ = -1;                       // the set of random arenas in worlds_
  Ranks* ranks_;
  std::unique_ptr<Engine> engine_;
  std::function<void(long)> episode_progress_;
  RunState state_;
  std::chrono::steady_clock::time_point step_start_;
};

}  // namespace codi

#endif  // CODI_HOST_EVOLUTION_H_
