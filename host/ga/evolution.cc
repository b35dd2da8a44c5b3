#include "host/ga/evolution.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "common/files.h"
#include "format/random_genome.h"
#include "robot/random_world.h"
#include "sim/engine_checks.h"
#include "sim/engine_factory.h"

namespace codi {

Evolution::Evolution(const EvolutionParams& params, Ranks& ranks)
    : params_(params), ranks_(&ranks) {
  CheckParams(params_);
  for (std::size_t i = 0; i < params_.worlds.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (SameFile(params_.worlds[j], params_.worlds[i])) {
        throw InputError("the worlds " + ShownPath(params_.worlds[j]) + " and " +
                         ShownPath(params_.worlds[i]) + " are the same file");
      }
    }
  }
  for (const std::string& path : params_.worlds) {
    world_digests_.emplace_back();
    worlds_.push_back(ReadRunWorld(path, &world_digests_.back()));
    world_names_.push_back(std::filesystem::path(path).stem().string());
  }
  for (int k = 0; k < params_.random_worlds; ++k) {
    world_names_.push_back("random" + std::to_string(k + 1));
  }
  UseRandomWorlds(0);
  if (params_.validation_worlds > 0) {
    validation_worlds_.assign(worlds_.begin(),
                              worlds_.begin() + static_cast<std::ptrdiff_t>(params_.worlds.size()));
    for (int k = 0; k < params_.validation_worlds; ++k) {
      validation_worlds_.push_back(
          ValidationWorld(params_.seed, k, "validation" + std::to_string(k + 1), params_.arenas));
    }
    for (const robot::World& w : validation_worlds_) {
      for (const LaneStart& s : TrialStarts(w, ValidationTrialSeed(params_.seed), params_.trials))
        validation_starts_.push_back(s);
    }
  }
  EngineOptions o;
  o.threads = params_.threads;
  engine_ = RankEpisodeEngine(*ranks_, static_cast<std::size_t>(GenerationLaneCount(params_)),
                              params_.engine, ControllerMachine(params_), o);
}

void Evolution::UseRandomWorlds(int generation) {
  if (params_.random_worlds == 0) return;
  const int set = RandomSetOf(params_, generation);
  if (set == random_set_) return;
  worlds_.erase(worlds_.begin() + static_cast<std::ptrdiff_t>(params_.worlds.size()),
                worlds_.end());
  for (int k = 0; k < params_.random_worlds; ++k) {
    worlds_.push_back(
        RunRandomWorld(params_.seed, set, k, world_names_[worlds_.size()], params_.arenas));
  }
  random_set_ = set;
}

namespace {

// Island i's seed: the run's for island 0 (one island is the plain GA), a stream of it otherwise.
std::uint64_t IslandSeed(std::uint64_t seed, int island) {
  return island == 0 ? seed : StreamSeed(seed, kIsland, static_cast<std::uint64_t>(island));
}

// Indices 0..n-1 ranked by fit[first + i], best first, ties by index.
std::vector<int> Ranked(const std::vector<double>& fit, std::size_t first, int n) {
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return fit[first + static_cast<std::size_t>(a)] > fit[first + static_cast<std::size_t>(b)];
  });
  return order;
}

}  // namespace

void Evolution::Start() {
  state_ = RunState();
  for (int island = 0; island < params_.islands; ++island) {
    const std::uint64_t seed = IslandSeed(params_.seed, island);
    for (int i = 0; i < params_.population; ++i) {
      state_.population.push_back(
          RandomGenome(kControllerSize, StreamSeed(seed, kInit, static_cast<std::uint64_t>(i)),
                       params_.density));
    }
  }
}

bool Evolution::Done() const {
  const double score = params_.validation_worlds > 0 ? best_validation() : state_.best_fitness;
  return state_.generation >= params_.generations || (!params_.keep_going && score >= 1.0);
}

Genome Evolution::Mutated(Genome g, SplitMix64& rng) const {
  for (std::uint8_t& gene : g.genes) {
    if (rng.uniform() >= params_.mutation) continue;
    const int bit = static_cast<int>(rng.below(8));
    if (bit < 6) {
      gene = static_cast<std::uint8_t>(gene ^ (1 << bit));
    } else {
      // The seed field is redrawn with the run's neuron density, so mutation keeps it.
      const int k = rng.uniform() < params_.density ? 1 + static_cast<int>(rng.below(3)) : 0;
      gene = static_cast<std::uint8_t>((gene & 63) | (k << 6));
    }
  }
  return g;
}

const GenerationLog& Evolution::Step() {
  std::vector<Genome> lanes;
  std::vector<LaneStart> starts;
  GenerationLanes(&lanes, &starts);
  EpisodeExtras extras;
  extras.progress = episode_progress_;
  return Consume(
      RunEpisodesOnRanks(*ranks_, *engine_, lanes, worlds_[0], starts, params_.episode, extras));
}

void Evolution::GenerationLanes(std::vector<Genome>* lanes, std::vector<LaneStart>* starts) {
  step_start_ = std::chrono::steady_clock::now();
  UseRandomWorlds(state_.generation);
  const int trials = params_.trials;
  // Lanes: genome-major, then world, then trial; one batch for the whole generation.
  const std::uint64_t trial_seed =
      TrialSetSeed(params_.seed, RandomSetOf(params_, state_.generation));
  std::vector<std::vector<LaneStart>> world_starts;
  for (const robot::World& w : worlds_) world_starts.push_back(TrialStarts(w, trial_seed, trials));
  for (const Genome& g : state_.population) {
    for (std::size_t w = 0; w < worlds_.size(); ++w) {
      for (int t = 0; t < trials; ++t) {
        lanes->push_back(g);
        starts->push_back(world_starts[w][static_cast<std::size_t>(t)]);
      }
    }
  }
  // Validation: each island's elite (its first genomes), every validation world and trial,
  // after the population's lanes.
  for (int island = 0; island < params_.islands && !validation_starts_.empty(); ++island) {
    for (int e = 0; e < params_.elite; ++e) {
      for (const LaneStart& s : validation_starts_) {
        lanes->push_back(
            state_.population[static_cast<std::size_t>(island * params_.population + e)]);
        starts->push_back(s);
      }
    }
  }
}

namespace {

// The fitness of `genomes` genomes on `worlds` worlds from their results (genome-major, then
// world, then trial): per world the mean over the trials, then the aggregate; per_world, when
// not null, gets each genome's per-world values.
std::vector<double> Fitness(const EpisodeResult* results, int genomes, std::size_t worlds,
                            int trials, Aggregate aggregate,
                            std::vector<std::vector<double>>* per_world) {
  std::vector<double> fit(static_cast<std::size_t>(genomes), 0.0);
  if (per_world) per_world->clear();
  std::vector<double> pw;
  for (int i = 0; i < genomes; ++i) {
    pw.clear();
    for (std::size_t w = 0; w < worlds; ++w) {
      double sum = 0;
      for (int t = 0; t < trials; ++t) {
        sum +=
            results[(static_cast<std::size_t>(i) * worlds + w) * static_cast<std::size_t>(trials) +
                    static_cast<std::size_t>(t)]
                .fitness;
      }
      pw.push_back(sum / trials);
    }
    fit[static_cast<std::size_t>(i)] = AggregateFitness(pw, aggregate);
    if (per_world) per_world->push_back(pw);
  }
  return fit;
}

}  // namespace

std::vector<Genome> Evolution::NextGeneration(int island, const std::vector<double>& fit,
                                              const std::vector<int>& order) const {
  const int pop = params_.population, generation = state_.generation;
  const Genome* population = state_.population.data() + static_cast<std::ptrdiff_t>(island) * pop;
  const std::uint64_t seed = IslandSeed(params_.seed, island);
  std::vector<Genome> next;
  for (int e = 0; e < params_.elite; ++e)
    next.push_back(population[static_cast<std::size_t>(order[static_cast<std::size_t>(e)])]);
  const std::size_t cells = static_cast<std::size_t>(kControllerSize.cells());
  for (int c = params_.elite; c < pop; ++c) {
    SplitMix64 rng(StreamSeed(seed, kChild, static_cast<std::uint64_t>(generation),
                              static_cast<std::uint64_t>(c)));
    auto pick = [&]() {
      int winner = static_cast<int>(rng.below(static_cast<std::uint32_t>(pop)));
      for (int k = 1; k < params_.tournament; ++k) {
        const int other = static_cast<int>(rng.below(static_cast<std::uint32_t>(pop)));
        const double fo = fit[static_cast<std::size_t>(other)],
                     fw = fit[static_cast<std::size_t>(winner)];
        if (fo > fw || (fo == fw && other < winner)) winner = other;
      }
      return population[static_cast<std::size_t>(winner)];
    };
    Genome child = pick();
    if (rng.uniform() < params_.crossover) {
      const Genome other = pick();
      std::size_t a = rng.below(static_cast<std::uint32_t>(cells + 1));
      std::size_t b = rng.below(static_cast<std::uint32_t>(cells + 1));
      if (a > b) std::swap(a, b);
      std::copy(other.genes.begin() + static_cast<std::ptrdiff_t>(a),
                other.genes.begin() + static_cast<std::ptrdiff_t>(b),
                child.genes.begin() + static_cast<std::ptrdiff_t>(a));
    }
    next.push_back(Mutated(std::move(child), rng));
  }
  return next;
}

const GenerationLog& Evolution::Consume(const std::vector<EpisodeResult>& results) {
  const double elapsed_before = state_.log.empty() ? 0 : state_.log.back().elapsed;
  const int pop = params_.population, trials = params_.trials, islands = params_.islands;
  const int genomes = islands * pop;
  const std::vector<Genome>& population = state_.population;
  const int generation = state_.generation;
  const std::size_t nw = worlds_.size();
  if (results.size() != static_cast<std::size_t>(GenerationLaneCount(params_))) {
    throw std::invalid_argument("Evolution::Consume: one result per lane of GenerationLanes");
  }
  std::vector<std::vector<double>> per_world;
  const std::vector<double> fit =
      Fitness(results.data(), genomes, nw, trials, params_.aggregate, &per_world);
  // The log is of every island together: the best of all (ties by index), the mean and spread.
  const std::vector<int> all = Ranked(fit, 0, genomes);
  GenerationLog entry;
  entry.generation = generation;
  entry.best = fit[static_cast<std::size_t>(all[0])];
  if (nw > 1) entry.worlds = per_world[static_cast<std::size_t>(all[0])];
  entry.mean = std::accumulate(fit.begin(), fit.end(), 0.0) / genomes;
  double var = 0;
  for (double f : fit) var += (f - entry.mean) * (f - entry.mean);
  entry.spread = std::sqrt(var / genomes);
  const bool validating = !validation_worlds_.empty();
  if (entry.best > state_.best_fitness && !validating) {
    state_.best = ForceIoNeurons(population[static_cast<std::size_t>(all[0])]);
  }
  state_.best_fitness = std::max(state_.best_fitness, entry.best);
  entry.best_so_far = state_.best_fitness;
  if (validating) {
    // Every island's elite's validation fitness; the best genome is the first to raise the
    // best of it.
    const std::vector<double> validation = Fitness(
        results.data() + static_cast<std::size_t>(genomes) * nw * static_cast<std::size_t>(trials),
        islands * params_.elite, validation_worlds_.size(), trials, params_.aggregate, nullptr);
    const double before = state_.log.empty() ? -1 : state_.log.back().best_validation;
    const int top = static_cast<int>(std::max_element(validation.begin(), validation.end()) -
                                     validation.begin());
    entry.validation = validation[static_cast<std::size_t>(top)];
    entry.best_validation = std::max(before, entry.validation);
    if (entry.validation > before) {
      const int island = top / params_.elite, e = top % params_.elite;
      state_.best = ForceIoNeurons(population[static_cast<std::size_t>(island * pop + e)]);
    }
  }

  std::vector<std::vector<int>> orders;
  std::vector<Genome> next;
  for (int island = 0; island < islands; ++island) {
    const std::size_t first = static_cast<std::size_t>(island * pop);
    orders.push_back(Ranked(fit, first, pop));
    const std::vector<double> own(fit.begin() + static_cast<std::ptrdiff_t>(first),
                                  fit.begin() + static_cast<std::ptrdiff_t>(first) + pop);
    for (Genome& g : NextGeneration(island, own, orders.back())) next.push_back(std::move(g));
  }
  // Migration: island i's best replace the last children of island i + 1 (mod the islands).
  if (islands > 1 && (generation + 1) % params_.migrate_every == 0) {
    for (int island = 0; island < islands; ++island) {
      const int to = (island + 1) % islands;
      for (int j = 0; j < params_.migrants; ++j) {
        next[static_cast<std::size_t>(to * pop + pop - 1 - j)] =
            population[static_cast<std::size_t>(
                island * pop +
                orders[static_cast<std::size_t>(island)][static_cast<std::size_t>(j)])];
      }
    }
  }
  state_.population = std::move(next);
  ++state_.generation;
  const double dt =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - step_start_).count();
  entry.elapsed = elapsed_before + dt;
  entry.evaluations_per_second =
      dt > 0 ? static_cast<double>(GenerationLaneCount(params_)) / dt : 0;
  state_.log.push_back(entry);
  return state_.log.back();
}

std::vector<std::pair<std::string, std::string>> Evolution::Identity() const {
  std::vector<std::pair<std::string, std::string>> id;
  for (const ParamOption& o : ParamOptions()) {
    if (o.name == "generations" || o.name == "keep-going" || o.name == "engine" ||
        o.name == "threads" || o.name == "world") {
      continue;
    }
    // One island is the plain GA, whatever the migration settings, so they are not part of it
    // (and a checkpoint without them resumes).
    if (params_.islands == 1 &&
        (o.name == "islands" || o.name == "migrate-every" || o.name == "migrants")) {
      continue;
    }
    for (const std::string& v : OptionValues(o, params_)) id.emplace_back(o.name, v);
  }
  for (const std::string& d : world_digests_) id.emplace_back("world-digest", d);
  return id;
}

std::string Evolution::Checkpoint() const {
  RunState s = state_;
  s.identity = Identity();
  return FormatCheckpoint(s);
}

void Evolution::Restore(const std::string& text, const std::string& name) {
  RunState s = ParseCheckpoint(text, name, params_.islands * params_.population,
                               WorldCount(params_), params_.validation_worlds > 0);
  const auto mine = Identity();
  const auto& theirs = s.identity;
  for (std::size_t k = 0; k < std::max(mine.size(), theirs.size()); ++k) {
    if (k < mine.size() && k < theirs.size() && mine[k] == theirs[k]) continue;
    std::string what;
    if (k < mine.size() && mine[k].first == "world-digest") {
      std::size_t file = 0;
      for (std::size_t j = 0; j < k; ++j) file += mine[j].first == "world-digest";
      what = "the world file " + ShownPath(params_.worlds[file]) +
             " is not the one the run started with (its contents differ)";
    } else if (k < mine.size() && k < theirs.size() && mine[k].first == theirs[k].first) {
      what = "the run was started with " + mine[k].first + " " + ShownPath(theirs[k].second) +
             ", its parameters now say " + ShownPath(mine[k].second);
    } else {
      const auto& entry = k < mine.size() ? mine[k] : theirs[k];
      what = "the run's parameters differ from the ones it was started with, at " + entry.first;
    }
    throw InputError(ShownPath(name) + ": " + what + "; a resume would mix two runs");
  }
  s.identity.clear();
  state_ = std::move(s);
}

}  // namespace codi
