// sweep.h: independent evolutions, one per seed, run side by side. Every generation of every
// run still going is one batch on one engine, so that the machine's lanes fill up (15 runs of
// population 100 are 1,500 lanes: three 512-lane blocks on two threads, where one run fills a
// quarter of one block). Lanes are independent and engines agree whatever the batch, so each
// run gives exactly the results it gives alone (codi evolve --seed S with the same options).
#ifndef CODI_HOST_SWEEP_H_
#define CODI_HOST_SWEEP_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "format/genome.h"
#include "host/ga/checkpoint.h"
#include "host/ga/evolution.h"
#include "host/ga/evolve_options.h"
#include "sim/engine.h"

namespace codi {

struct SweepRun {
  std::uint64_t seed = 0;
  std::vector<GenerationLog> log;  // as codi evolve logs it (elapsed: the sweep's time)
  Genome best;
  double best_fitness = 0;  // with a validation set, the best's validation fitness
  // Generations evaluated when the best first reached fitness 1.0 (a full lap; with a
  // validation set, every validation episode lapped); 0: never.
  int lap_generation = 0;
};

// The runs of a sweep, each at generation 0 (Evolution::Start) until restored from its
// checkpoint (run(k).Restore).
class Sweep {
 public:
  // params once per seed (params.seed is ignored); throws std::invalid_argument for no seeds or
  // more lanes than an engine takes. With several ranks, each batch is spread over them
  // (RunEpisodesOnRanks) and every rank holds every run.
  Sweep(const EvolutionParams& params, const std::vector<std::uint64_t>& seeds,
        Ranks& ranks = Ranks::One());

  std::size_t size() const { return runs_.size(); }
  Evolution& run(std::size_t k) { return *runs_[k]; }
  const Evolution& run(std::size_t k) const { return *runs_[k]; }
  bool Done() const;
  // One generation of every run still going, as one batch; returns how many were going.
  int Step();
  std::vector<SweepRun> Results() const;

 private:
  EvolutionParams params_;
  std::vector<std::uint64_t> seeds_;
  Ranks* ranks_;
  std::vector<std::unique_ptr<Evolution>> runs_;
  std::unique_ptr<Engine> engine_;
  std::size_t batch_ = 0;  // the episodes the engine was made for
};

// A whole sweep from generation 0. progress, when set, is called after every generation of the
// sweep with the generation done and the number of runs still going.
std::vector<SweepRun> RunSweep(
    const EvolutionParams& params, const std::vector<std::uint64_t>& seeds,
    const std::function<void(int generation, int running)>& progress = {});

}  // namespace codi

#endif  // CODI_HOST_SWEEP_H_
