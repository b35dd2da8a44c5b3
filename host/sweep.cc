#include "host/sweep.h"

#include <memory>
#include <stdexcept>
#include <string>

#include "host/controller.h"
#include "host/evolution.h"
#include "sim/engine_factory.h"

namespace codi {

std::vector<SweepRun> RunSweep(const EvolutionParams& params,
                               const std::vector<std::uint64_t>& seeds,
                               const std::function<void(int generation, int running)>& progress) {
  if (seeds.empty()) throw std::invalid_argument("RunSweep: no seeds");
  const long per_run = GenerationLaneCount(params);
  if (per_run * static_cast<long>(seeds.size()) > kMaxLanes) {
    throw std::invalid_argument(std::to_string(seeds.size()) + " runs of " +
                                std::to_string(per_run) + " lanes are more than " +
                                std::to_string(kMaxLanes) + " lanes");
  }
  std::vector<std::unique_ptr<Evolution>> runs;
  for (std::uint64_t seed : seeds) {
    EvolutionParams p = params;
    p.seed = seed;
    runs.push_back(std::make_unique<Evolution>(p));
    runs.back()->Start();
  }
  std::unique_ptr<Engine> engine;
  std::size_t batch = 0;  // the episodes the engine was made for
  for (int generation = 0;; ++generation) {
    std::vector<Evolution*> going;
    for (auto& r : runs) {
      if (!r->Done()) going.push_back(r.get());
    }
    if (going.empty()) break;
    std::vector<Genome> lanes;
    std::vector<LaneStart> starts;
    std::vector<std::size_t> first;  // each run's first lane
    for (Evolution* r : going) {
      first.push_back(lanes.size());
      r->GenerationLanes(&lanes, &starts);
    }
    if (lanes.size() != batch) {
      EngineOptions o;
      o.lanes = static_cast<int>(lanes.size());
      o.threads = params.threads;
      engine = MakeEpisodeEngine(params.engine, ControllerMachine(params), o);
      batch = lanes.size();
    }
    const std::vector<EpisodeResult> results =
        RunEpisodes(*engine, lanes, *starts.front().world, starts, params.episode, nullptr);
    for (std::size_t k = 0; k < going.size(); ++k) {
      const std::size_t end = k + 1 < going.size() ? first[k + 1] : results.size();
      going[k]->Consume(
          std::vector<EpisodeResult>(results.begin() + static_cast<std::ptrdiff_t>(first[k]),
                                     results.begin() + static_cast<std::ptrdiff_t>(end)));
    }
    if (progress) progress(generation + 1, static_cast<int>(going.size()));
  }
  std::vector<SweepRun> out;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    SweepRun s;
    s.seed = seeds[i];
    s.log = runs[i]->log();
    s.best = runs[i]->best();
    s.best_fitness =
        params.validation_worlds > 0 ? runs[i]->best_validation() : runs[i]->best_fitness();
    for (const GenerationLog& g : s.log) {
      if ((params.validation_worlds > 0 ? g.best_validation : g.best_so_far) >= 1.0) {
        s.lap_generation = g.generation + 1;
        break;
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace codi
