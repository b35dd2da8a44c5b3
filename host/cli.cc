#include "host/cli.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "common/files.h"
#include "common/input_error.h"
#include "format/text_format.h"
#include "host/controller.h"
#include "host/evolution.h"
#include "sim/engine_factory.h"

namespace codi {

Args::Args(const std::vector<std::string>& words, const std::vector<FlagSpec>& specs) {
  std::map<std::string, int> arity{{"help", 0}};
  std::map<std::string, bool> repeatable;
  for (const FlagSpec& s : specs) {
    arity[s.name] = s.values;
    repeatable[s.name] = s.repeatable;
  }
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& w = words[i];
    if (w.size() < 3 || w.compare(0, 2, "--") != 0) {
      throw UsageError("unexpected argument '" + w + "' (see --help)");
    }
    std::string name = w.substr(2);
    auto it = arity.find(name);
    if (it == arity.end()) throw UsageError("unknown option '" + w + "' (see --help)");
    if (values_.count(name) && !repeatable[name]) {
      throw UsageError("option '" + w + "' given twice");
    }
    std::vector<std::string>& vals = values_[name];
    for (int k = 0; k < it->second; ++k) {
      if (i + 1 >= words.size() || (words[i + 1].compare(0, 2, "--") == 0 &&
                                    words[i + 1].size() > 2 && !std::isdigit(words[i + 1][2]))) {
        throw UsageError("option '" + w + "' needs " + std::to_string(it->second) +
                         (it->second == 1 ? " value" : " values"));
      }
      if (words[i + 1].empty()) throw UsageError("option '" + w + "' needs a value, found ''");
      vals.push_back(words[++i]);
    }
  }
}

std::string Args::get(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() || it->second.empty() ? fallback : it->second.front();
}

const std::vector<std::string>& Args::all(const std::string& name) const {
  static const std::vector<std::string> kNone;
  auto it = values_.find(name);
  return it == values_.end() ? kNone : it->second;
}

void Args::require(const std::string& name) const {
  if (!has(name)) throw UsageError("missing option --" + name + " (see --help)");
}

long Args::integer(const std::string& flag, const std::string& text, long lo, long hi) const {
  errno = 0;
  char* end = nullptr;
  long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || v < lo || v > hi ||
      std::isspace(static_cast<unsigned char>(text[0]))) {
    throw UsageError("--" + flag + ": expected an integer " + std::to_string(lo) + ".." +
                     std::to_string(hi) + ", found '" + text + "'");
  }
  return v;
}

double Args::real(const std::string& flag, const std::string& text, double lo, double hi) const {
  errno = 0;
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(v) || v < lo || v > hi) {
    throw UsageError("--" + flag + ": expected a number " + std::to_string(lo) + ".." +
                     std::to_string(hi) + ", found '" + text + "'");
  }
  return v;
}

std::uint64_t Args::seed(const std::string& flag, const std::string& text) const {
  bool digits = !text.empty() && text.size() <= 20;
  for (char c : text) digits = digits && c >= '0' && c <= '9';
  errno = 0;
  const unsigned long long v = digits ? std::strtoull(text.c_str(), nullptr, 10) : 0;
  if (!digits || errno != 0) {
    throw UsageError("--" + flag + ": expected an integer 0..18446744073709551615, found '" + text +
                     "'");
  }
  return v;
}

std::string Args::choice(const std::string& flag, const std::string& text,
                         const std::vector<std::string>& options) const {
  std::string list;
  for (const std::string& o : options) {
    if (o == text) return text;
    list += (list.empty() ? "" : "|") + o;
  }
  throw UsageError("--" + flag + ": expected " + list + ", found '" + text + "'");
}

std::vector<std::string> WorldFlags(const Args& args, bool list_folder) {
  if (args.has("world") && args.has("worlds")) {
    throw UsageError("--world and --worlds cannot be combined (see --help)");
  }
  std::vector<std::string> worlds = args.all("world");
  if (args.has("worlds") && list_folder) {
    const std::string dir = args.get("worlds", "");
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
      throw UsageError("--worlds: '" + dir + "' is not a folder");
    }
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      if (entry.path().extension() == ".world") worlds.push_back(entry.path().string());
    }
    if (ec) throw UsageError("--worlds: cannot list '" + dir + "': " + ec.message());
    std::sort(worlds.begin(), worlds.end());
    if (worlds.empty()) throw UsageError("--worlds: no *.world file in '" + dir + "'");
  }
  std::set<std::string> seen;
  for (const std::string& w : worlds) {
    std::error_code ec;
    const std::filesystem::path canon = std::filesystem::weakly_canonical(w, ec);
    const std::string key = ec ? w : canon.string();
    if (!seen.insert(key).second) throw UsageError("--world: '" + w + "' is given twice");
  }
  return worlds;
}

Dendrite DendriteFlag(const Args& args, Dendrite fallback) {
  if (!args.has("dendrite")) return fallback;
  return args.choice("dendrite", args.get("dendrite", ""), {"xor", "or"}) == "or" ? Dendrite::kOr
                                                                                  : Dendrite::kXor;
}

EvolutionParams ReplayParams(const std::string& params_file, const Args& args) {
  EvolutionParams p;
  if (!params_file.empty()) p = ParseParams(ReadTextFile(params_file), params_file);
  ApplyParamFlags(args, true, &p);
  CheckParams(p);
  return p;
}

Genome ReadModule(const std::string& path, bool controller, bool force_io) {
  Genome g = ReadGenomeFile(path);
  if (!controller) return g;
  if (g.size != kControllerSize) {
    throw InputError(path + ": the controller is " + kControllerSize.str() + ", this genome is " +
                     g.size.str());
  }
  return force_io ? ForceIoNeurons(g) : g;
}

std::unique_ptr<Engine> ControllerEngine(const EvolutionParams& p) {
  EngineOptions lanes_of_trials;
  lanes_of_trials.lanes = p.trials;
  return MakeEngine(p.engine, ControllerMachine(p), lanes_of_trials);
}

std::unique_ptr<Engine> GrownEngine(const std::string& engine, const EvolutionParams& p,
                                    const Genome& genome) {
  MachineParams m;
  m.size = genome.size;
  m.threshold = p.threshold;
  m.dendrite = p.dendrite;
  auto e = MakeEngine(engine, m);
  e->Load(genome);
  // Every step but the last turns some BLANK cell into another type.
  if (!e->GrowUntilStable(genome.size.cells() + 1)) {
    throw std::logic_error("growth did not complete");
  }
  return e;
}

std::vector<FlagSpec> ParamFlags(bool replay, const std::string& except) {
  std::vector<FlagSpec> out;
  for (const ParamOption& o : ParamOptions()) {
    if (o.name == except) continue;
    // A replay runs in one world: its world flag is not repeatable.
    if (!replay || o.replay)
      out.push_back({o.name, o.value.empty() ? 0 : 1, o.repeatable && !replay});
  }
  return out;
}

void ApplyParamFlags(const Args& args, bool replay, EvolutionParams* p) {
  for (const ParamOption& o : ParamOptions()) {
    if ((replay && !o.replay) || !args.has(o.name)) continue;
    try {
      if (o.repeatable) {
        o.clear(*p);
        for (const std::string& v : args.all(o.name)) o.parse(*p, v);
      } else {
        o.parse(*p, o.value.empty() ? "on" : args.get(o.name, ""));
      }
    } catch (const InputError& e) {
      throw UsageError("--" + o.name + ": " + e.what());
    }
  }
}

std::string HelpLine(const std::string& flag, const std::string& help) {
  std::string line = "  " + flag;
  line += line.size() < 21 ? std::string(21 - line.size(), ' ') : "\n" + std::string(21, ' ');
  return line + help + "\n";
}

std::string ParamHelp(bool replay, const std::string& except) {
  const EvolutionParams defaults;
  std::string out;
  for (const ParamOption& o : ParamOptions()) {
    if ((replay && !o.replay) || o.name == except) continue;
    std::string help = o.help;
    if (o.repeatable && replay) {
      help =
          "world file (default: the first world of --params, else the bundled "
          "worlds/default.world)";
    }
    if (!o.repeatable && !o.value.empty()) help += " (default " + o.format(defaults) + ")";
    out += HelpLine("--" + o.name + (o.value.empty() ? "" : " " + o.value), help);
  }
  return out;
}

}  // namespace codi
