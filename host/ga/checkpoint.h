// checkpoint.h: the state of an evolution run between generations, and its checkpoint file:
// everything needed to continue exactly where the run stopped.
#ifndef CODI_HOST_CHECKPOINT_H_
#define CODI_HOST_CHECKPOINT_H_

#include <string>
#include <utility>
#include <vector>

#include "format/genome.h"

namespace codi {

struct GenerationLog {
  int generation = 0;
  double best = 0, mean = 0, spread = 0;  // of this generation's fitness
  double best_so_far = 0;
  double elapsed = 0;  // seconds since the run started, summed over resumed sessions
  double evaluations_per_second = 0;
  // With several worlds: the generation's best genome's fitness on each (the run's world order).
  std::vector<double> worlds;
  // With a validation set: the best validation fitness of the genomes validated in this
  // generation (its elite), and the running maximum of that; -1 without one.
  double validation = -1, best_validation = -1;
};

// The bounds a checkpoint's timing values must keep (a run of 30 years at most, and no more
// episodes per second than a machine could run).
inline constexpr double kMaxElapsed = 1e9;
inline constexpr double kMaxEvaluationsPerSecond = 1e12;

struct RunState {
  int generation = 0;        // the next generation to evaluate
  double best_fitness = -1;  // -1 before the first generation
  Genome best;  // the best genome so far (I/O neurons forced; by validation fitness with a
                // validation set); no genes before the first generation
  std::vector<GenerationLog> log;  // one entry per generation evaluated
  std::vector<Genome> population;  // the generation to evaluate next
  // What decides the run's results (Evolution::Identity): every parameter but those that only
  // say how far or how fast it runs, as params.txt writes them, then one "world-digest" per
  // world file (Digest of its contents). A resume must match it exactly.
  std::vector<std::pair<std::string, std::string>> identity;
};

// "codi-checkpoint 2", then one "run KEY VALUE" line per identity entry, generation,
// best-fitness, best (hex genes, or "none" before the first generation), one "log" line per
// generation and one "genome" line per individual.
std::string FormatCheckpoint(const RunState& state);
// Throws InputError "NAME:LINE: ..." unless the file is whole and consistent: every entry once
// (log and genome lines in order), the log numbered 0.., its fitness values in 0..1, best_so_far
// the running maximum of best, elapsed times finite and non-decreasing, best-fitness equal to
// the last best_so_far, a best genome exactly when a generation has run, and `population`
// genomes of the controller's size. A log line carries a fitness per world after its 7 values
// when the run has worlds > 1 (none for one world), and then, for a run with a validation set,
// the generation's validation fitness and its running maximum (in 0..1).
RunState ParseCheckpoint(const std::string& text, const std::string& name, int population,
                         int worlds = 1, bool validation = false);

}  // namespace codi

#endif  // CODI_HOST_CHECKPOINT_H_
