#include "host/evolution.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "format/random_genome.h"
#include "sim/engine_checks.h"
#include "sim/engine_factory.h"

namespace codi {

namespace {

// Stream tags, so that no two uses of (seed, generation, ...) share a stream.
enum Stream : std::uint64_t { kInit = 1, kSelect = 2, kChild = 3, kNoise = 4, kTrial = 5 };

std::uint64_t StreamSeed(std::uint64_t seed, Stream s, std::uint64_t a, std::uint64_t b = 0,
                         std::uint64_t c = 0) {
  return DeriveSeed(DeriveSeed(DeriveSeed(DeriveSeed(seed, s), a), b), c);
}

std::string Real(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string Hex(const Genome& g) {
  static const char digits[] = "0123456789abcdef";
  std::string out;
  out.reserve(g.genes.size() * 2);
  for (std::uint8_t b : g.genes) {
    out += digits[b >> 4];
    out += digits[b & 15];
  }
  return out;
}

Genome FromHex(const std::string& text, const std::string& where) {
  Genome g;
  g.size = kControllerSize;
  const std::size_t n = static_cast<std::size_t>(kControllerSize.cells());
  if (text.size() != 2 * n)
    throw std::invalid_argument(where + ": expected " + std::to_string(n) + " genes");
  auto val = [&](char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    throw std::invalid_argument(where + ": expected hex digits");
  };
  g.genes.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    g.genes[i] = static_cast<std::uint8_t>(val(text[2 * i]) * 16 + val(text[2 * i + 1]));
  }
  return g;
}

}  // namespace

const char* const kDefaultWorld = CODI_DEFAULT_WORLD;

std::string FormatParams(const EvolutionParams& p) {
  std::ostringstream s;
  s << "codi-evolve 1\n"
    << "world " << p.world << "\n"
    << "population " << p.population << "\n"
    << "generations " << p.generations << "\n"
    << "seed " << p.seed << "\n"
    << "density " << Real(p.density) << "\n"
    << "mutation " << Real(p.mutation) << "\n"
    << "crossover " << Real(p.crossover) << "\n"
    << "tournament " << p.tournament << "\n"
    << "elite " << p.elite << "\n"
    << "trials " << p.trials << "\n"
    << "settle " << p.episode.settle << "\n"
    << "max-samples " << p.episode.max_samples << "\n"
    << "noise " << (p.episode.noise ? "on" : "off") << "\n"
    << "threshold " << p.threshold << "\n"
    << "dendrite " << (p.dendrite == Dendrite::kOr ? "or" : "xor") << "\n"
    << "engine " << p.engine << "\n"
    << "threads " << p.threads << "\n"
    << "keep-going " << (p.keep_going ? "on" : "off") << "\n";
  return s.str();
}

EvolutionParams ParseParams(const std::string& text, const std::string& name) {
  EvolutionParams p;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  std::map<std::string, std::string> kv;
  while (std::getline(in, line)) {
    ++n;
    std::istringstream w(line);
    std::string key, value, extra;
    if (!(w >> key)) continue;
    const std::string at = name + ":" + std::to_string(n);
    if (n == 1) {
      if (key != "codi-evolve" || !(w >> value) || value != "1") {
        throw std::invalid_argument(at + ": expected the header 'codi-evolve 1'");
      }
      continue;
    }
    if (!(w >> value) || (w >> extra)) throw std::invalid_argument(at + ": expected 'key value'");
    kv[key] = value;
  }
  if (n == 0) throw std::invalid_argument(name + ":0: expected the header 'codi-evolve 1'");
  auto get = [&](const char* key) {
    auto it = kv.find(key);
    if (it == kv.end()) throw std::invalid_argument(name + ": missing '" + key + "'");
    return it->second;
  };
  auto integer = [&](const char* key) {
    const std::string v = get(key);
    char* end = nullptr;
    const long long x = std::strtoll(v.c_str(), &end, 10);
    if (v.empty() || *end) throw std::invalid_argument(name + ": '" + key + "' is not an integer");
    return x;
  };
  auto real = [&](const char* key) {
    const std::string v = get(key);
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || *end) throw std::invalid_argument(name + ": '" + key + "' is not a number");
    return x;
  };
  auto choice = [&](const char* key, const std::vector<std::string>& options) {
    const std::string v = get(key);
    std::string list;
    for (const std::string& o : options) {
      if (o == v) return v;
      list += (list.empty() ? "" : "|") + o;
    }
    throw std::invalid_argument(name + ": '" + key + "' must be " + list + ", found '" + v + "'");
  };
  p.world = get("world");
  p.population = static_cast<int>(integer("population"));
  p.generations = static_cast<int>(integer("generations"));
  {
    const std::string v = get("seed");
    char* end = nullptr;
    errno = 0;
    p.seed = std::strtoull(v.c_str(), &end, 10);
    if (v.empty() || *end || v[0] == '-' || errno == ERANGE)
      throw std::invalid_argument(name + ": 'seed' is not an integer 0..2^64-1");
  }
  p.density = real("density");
  p.mutation = real("mutation");
  p.crossover = real("crossover");
  p.tournament = static_cast<int>(integer("tournament"));
  p.elite = static_cast<int>(integer("elite"));
  p.trials = static_cast<int>(integer("trials"));
  p.episode.settle = static_cast<int>(integer("settle"));
  p.episode.max_samples = static_cast<int>(integer("max-samples"));
  p.episode.noise = choice("noise", {"on", "off"}) == "on";
  p.threshold = static_cast<int>(integer("threshold"));
  p.dendrite = choice("dendrite", {"xor", "or"}) == "or" ? Dendrite::kOr : Dendrite::kXor;
  p.engine = choice("engine", EngineNames());
  p.threads = static_cast<int>(integer("threads"));
  p.keep_going = choice("keep-going", {"on", "off"}) == "on";
  CheckParams(p);
  return p;
}

void CheckParams(const EvolutionParams& p) {
  auto range = [](const char* what, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi)) {
      std::ostringstream s;
      s << what << " " << v << " is out of range (" << lo << ".." << hi << ")";
      throw std::invalid_argument(s.str());
    }
  };
  range("population", p.population, 2, 4096);
  range("generations", p.generations, 1, 1000000);
  range("density", p.density, 0, 1);
  range("mutation", p.mutation, 0, 1);
  range("crossover", p.crossover, 0, 1);
  range("tournament", p.tournament, 1, p.population);
  range("elite", p.elite, 0, p.population - 1);
  range("trials", p.trials, 1, 64);
  range("settle", p.episode.settle, 1, 1000);
  range("max-samples", p.episode.max_samples, 1, 10000000);
  range("threshold", p.threshold, 0, 6);
  range("threads", p.threads, 1, kMaxThreads);
  if (p.population * p.trials > kMaxLanes)
    throw std::invalid_argument("population x trials is too large");
}

robot::Pose TrialStart(const robot::World& world, std::uint64_t seed, int trial) {
  robot::Pose start = world.start();
  if (trial == 0) return start;
  SplitMix64 rng(StreamSeed(seed, kTrial, static_cast<std::uint64_t>(trial)));
  for (int attempt = 0; attempt < 100; ++attempt) {
    robot::Pose p = start;
    p.p += robot::Vec2(40 * rng.uniform() - 20, 40 * rng.uniform() - 20);
    p.heading += (30 * rng.uniform() - 15) * M_PI / 180;
    if (world.Clearance(p.p) > robot::kBodyRadius + 5) return p;
  }
  return start;
}

Evolution::Evolution(const EvolutionParams& params)
    : params_(params), world_(robot::ReadWorldFile(params.world)) {
  CheckParams(params_);
  MachineParams m;
  m.size = kControllerSize;
  m.threshold = params_.threshold;
  m.dendrite = params_.dendrite;
  EngineOptions o;
  o.lanes = params_.population * params_.trials;
  o.threads = params_.threads;
  engine_ = MakeEngine(params_.engine, m, o);
  best_.size = kControllerSize;
}

void Evolution::Start() {
  generation_ = 0;
  population_.clear();
  for (int i = 0; i < params_.population; ++i) {
    population_.push_back(RandomGenome(
        kControllerSize, StreamSeed(params_.seed, kInit, static_cast<std::uint64_t>(i)),
        params_.density));
  }
  log_.clear();
  best_fitness_ = -1;
}

bool Evolution::Done() const {
  return generation_ >= params_.generations || (!params_.keep_going && best_fitness_ >= 1.0);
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

const GenerationLog& Evolution::Step(double elapsed_before) {
  const auto t0 = std::chrono::steady_clock::now();
  const int pop = params_.population, trials = params_.trials;
  std::vector<Genome> lanes;
  std::vector<LaneStart> starts;
  for (int i = 0; i < pop; ++i) {
    for (int t = 0; t < trials; ++t) {
      lanes.push_back(population_[static_cast<std::size_t>(i)]);
      starts.push_back({TrialStart(world_, params_.seed, t),
                        StreamSeed(params_.seed, kNoise, static_cast<std::uint64_t>(generation_),
                                   static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(t))});
    }
  }
  const std::vector<EpisodeResult> results =
      RunEpisodes(*engine_, lanes, world_, starts, params_.episode, nullptr);
  std::vector<double> fit(static_cast<std::size_t>(pop), 0.0);
  for (int i = 0; i < pop; ++i) {
    double sum = 0;
    for (int t = 0; t < trials; ++t)
      sum += results[static_cast<std::size_t>(i * trials + t)].fitness;
    fit[static_cast<std::size_t>(i)] = sum / trials;
  }
  // Rank: best first, ties by index.
  std::vector<int> order(static_cast<std::size_t>(pop));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return fit[static_cast<std::size_t>(a)] > fit[static_cast<std::size_t>(b)];
  });
  GenerationLog entry;
  entry.generation = generation_;
  entry.best = fit[static_cast<std::size_t>(order[0])];
  entry.mean = std::accumulate(fit.begin(), fit.end(), 0.0) / pop;
  double var = 0;
  for (double f : fit) var += (f - entry.mean) * (f - entry.mean);
  entry.spread = std::sqrt(var / pop);
  if (entry.best > best_fitness_) {
    best_fitness_ = entry.best;
    best_ = ForceIoNeurons(population_[static_cast<std::size_t>(order[0])]);
  }
  entry.best_so_far = best_fitness_;

  // The next generation: the elite unchanged, then children of tournament winners.
  std::vector<Genome> next;
  for (int e = 0; e < params_.elite; ++e)
    next.push_back(population_[static_cast<std::size_t>(order[static_cast<std::size_t>(e)])]);
  const std::size_t cells = static_cast<std::size_t>(kControllerSize.cells());
  for (int c = params_.elite; c < pop; ++c) {
    SplitMix64 rng(StreamSeed(params_.seed, kChild, static_cast<std::uint64_t>(generation_),
                              static_cast<std::uint64_t>(c)));
    auto pick = [&]() {
      int winner = static_cast<int>(rng.below(static_cast<std::uint32_t>(pop)));
      for (int k = 1; k < params_.tournament; ++k) {
        const int other = static_cast<int>(rng.below(static_cast<std::uint32_t>(pop)));
        const double fo = fit[static_cast<std::size_t>(other)],
                     fw = fit[static_cast<std::size_t>(winner)];
        if (fo > fw || (fo == fw && other < winner)) winner = other;
      }
      return population_[static_cast<std::size_t>(winner)];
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
  population_ = std::move(next);
  ++generation_;
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  entry.elapsed = elapsed_before + dt;
  entry.evaluations_per_second = dt > 0 ? pop * trials / dt : 0;
  log_.push_back(entry);
  return log_.back();
}

std::string Evolution::Checkpoint() const {
  std::ostringstream s;
  s << "codi-checkpoint 1\n"
    << "generation " << generation_ << "\n"
    << "best-fitness " << Real(best_fitness_) << "\n"
    << "best " << Hex(best_) << "\n";
  for (const GenerationLog& e : log_) {
    s << "log " << e.generation << " " << Real(e.best) << " " << Real(e.mean) << " "
      << Real(e.spread) << " " << Real(e.best_so_far) << " " << Real(e.elapsed) << " "
      << Real(e.evaluations_per_second) << "\n";
  }
  for (const Genome& g : population_) s << "genome " << Hex(g) << "\n";
  return s.str();
}

void Evolution::Restore(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  std::vector<Genome> pop;
  std::vector<GenerationLog> log;
  int generation = -1;
  double best_fitness = -2;
  Genome best;
  while (std::getline(in, line)) {
    ++n;
    const std::string at = name + ":" + std::to_string(n);
    std::istringstream w(line);
    std::string key;
    if (!(w >> key)) continue;
    if (n == 1) {
      std::string v;
      if (key != "codi-checkpoint" || !(w >> v) || v != "1") {
        throw std::invalid_argument(at + ": expected the header 'codi-checkpoint 1'");
      }
    } else if (key == "generation") {
      if (!(w >> generation)) throw std::invalid_argument(at + ": expected a generation");
    } else if (key == "best-fitness") {
      if (!(w >> best_fitness)) throw std::invalid_argument(at + ": expected a number");
    } else if (key == "best") {
      std::string hex;
      w >> hex;
      best = FromHex(hex, at);
    } else if (key == "log") {
      GenerationLog e;
      if (!(w >> e.generation >> e.best >> e.mean >> e.spread >> e.best_so_far >> e.elapsed >>
            e.evaluations_per_second)) {
        throw std::invalid_argument(at + ": expected a log entry of 7 numbers");
      }
      log.push_back(e);
    } else if (key == "genome") {
      std::string hex;
      w >> hex;
      pop.push_back(FromHex(hex, at));
    } else {
      throw std::invalid_argument(at + ": unknown entry '" + key + "'");
    }
  }
  if (n == 0) throw std::invalid_argument(name + ":0: expected the header 'codi-checkpoint 1'");
  if (generation < 0 || static_cast<int>(log.size()) != generation) {
    throw std::invalid_argument(name + ": the generation and the log disagree");
  }
  if (static_cast<int>(pop.size()) != params_.population) {
    throw std::invalid_argument(name + ": expected " + std::to_string(params_.population) +
                                " genomes, found " + std::to_string(pop.size()));
  }
  generation_ = generation;
  population_ = std::move(pop);
  log_ = std::move(log);
  best_ = best;
  best_fitness_ = best_fitness;
}

}  // namespace codi
