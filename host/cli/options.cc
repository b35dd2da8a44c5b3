#include "host/cli/options.h"

#include <stdexcept>

#include "common/tokenizer.h"
#include "host/ga/evolve_options.h"

namespace codi {

Option TextOption(const std::string& name, const std::string& values, const std::string& help,
                  int count) {
  Option o;
  o.name = name;
  o.values = values;
  o.help = help;
  o.count = count;
  return o;
}

Option IntegerOption(const std::string& name, const std::string& values, long lo, long hi,
                     const std::string& fallback, const std::string& help, int count) {
  Option o = TextOption(name, values, help);
  o.kind = Option::Kind::kInteger;
  o.lo = static_cast<double>(lo);
  o.hi = static_cast<double>(hi);
  o.fallback = fallback;
  o.count = count;
  return o;
}

Option RealOption(const std::string& name, const std::string& values, double lo, double hi,
                  const std::string& fallback, const std::string& help, int count) {
  Option o = TextOption(name, values, help);
  o.kind = Option::Kind::kReal;
  o.lo = lo;
  o.hi = hi;
  o.fallback = fallback;
  o.count = count;
  return o;
}

Option ChoiceOption(const std::string& name, const std::vector<std::string>& choices,
                    const std::string& fallback, const std::string& help) {
  std::string values;
  for (const std::string& c : choices) values += (values.empty() ? "" : "|") + c;
  Option o = TextOption(name, values, help);
  o.kind = Option::Kind::kChoice;
  o.choices = choices;
  o.fallback = fallback;
  return o;
}

Option SeedOption(const std::string& name, const std::string& fallback, const std::string& help) {
  Option o = TextOption(name, "N", help);
  o.kind = Option::Kind::kSeed;
  o.fallback = fallback;
  return o;
}

Option SwitchOption(const std::string& name, const std::string& help) {
  Option o = TextOption(name, "", help);
  o.kind = Option::Kind::kSwitch;
  o.count = 0;
  return o;
}

Option Required(Option o) {
  o.required = true;
  return o;
}

Option Repeatable(Option o) {
  o.repeatable = true;
  return o;
}

std::vector<Option> ParamTableOptions(bool replay, const std::string& except) {
  const EvolutionParams defaults;
  std::vector<Option> out;
  for (const ParamOption& p : ParamOptions()) {
    if ((replay && !p.replay) || p.name == except) continue;
    std::string help = p.help;
    if (p.repeatable && replay) {
      help =
          "world file (default: the first world of --params, else the bundled "
          "worlds/default.world)";
    }
    if (!p.repeatable && !p.value.empty()) help += " (default " + p.format(defaults) + ")";
    Option o = p.value.empty() ? SwitchOption(p.name, help) : TextOption(p.name, p.value, help);
    o.repeatable = p.repeatable && !replay;
    out.push_back(o);
  }
  return out;
}

std::vector<Option> operator+(std::vector<Option> a, const std::vector<Option>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

OptionTable::OptionTable(std::vector<Option> options) : options_(std::move(options)) {}

Args OptionTable::Parse(const std::vector<std::string>& words) const {
  std::vector<FlagSpec> flags;
  for (const Option& o : options_) flags.push_back({o.name, o.count, o.repeatable});
  Args args(words, flags);
  if (args.help()) return args;
  for (const Option& o : options_) {
    if (o.required) args.require(o.name);
  }
  return args;
}

std::string OptionTable::Help() const {
  std::string out;
  for (const Option& o : options_) {
    std::string help = o.help;
    std::string range;
    if (o.kind == Option::Kind::kInteger || o.kind == Option::Kind::kReal) {
      range = FormatReal(o.lo) + ".." + FormatReal(o.hi);
    } else if (o.kind == Option::Kind::kSeed) {
      range = "0..2^64-1";
    }
    if (!o.fallback.empty()) {
      range += (range.empty() ? "default " : ", default ") + o.fallback;
    }
    if (!range.empty()) help += " (" + range + ")";
    out += HelpLine("--" + o.name + (o.values.empty() ? "" : " " + o.values), help);
  }
  return out;
}

const Option& OptionTable::Find(const std::string& name, Option::Kind kind) const {
  for (const Option& o : options_) {
    if (o.name == name && o.kind == kind) return o;
  }
  throw std::logic_error("no option --" + name + " of that kind in the table");
}

std::string OptionTable::Value(const Args& args, const Option& o, int k) const {
  const std::vector<std::string>& given = args.all(o.name);
  if (static_cast<std::size_t>(k) < given.size()) return given[static_cast<std::size_t>(k)];
  return o.fallback;
}

long OptionTable::Integer(const Args& args, const std::string& name, int k) const {
  const Option& o = Find(name, Option::Kind::kInteger);
  return args.integer(name, Value(args, o, k), static_cast<long>(o.lo), static_cast<long>(o.hi));
}

double OptionTable::Real(const Args& args, const std::string& name, int k) const {
  const Option& o = Find(name, Option::Kind::kReal);
  return args.real(name, Value(args, o, k), o.lo, o.hi);
}

std::string OptionTable::Text(const Args& args, const std::string& name) const {
  return Value(args, Find(name, Option::Kind::kText), 0);
}

std::string OptionTable::Choice(const Args& args, const std::string& name) const {
  const Option& o = Find(name, Option::Kind::kChoice);
  return args.choice(name, Value(args, o, 0), o.choices);
}

std::uint64_t OptionTable::Seed(const Args& args, const std::string& name) const {
  const Option& o = Find(name, Option::Kind::kSeed);
  return args.seed(name, Value(args, o, 0));
}

}  // namespace codi
