#include "host/ga/sweep.h"

#include <memory>
#include <stdexcept>
#include <string>

#include "host/episode/rank_episodes.h"
#include "sim/engine_factory.h"

namespace codi {

Sweep::Sweep(const EvolutionParams& params, const std::vector<std::uint64_t>& seeds, Ranks& ranks)
    : params_(params), seeds_(seeds), ranks_(&ranks) {
  if (seeds.empty()) throw std::invalid_argument("RunSweep: no seeds");
  const long per_run = GenerationLaneCount(params);
  if (per_run * static_cast<long>(seeds.size()) > kMaxLanes) {
    throw std::invalid_argument(std::to_string(seeds.size()) + " runs of " +
                                std::to_string(per_run) + " lanes are more than " +
                                std::to_string(kMaxLanes) + " lanes");
  }
  for (std::uint64_t seed : seeds) {
    EvolutionParams p = params;
    p.seed = seed;
    runs_.push_back(std::make_unique<Evolution>(p, ranks));
    runs_.back()->Start();
  }
}

bool Sweep::Done() const {
  for (const auto& r : runs_) {
    if (!r->Done()) return false;
  }
  return true;
}

int Sweep::Step() {
  std::vector<Evolution*> going;
  for (auto& r : runs_) {
    if (!r->Done()) going.push_back(r.get());
  }
  if (going.empty()) return 0;
  std::vector<Genome> lanes;
  std::vector<LaneStart> starts;
  std::vector<std::size_t> first;  // each run's first lane
  for (Evolution* r : going) {
    first.push_back(lanes.size());
    r->GenerationLanes(&lanes, &starts);
  }
  if (lanes.size() != batch_) {
    EngineOptions o;
    o.threads = params_.threads;
    engine_ =
        RankEpisodeEngine(*ranks_, lanes.size(), params_.engine, ControllerMachine(params_), o);
    batch_ = lanes.size();
  }
  const std::vector<EpisodeResult> results = RunEpisodesOnRanks(
      *ranks_, *engine_, lanes, *starts.front().world, starts, params_.episode, EpisodeExtras());
  for (std::size_t k = 0; k < going.size(); ++k) {
    const std::size_t end = k + 1 < going.size() ? first[k + 1] : results.size();
    going[k]->Consume(
        std::vector<EpisodeResult>(results.begin() + static_cast<std::ptrdiff_t>(first[k]),
                                   results.begin() + static_cast<std::ptrdiff_t>(end)));
  }
  return static_cast<int>(going.size());
}

std::vector<SweepRun> Sweep::Results() const {
  std::vector<SweepRun> out;
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    SweepRun s;
    s.seed = seeds_[i];
    s.log = runs_[i]->log();
    s.best = runs_[i]->best();
    s.best_fitness =
        params_.validation_worlds > 0 ? runs_[i]->best_validation() : runs_[i]->best_fitness();
    for (const GenerationLog& g : s.log) {
      if ((params_.validation_worlds > 0 ? g.best_validation : g.best_so_far) >= 1.0) {
        s.lap_generation = g.generation + 1;
        break;
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<SweepRun> RunSweep(const EvolutionParams& params,
                               const std::vector<std::uint64_t>& seeds,
                               const std::function<void(int generation, int running)>& progress) {
  Sweep sweep(params, seeds);
  for (int generation = 0; !sweep.Done(); ++generation) {
    const int going = sweep.Step();
    if (progress) progress(generation + 1, going);
  }
  return sweep.Results();
}

}  // namespace codi
