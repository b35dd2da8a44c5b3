// evolution.h: the genetic algorithm that evolves controller genomes (one byte per cell), a
// generation at a time, evaluating each generation as one batch of lanes (one per individual
// and trial). Every random number derives from the run's seed and (generation, individual,
// trial), so results depend on nothing else: not on lanes, threads or engine.
#ifndef CODI_HOST_EVOLUTION_H_
#define CODI_HOST_EVOLUTION_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "host/controller.h"
#include "robot/world.h"
#include "sim/engine.h"

namespace codi {

// The bundled default world (worlds/default.world of the source tree).
extern const char* const kDefaultWorld;

struct EvolutionParams {
  std::string world = kDefaultWorld;
  int population = 100;
  int generations = 100;
  std::uint64_t seed = 1;
  double density = 0.1;    // neuron-seed probability per cell, initial genomes and mutation
  double mutation = 0.02;  // probability per cell of a mutation
  double crossover = 0.9;  // probability that a child is a two-point crossover of two parents
  int tournament = 3;
  int elite = 2;
  int trials = 1;
  EpisodeParams episode;
  int threshold = 2;
  Dendrite dendrite = Dendrite::kXor;
  std::string engine = "packed";
  int threads = 2;
  bool keep_going = false;  // run every generation even after fitness 1.0
};

// The parameters as "key value" lines, and back (throws std::invalid_argument naming the
// line on anything malformed).
std::string FormatParams(const EvolutionParams& p);
EvolutionParams ParseParams(const std::string& text, const std::string& name);
// Throws std::invalid_argument with a one-line reason unless every parameter is in range.
void CheckParams(const EvolutionParams& p);

struct GenerationLog {
  int generation = 0;
  double best = 0, mean = 0, spread = 0;  // of this generation's fitness
  double best_so_far = 0;
  double elapsed = 0;  // seconds since the run started, summed over resumed sessions
  double evaluations_per_second = 0;
};

// The start pose of trial t: the world's start for t = 0, else shifted up to 20 mm and turned
// up to 15 degrees, from the stream (seed, trial), never against a wall.
robot::Pose TrialStart(const robot::World& world, std::uint64_t seed, int trial);

class Evolution {
 public:
  explicit Evolution(const EvolutionParams& params);

  // Generation 0: seeded random genomes.
  void Start();
  // Evaluates the current population, logs it, keeps the best and breeds the next one.
  const GenerationLog& Step(double elapsed_before);
  bool Done() const;

  int generation() const { return generation_; }  // the next to evaluate
  const std::vector<GenerationLog>& log() const { return log_; }
  const Genome& best() const { return best_; }
  double best_fitness() const { return best_fitness_; }
  const EvolutionParams& params() const { return params_; }
  const robot::World& world() const { return world_; }

  // The checkpoint: everything needed to continue exactly where the run stopped.
  std::string Checkpoint() const;
  void Restore(const std::string& text, const std::string& name);

 private:
  Genome Mutated(Genome g, SplitMix64& rng) const;

  EvolutionParams params_;
  robot::World world_;
  std::unique_ptr<Engine> engine_;
  std::vector<LaneStart> starts_;
  int generation_ = 0;
  std::vector<Genome> population_;
  std::vector<GenerationLog> log_;
  Genome best_;
  double best_fitness_ = -1;
};

}  // namespace codi

#endif  // CODI_HOST_EVOLUTION_H_
