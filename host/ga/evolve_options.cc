#include "host/ga/evolve_options.h"

#include <filesystem>
#include <map>

#include "common/tokenizer.h"
#include "sim/engine_types.h"

namespace codi {

const char* const kDefaultWorld = CODI_DEFAULT_WORLD;

namespace {

std::string OnOff(bool v) { return v ? "on" : "off"; }

bool ToOnOff(const std::string& text, const std::string& what) {
  if (text == "on") return true;
  if (text == "off") return false;
  throw InputError("expected " + what + " (on|off), found '" + text.substr(0, 40) + "'");
}

std::string ToChoice(const std::string& text, const std::vector<std::string>& options) {
  std::string list;
  for (const std::string& o : options) {
    if (o == text) return text;
    list += (list.empty() ? "" : "|") + o;
  }
  throw InputError("expected " + list + ", found '" + text.substr(0, 40) + "'");
}

template <class T>
using Field = T& (*)(EvolutionParams&);

ParamOption Int(const char* name, const char* value, const std::string& help, bool replay,
                std::int64_t lo, std::int64_t hi, Field<int> field) {
  return {name,
          value,
          help + ", " + std::to_string(lo) + ".." + std::to_string(hi),
          replay,
          [field](EvolutionParams p) { return std::to_string(field(p)); },
          [field, lo, hi](EvolutionParams& p, const std::string& text) {
            field(p) = static_cast<int>(ToInteger(text, lo, hi, "an integer"));
          }};
}

ParamOption Real(const char* name, const char* value, const std::string& help, double lo, double hi,
                 Field<double> field) {
  return {name,
          value,
          help + ", " + FormatReal(lo) + ".." + FormatReal(hi),
          false,
          [field](EvolutionParams p) { return FormatReal(field(p)); },
          [field, lo, hi](EvolutionParams& p, const std::string& text) {
            field(p) = ToReal(text, lo, hi, "a number");
          }};
}

// A range of the random arenas, "LO:HI" in mm.
ParamOption ArenaRange(const char* name, const std::string& help, double lo, double hi,
                       double robot::RandomWorldOptions::*low,
                       double robot::RandomWorldOptions::*high) {
  ParamOption o{
      name,
      "LO:HI",
      help + ", " + FormatReal(lo) + ".." + FormatReal(hi) + " mm",
      false,
      [low, high](const EvolutionParams& p) {
        return FormatReal(p.arenas.*low) + ":" + FormatReal(p.arenas.*high);
      },
      [low, high, lo, hi](EvolutionParams& p, const std::string& text) {
        const std::size_t colon = text.find(':');
        if (colon == std::string::npos) {
          throw InputError("expected LO:HI, found '" + text.substr(0, 40) + "'");
        }
        const double a = ToReal(text.substr(0, colon), lo, hi, "a length");
        const double b = ToReal(text.substr(colon + 1), lo, hi, "a length");
        if (a > b) {
          throw InputError("expected LO:HI with LO <= HI, found '" + text.substr(0, 40) + "'");
        }
        p.arenas.*low = a;
        p.arenas.*high = b;
      }};
  o.optional = true;
  return o;
}

const std::vector<ParamOption>& Table() {
  static const std::vector<ParamOption> kTable = {
      [] {
        ParamOption o{
            "world",
            "W",
            "world file, repeatable: fitness over every world (default: the bundled "
            "worlds/default.world)",
            true,
            [](const EvolutionParams& p) {
              std::string all;
              for (const std::string& w : p.worlds) all += (all.empty() ? "" : "\n") + w;
              return all;
            },
            [](EvolutionParams& p, const std::string& text) {
              if (text.empty() || text.find('\n') != std::string::npos) {
                throw InputError("expected a world file, found '" + text.substr(0, 40) + "'");
              }
              p.worlds.push_back(text);
            },
            true};
        o.repeatable = true;
        o.clear = [](EvolutionParams& p) { p.worlds.clear(); };
        return o;
      }(),
      Int("population", "P", "genomes per generation", false, 2, 4096,
          [](EvolutionParams& p) -> int& { return p.population; }),
      Int("generations", "G", "generations", false, 1, 1000000,
          [](EvolutionParams& p) -> int& { return p.generations; }),
      {"seed", "S", "seed of the run: genomes, GA, trial starts and noise, 0..2^64-1", true,
       [](const EvolutionParams& p) { return std::to_string(p.seed); },
       [](EvolutionParams& p, const std::string& text) { p.seed = ToUnsigned(text, "a seed"); }},
      Real("density", "P", "neuron-seed probability per cell", 0, 1,
           [](EvolutionParams& p) -> double& { return p.density; }),
      Real("mutation", "P", "mutation probability per cell", 0, 1,
           [](EvolutionParams& p) -> double& { return p.mutation; }),
      Real("crossover", "P", "two-point crossover probability", 0, 1,
           [](EvolutionParams& p) -> double& { return p.crossover; }),
      Int("tournament", "K", "tournament size, at most the population", false, 1, 4096,
          [](EvolutionParams& p) -> int& { return p.tournament; }),
      Int("elite", "N", "best genomes kept unchanged, less than the population", false, 0, 4095,
          [](EvolutionParams& p) -> int& { return p.elite; }),
      Int("trials", "N", "start poses per genome, fitness is the mean", false, 1, 64,
          [](EvolutionParams& p) -> int& { return p.trials; }),
      Int("settle", "K", "signaling steps per sensor sample", true, 1, 1000,
          [](EvolutionParams& p) -> int& { return p.episode.settle; }),
      Int("max-samples", "N", "sensor samples (robot steps) per episode", true, 1, 10000000,
          [](EvolutionParams& p) -> int& { return p.episode.max_samples; }),
      [] {
        ParamOption o = Int("stall", "K",
                            "end an episode after K samples without getting further round the "
                            "loop (0: never)",
                            true, 0, 10000000,
                            [](EvolutionParams& p) -> int& { return p.episode.stall_samples; });
        o.optional = true;
        return o;
      }(),
      {"noise", "on|off", "sensor and motor noise", true,
       [](const EvolutionParams& p) { return OnOff(p.episode.noise); },
       [](EvolutionParams& p, const std::string& text) {
         p.episode.noise = ToOnOff(text, "noise");
       }},
      {"input-coding", "C",
       "range (spec 8: a region per distance) or binary (the face centre, when far)", true,
       [](const EvolutionParams& p) {
         return std::string(p.episode.coding == InputCoding::kBinary ? "binary" : "range");
       },
       [](EvolutionParams& p, const std::string& text) {
         p.episode.coding = ToChoice(text, {"range", "binary"}) == "binary" ? InputCoding::kBinary
                                                                            : InputCoding::kRange;
       },
       false, true},
      [] {
        ParamOption o =
            Int("binary-threshold", "S",
                "binary coding: inject when the scaled value (1 near, 32 far) exceeds S", true, 0,
                32, [](EvolutionParams& p) -> int& { return p.episode.binary_threshold; });
        o.optional = true;
        return o;
      }(),
      Int("threshold", "T", "neuron threshold", true, 0, kMaxThreshold,
          [](EvolutionParams& p) -> int& { return p.threshold; }),
      {"dendrite", "M", "dendrite combine, xor or or", true,
       [](const EvolutionParams& p) { return std::string(DendriteName(p.dendrite)); },
       [](EvolutionParams& p, const std::string& text) {
         p.dendrite = ToChoice(text, {"xor", "or"}) == "or" ? Dendrite::kOr : Dendrite::kXor;
       }},
      {"engine", "E", "packed, reference or verilator (results are the same)", true,
       [](const EvolutionParams& p) { return p.engine; },
       [](EvolutionParams& p, const std::string& text) {
         p.engine = ToChoice(text, EngineNames());
       }},
      Int("threads", "N", "packed engine threads", false, 1, kMaxThreads,
          [](EvolutionParams& p) -> int& { return p.threads; }),
      {"keep-going", "", "run every generation even after a full lap", false,
       [](const EvolutionParams& p) { return OnOff(p.keep_going); },
       [](EvolutionParams& p, const std::string& text) {
         p.keep_going = ToOnOff(text, "keep-going");
       }},
      [] {
        ParamOption o = Int(
            "random-worlds", "N",
            "random arenas added to the worlds (codi world --random; arena k has shape k mod 4)",
            false, 0, 64, [](EvolutionParams& p) -> int& { return p.random_worlds; });
        o.optional = true;
        return o;
      }(),
      [] {
        ParamOption o =
            Int("random-every", "K",
                "a new set of random arenas, trial start poses and noise every K generations (0: "
                "one set)",
                false, 0, 1000000, [](EvolutionParams& p) -> int& { return p.random_every; });
        o.optional = true;
        return o;
      }(),
      ArenaRange("random-width-range", "corridor widths of the random arenas", 80, 1000,
                 &robot::RandomWorldOptions::width_lo, &robot::RandomWorldOptions::width_hi),
      ArenaRange("random-size-range",
                 "sides of the random arenas' outer boxes (LO at least 2.5 x the widest corridor)",
                 300, 10000, &robot::RandomWorldOptions::size_lo,
                 &robot::RandomWorldOptions::size_hi),
      [] {
        ParamOption o =
            Int("validation-worlds", "N",
                "a validation set: the world files and N random arenas of its own; "
                "the elite is validated every generation, the best genome and the "
                "stop go by it (0: none)",
                false, 0, 64, [](EvolutionParams& p) -> int& { return p.validation_worlds; });
        o.optional = true;
        return o;
      }(),
      {"aggregate", "mean|min", "fitness over the worlds: their mean or their minimum", false,
       [](const EvolutionParams& p) {
         return std::string(p.aggregate == Aggregate::kMin ? "min" : "mean");
       },
       [](EvolutionParams& p, const std::string& text) {
         p.aggregate =
             ToChoice(text, {"mean", "min"}) == "min" ? Aggregate::kMin : Aggregate::kMean;
       },
       false, true},
      [] {
        ParamOption o =
            Int("islands", "K",
                "populations evolving side by side, each of --population genomes and its own "
                "stream of the seed, trading migrants in a ring (1: one population)",
                false, 1, 64, [](EvolutionParams& p) -> int& { return p.islands; });
        o.optional = true;
        return o;
      }(),
      [] {
        ParamOption o = Int("migrate-every", "M", "generations between migrations", false, 1,
                            1000000, [](EvolutionParams& p) -> int& { return p.migrate_every; });
        o.optional = true;
        return o;
      }(),
      [] {
        ParamOption o = Int("migrants", "J",
                            "each island's best genomes copied to the next island at a "
                            "migration, replacing its last children",
                            false, 0, 4096, [](EvolutionParams& p) -> int& { return p.migrants; });
        o.optional = true;
        return o;
      }(),
  };
  return kTable;
}

}  // namespace

const std::vector<ParamOption>& ParamOptions() { return Table(); }

std::vector<std::string> OptionValues(const ParamOption& o, const EvolutionParams& p) {
  const std::string text = o.format(p);
  if (!o.repeatable) return {text};
  std::vector<std::string> values;
  std::size_t from = 0;
  for (;;) {
    const std::size_t end = text.find('\n', from);
    values.push_back(text.substr(from, end - from));
    if (end == std::string::npos) return values;
    from = end + 1;
  }
}

int WorldCount(const EvolutionParams& p) {
  return static_cast<int>(p.worlds.size()) + p.random_worlds;
}

int ValidationWorldCount(const EvolutionParams& p) {
  return p.validation_worlds > 0 ? static_cast<int>(p.worlds.size()) + p.validation_worlds : 0;
}

long GenerationLaneCount(const EvolutionParams& p) {
  return static_cast<long>(p.trials) * p.islands *
         (static_cast<long>(p.population) * WorldCount(p) +
          static_cast<long>(p.elite) * ValidationWorldCount(p));
}

std::string FormatParams(const EvolutionParams& p) {
  std::string out = "codi-evolve 1\n";
  for (const ParamOption& o : Table()) {
    for (const std::string& v : OptionValues(o, p)) {
      out += o.name + " " + (o.quoted ? Quote(v) : v) + "\n";
    }
  }
  return out;
}

EvolutionParams ParseParams(const std::string& text, const std::string& name) {
  const Tokenizer tz(text, name);
  const std::vector<Line>& lines = tz.lines();
  if (lines.empty() || lines[0].tokens.size() != 2 || lines[0].tokens[0].text != "codi-evolve" ||
      lines[0].tokens[1].text != "1" || lines[0].tokens[0].quoted) {
    tz.Fail(lines.empty() ? 1 : lines[0].number, "expected the header 'codi-evolve 1'");
  }
  EvolutionParams p;
  std::map<std::string, int> seen;  // key -> line
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const Line& line = lines[k];
    const std::string& key = line.tokens[0].text;
    if (line.tokens.size() != 2 || line.tokens[0].quoted) {
      tz.Fail(line.number,
              "expected 'key value', found " + std::to_string(line.tokens.size()) + " tokens");
    }
    const ParamOption* option = nullptr;
    for (const ParamOption& o : Table()) {
      if (o.name == key) option = &o;
    }
    if (!option) tz.Fail(line.number, "unknown key '" + key.substr(0, 40) + "'");
    auto [it, fresh] = seen.emplace(key, line.number);
    if (fresh && option->repeatable) option->clear(p);
    if (!fresh && !option->repeatable) {
      tz.Fail(line.number,
              "'" + key + "' given twice (first on line " + std::to_string(it->second) + ")");
    }
    try {
      option->parse(p, line.tokens[1].text);
    } catch (const InputError& e) {
      tz.Fail(line.number, "'" + key + "': " + e.what());
    }
  }
  for (const ParamOption& o : Table()) {
    if (!seen.count(o.name) && !o.optional) tz.Fail(tz.last_line(), "missing '" + o.name + "'");
  }
  try {
    CheckParams(p);
  } catch (const std::invalid_argument& e) {
    tz.Fail(tz.last_line(), e.what());
  }
  return p;
}

void CheckParams(const EvolutionParams& p) {
  for (const ParamOption& o : Table()) {
    EvolutionParams copy = p;
    if (o.repeatable) o.clear(copy);
    try {
      for (const std::string& v : OptionValues(o, p)) o.parse(copy, v);
    } catch (const InputError& e) {
      throw std::invalid_argument(o.name + ": " + e.what());
    }
  }
  if (p.worlds.empty()) throw std::invalid_argument("world: expected at least one world file");
  for (std::size_t i = 0; i < p.worlds.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (std::filesystem::path(p.worlds[i]).lexically_normal() ==
          std::filesystem::path(p.worlds[j]).lexically_normal()) {
        throw std::invalid_argument("world: '" + p.worlds[i] + "' is given twice");
      }
    }
  }
  if (p.tournament > p.population) {
    throw std::invalid_argument("tournament " + std::to_string(p.tournament) +
                                " is larger than the population " + std::to_string(p.population));
  }
  if (p.elite >= p.population) {
    throw std::invalid_argument("elite " + std::to_string(p.elite) +
                                " is not less than the population " + std::to_string(p.population));
  }
  if (p.islands > 1 && p.migrants > p.population - p.elite) {
    throw std::invalid_argument("migrants " + std::to_string(p.migrants) +
                                " are more than the children of an island (population " +
                                std::to_string(p.population) + " less elite " +
                                std::to_string(p.elite) + ")");
  }
  try {
    robot::CheckRandomWorldOptions(p.arenas);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("random-size-range: ") + e.what());
  }
  if (p.validation_worlds > 0 && p.elite == 0) {
    throw std::invalid_argument(
        "validation-worlds: the elite is what is validated, so it needs "
        "elite 1 or more");
  }
  const long lanes = GenerationLaneCount(p);
  if (lanes > kMaxLanes) {
    throw std::invalid_argument(
        std::string(p.islands > 1 ? "islands x " : "") +
        (p.validation_worlds > 0 ? "population x trials x worlds and validation ("
                                 : "population x trials x worlds (") +
        std::to_string(lanes) + " lanes) is more than " + std::to_string(kMaxLanes));
  }
}

}  // namespace codi
