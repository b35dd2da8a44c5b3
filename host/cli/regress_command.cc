// codi regress: the cycle-accurate regression of the cell rule between engines.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

#include "common/files.h"
#include "common/printf.h"
#include "common/progress.h"
#include "format/text_format.h"
#include "host/cli/cli.h"
#include "host/cli/commands.h"
#include "host/cli/options.h"
#include "host/regress/icarus.h"
#include "host/regress/regress.h"
#include "sim/engine_factory.h"
#include "sim/engine_types.h"

namespace codi {

namespace {

// The exit status of a divergence (1 and 2 are a bad file and a bad command line).
constexpr int kDiverged = 3;

const char kHelpHead[] =
    R"(usage: codi regress [--engines E1,E2[,...]] [--cases N] [--seed S] [--size XxYxZ[,...]]
                    [--threshold LO:HI] [--dendrite xor,or] [--steps N] [--out DIR]
       codi regress --genome G [--inject F] [--clamp F] [--threshold T] [--dendrite M] ...

Runs the same cases on two or more engines side by side and compares every cell of every
case after loading (step 0), after every growth step and after every signaling step.
Cases are drawn from the seed: random genomes, inject bits on each signaling step and
clamp bits, on machines drawn from the sizes, thresholds and dendrite modes given (64
cases share a machine and run as one batch of lanes); or one case comes from files.
When every engine agrees on every step, a summary table and exit status 0. At the first
divergence: the case, the step, the cell and its fields on each engine, and the cell's
neighbourhood before the step, then the case shrunk to a small one that still diverges,
written to DIR (case.genome, case.inject, case.clamp and commands.txt, one codi run
command per engine), and exit status 3.

)";

const OptionTable& RegressOptionTable() {
  static const OptionTable table({
      TextOption("engines", "LIST",
                 "engines compared, comma-separated: reference, verilator, packed, icarus (the "
                 "RTL under Icarus Verilog), icarus-synth, icarus-ice40 (its gate-level netlists, "
                 "5x5x5, once the tests have built them) (default reference,packed)"),
      IntegerOption("cases", "N", 1, 100000000, "256", "cases drawn"),
      SeedOption("seed", "1", "seed of the cases"),
      TextOption("size", "LIST", "grid sizes drawn from, e.g. 5x5x5,8x8x8 (default 5x5x5)"),
      TextOption("threshold", "LO:HI",
                 "thresholds drawn from, 0..6 (default 0:6; with --genome one, default 2)"),
      TextOption("dendrite", "LIST",
                 "dendrite modes drawn from: xor, or or xor,or (default xor,or; with --genome "
                 "one, default xor)"),
      IntegerOption("steps", "N", 0, 100000, "24", "signaling steps per case"),
      IntegerOption("growth", "N", 1, 1000000, "200",
                    "growth steps at most (growth ends at the first that changes nothing)"),
      RealOption("density", "P", 0, 1, "0.15", "neuron seeds per cell of the random genomes"),
      RealOption("inject-rate", "P", 0, 1, "0.05", "inject bits per cell and signaling step"),
      RealOption("clamp-rate", "P", 0, 1, "0.02", "clamp bits per cell"),
      TextOption("genome", "G", "one case from files: the genome (then --size is its own)"),
      TextOption("inject", "F", "with --genome: its inject schedule (codi-inject 1)"),
      TextOption("clamp", "F", "with --genome: its clamp list (codi-clamp 1)"),
      SwitchOption("no-shrink", "report the first divergence without shrinking it"),
      TextOption("out", "DIR", "where a shrunk case goes (default out/regress)"),
      TextOption("vcd", "OUT.vcd",
                 "with verilator among the engines: the waveform of the shrunk case on it"),
  });
  return table;
}

// The fields of text between the separators, empty ones included ("a," is "a" and "").
std::vector<std::string> Split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (std::size_t at; (at = text.find(sep, from)) != std::string::npos; from = at + 1) {
    out.push_back(text.substr(from, at - from));
  }
  out.push_back(text.substr(from));
  return out;
}

struct RegressOptions {
  bool help = false;
  std::vector<std::string> engines = {"reference", "packed"};
  long cases = 256;
  std::uint64_t seed = 1;
  RegressRanges ranges;
  std::string genome, inject, clamp, out = "out/regress", vcd;
  bool shrink = true;
};

Size ParseSize(const std::string& text) {
  const std::vector<std::string> p = Split(text, 'x');
  Size s;
  try {
    if (p.size() != 3) throw std::invalid_argument("");
    int side[3];
    for (int k = 0; k < 3; ++k) {
      std::size_t used = 0;
      side[k] = std::stoi(p[static_cast<std::size_t>(k)], &used);
      if (used != p[static_cast<std::size_t>(k)].size()) throw std::invalid_argument("");
    }
    s = {side[0], side[1], side[2]};
  } catch (const std::exception&) {
    throw UsageError("--size: expected sizes like 5x5x5,8x8x8, found '" + text + "'");
  }
  if (!SizeIsValid(s)) {
    throw UsageError("--size: " + text + ": every side must be 1.." + std::to_string(kMaxDim));
  }
  return s;
}

RegressOptions ParseRegress(const std::vector<std::string>& words) {
  const OptionTable& t = RegressOptionTable();
  const Args args = t.Parse(words);
  RegressOptions o;
  o.help = args.help();
  if (o.help) return o;
  if (args.has("engines")) o.engines = Split(t.Text(args, "engines"), ',');
  bool stepping = false;
  for (const std::string& e : o.engines) {
    bool known = IsIcarusEngine(e);
    for (const std::string& n : EngineNames()) known = known || n == e;
    if (!known) {
      throw UsageError("--engines: unknown engine '" + e +
                       "' (expected reference, verilator, packed, icarus, icarus-synth or "
                       "icarus-ice40)");
    }
    stepping = stepping || !IsIcarusEngine(e);
  }
  if (!stepping) {
    throw UsageError(
        "--engines: name one of reference, verilator or packed as well (the Icarus "
        "engines run whole cases)");
  }
  if (o.engines.size() < 2)
    throw UsageError("--engines: name two engines or more, e.g. reference,packed");
  o.cases = t.Integer(args, "cases");
  o.seed = t.Seed(args, "seed");
  RegressRanges& r = o.ranges;
  if (args.has("size")) {
    r.sizes.clear();
    for (const std::string& s : Split(t.Text(args, "size"), ',')) r.sizes.push_back(ParseSize(s));
  }
  if (args.has("threshold")) {
    const std::vector<std::string> p = Split(t.Text(args, "threshold"), ':');
    try {
      if (p.empty() || p.size() > 2) throw std::invalid_argument("");
      std::size_t used = 0;
      r.threshold_lo = std::stoi(p[0], &used);
      if (used != p[0].size()) throw std::invalid_argument("");
      r.threshold_hi = p.size() == 2 ? std::stoi(p[1], &used) : r.threshold_lo;
      if (p.size() == 2 && used != p[1].size()) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw UsageError("--threshold: expected T or LO:HI, found '" + t.Text(args, "threshold") +
                       "'");
    }
    if (r.threshold_lo < 0 || r.threshold_hi > kMaxThreshold || r.threshold_lo > r.threshold_hi) {
      throw UsageError("--threshold: expected 0 <= LO <= HI <= 6, found '" +
                       t.Text(args, "threshold") + "'");
    }
  }
  if (args.has("dendrite")) {
    r.dendrites.clear();
    for (const std::string& d : Split(t.Text(args, "dendrite"), ',')) {
      if (d != "xor" && d != "or") {
        throw UsageError("--dendrite: expected xor, or or xor,or, found '" + d + "'");
      }
      r.dendrites.push_back(d == "or" ? Dendrite::kOr : Dendrite::kXor);
    }
  }
  r.signal_steps = static_cast<int>(t.Integer(args, "steps"));
  r.growth_steps = static_cast<int>(t.Integer(args, "growth"));
  r.density = t.Real(args, "density");
  r.inject_rate = t.Real(args, "inject-rate");
  r.clamp_rate = t.Real(args, "clamp-rate");
  o.genome = t.Text(args, "genome");
  o.inject = t.Text(args, "inject");
  o.clamp = t.Text(args, "clamp");
  if (o.genome.empty() && (args.has("inject") || args.has("clamp"))) {
    throw UsageError("--inject and --clamp come with --genome (one case from files)");
  }
  if (!o.genome.empty() && !args.has("threshold"))
    r.threshold_lo = r.threshold_hi = kDefaultThreshold;
  if (!o.genome.empty() && !args.has("dendrite")) r.dendrites = {Dendrite::kXor};
  if (!o.genome.empty() && (r.threshold_lo != r.threshold_hi || r.dendrites.size() != 1)) {
    throw UsageError(
        "with --genome, give one --threshold T and one --dendrite xor|or (the case's)");
  }
  if (!o.genome.empty() && args.has("size")) {
    throw UsageError("--size cannot be combined with --genome (the genome's size is the case's)");
  }
  o.shrink = !args.has("no-shrink");
  if (args.has("out")) o.out = t.Text(args, "out");
  o.vcd = t.Text(args, "vcd");
  if (!o.vcd.empty() &&
      std::find(o.engines.begin(), o.engines.end(), "verilator") == o.engines.end()) {
    throw UsageError("--vcd needs verilator among the --engines");
  }
  return o;
}

// The case of --genome, --inject and --clamp.
RegressCase CaseFromFiles(const RegressOptions& o) {
  RegressCase c;
  c.index = -1;
  c.seed = o.seed;
  c.genome = ReadGenomeFile(o.genome);
  c.machine.size = c.genome.size;
  c.machine.threshold = o.ranges.threshold_lo;
  c.machine.dendrite = o.ranges.dendrites.front();
  c.growth_steps = o.ranges.growth_steps;
  c.inject.resize(static_cast<std::size_t>(o.ranges.signal_steps));
  if (!o.inject.empty()) {
    const InjectSchedule s = ReadInjectFile(o.inject);
    if (s.size != c.machine.size) {
      throw InputError(o.inject + ": size " + s.size.str() + " is not the genome's " +
                       c.machine.size.str());
    }
    for (const auto& [step, cells] : s.steps) {
      if (step < o.ranges.signal_steps) c.inject[static_cast<std::size_t>(step)] = cells;
    }
  }
  if (!o.clamp.empty()) {
    const ClampList l = ReadClampFile(o.clamp);
    if (l.size != c.machine.size) {
      throw InputError(o.clamp + ": size " + l.size.str() + " is not the genome's " +
                       c.machine.size.str());
    }
    c.clamp = l.cells;
  }
  return c;
}

// The shrunk case's files and the codi run command per engine that shows it.
std::string SaveCase(const RegressCase& c, const std::vector<RegressEngine>& engines,
                     const std::string& dir) {
  MakeOutputDir(dir);
  const std::string run = WriteCaseFiles(c, dir);
  std::string commands, stepping, names;
  for (const RegressEngine& e : engines) {
    names += (names.empty() ? "" : ",") + e.name;
    if (IsIcarusEngine(e.name)) continue;  // a simulator run, not a codi run engine
    commands += run + " --engine " + e.name + " --dump " + dir + "/" + e.name + ".state\n";
    if (stepping.empty()) {
      stepping = e.name;
    } else {
      commands += "cmp " + dir + "/" + stepping + ".state " + dir + "/" + e.name +
                  ".state  # differ where the engines do\n";
    }
  }
  commands += "codi regress --genome " + dir + "/case.genome --inject " + dir +
              "/case.inject --clamp " + dir + "/case.clamp --threshold " +
              std::to_string(c.machine.threshold) + " --dendrite " +
              DendriteName(c.machine.dendrite) + " --steps " + std::to_string(c.signal_steps()) +
              " --engines " + names + " --no-shrink\n";
  WriteFileAtomic(dir + "/commands.txt", commands);
  return commands;
}

}  // namespace

void CheckRegressCommandLine(const std::vector<std::string>& words) { ParseRegress(words); }

int RegressCommand(const std::vector<std::string>& words) {
  const RegressOptions o = ParseRegress(words);
  if (o.help) {
    std::cout << kHelpHead << RegressOptionTable().Help();
    return 0;
  }
  std::vector<RegressEngine> engines;
  for (const std::string& name : o.engines) {
    engines.push_back(IsIcarusEngine(name) ? IcarusEngine(name) : FactoryEngine(name));
  }
  const std::optional<RegressCase> from_files =
      o.genome.empty() ? std::nullopt : std::optional<RegressCase>(CaseFromFiles(o));
  // Every engine at every size, before any case runs: one not built at a size is a usage error.
  const std::vector<Size> sizes =
      from_files ? std::vector<Size>{from_files->machine.size} : o.ranges.sizes;
  for (const Size& s : sizes) {
    for (const RegressEngine& e : engines) {
      MachineParams m;
      m.size = s;
      try {
        if (e.check) {
          e.check(m);
        } else {
          e.make(m, 1);
        }
      } catch (const std::invalid_argument& err) {
        throw UsageError("--engines " + e.name + ": " + err.what());
      }
    }
  }
  CheckOutputDir(o.out);  // checked before the work
  if (!o.vcd.empty()) CheckOutputFile(o.vcd);
  const auto t0 = std::chrono::steady_clock::now();
  RegressStats stats;
  std::optional<Divergence> d;
  RegressCase failing;
  const long total = from_files ? 1 : o.cases;
  Progress progress("codi regress", total, "cases");
  for (long first = 0; first < total && !d; first += kRegressBatch) {
    std::vector<RegressCase> batch;
    if (from_files) {
      batch.push_back(*from_files);
    } else {
      for (long k = first; k < std::min(total, first + kRegressBatch); ++k) {
        batch.push_back(DrawCase(o.ranges, o.seed, k));
      }
    }
    d = RunCases(engines, batch, &stats);
    if (d) failing = batch[static_cast<std::size_t>(d->lane)];
    progress.Update(std::min(total, first + kRegressBatch));
  }
  progress.Done();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::string names;
  for (const std::string& n : o.engines) names += (names.empty() ? "" : ",") + n;
  std::printf("%10s %16s  %-28s %10s\n", "cases", "steps compared", "engines", "time");
  std::printf("%10ld %16ld  %-28s %9.2fs\n", stats.cases, stats.steps, names.c_str(), seconds);
  if (!d) {
    std::printf("every engine agrees on every step of every case\n");
    return 0;
  }
  std::printf("\n%s", Explain(*d, failing, engines).c_str());
  if (!o.shrink) return kDiverged;
  int tries = 0;
  Divergence small = *d;
  const RegressCase shrunk = Shrink(engines, failing, &small, &tries);
  int genes = 0, injects = 0;
  for (std::uint8_t g : shrunk.genome.genes) genes += g != 0;
  for (const auto& s : shrunk.inject) injects += static_cast<int>(s.size());
  std::printf(
      "\nshrunk in %d runs to %s, %d non-empty genes, %d growth and %d signaling steps, "
      "%d inject and %zu clamp bits:\n%s",
      tries, shrunk.machine.size.str().c_str(), genes, shrunk.growth_steps, shrunk.signal_steps(),
      injects, shrunk.clamp.size(), Explain(small, shrunk, engines).c_str());
  const std::string commands = SaveCase(shrunk, engines, o.out);
  std::printf("\nthe shrunk case is in %s/; to see it:\n%s", o.out.c_str(), commands.c_str());
  if (!o.vcd.empty()) {
    TraceCase(shrunk, o.vcd);
    std::printf("waveform of the shrunk case on verilator: %s\n", o.vcd.c_str());
  }
  return kDiverged;
}

}  // namespace codi
