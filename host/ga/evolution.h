// evolution.h: the genetic algorithm that evolves controller genomes (one byte per cell), a
// generation at a time, evaluating each generation as one batch of lanes (one per individual,
// world and trial). Every random number derives from the run's seed and (generation, individual,
// trial), so results depend on nothing else: not on lanes, threads or engine.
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
#include "host/ga/checkpoint.h"
#include "host/ga/evolve_options.h"
#include "robot/world.h"
#include "sim/engine.h"

namespace codi {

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

class Evolution {
 public:
  explicit Evolution(const EvolutionParams& params);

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
  // The next generation from this one's fitness fit and its ranking order (best first): the
  // elite unchanged, then children of tournament winners, crossed over and mutated.
  std::vector<Genome> NextGeneration(const std::vector<double>& fit,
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
  std::unique_ptr<Engine> engine_;
  std::function<void(long)> episode_progress_;
  RunState state_;
  std::chrono::steady_clock::time_point step_start_;
};

}  // namespace codi

#endif  // CODI_HOST_EVOLUTION_H_
