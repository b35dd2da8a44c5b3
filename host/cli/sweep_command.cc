// codi sweep: one evolution per seed, side by side in one batch (host/sweep.h), and the table
// of seeds, laps and generations.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "common/files.h"
#include "common/input_error.h"
#include "common/printf.h"
#include "common/tokenizer.h"
#include "format/text_format.h"
#include "host/cli/cli.h"
#include "host/cli/commands.h"
#include "host/cli/options.h"
#include "host/ga/evolve_options.h"
#include "host/ga/sweep.h"
#include "host/mpi/ranks.h"

namespace codi {
namespace {

const char kSweepUsage[] =
    R"(usage: codi sweep --seeds A-B [--out DIR] [evolve options but --seed]
       codi sweep --resume DIR

Runs one evolution per seed A..B (at most 64 seeds) with the options of codi evolve,
all of them side by side: every generation of every run still going is one batch on
one engine, so a sweep fills the machine's lanes where one run would not. Each run
gives the results codi evolve --seed S gives with the same options. Prints, per seed,
whether the best controller completed a lap, the generations it took and the best
fitness, then a summary line. With --out, DIR holds the
sweep's params.txt and sweep.txt (its seeds) from the start, a checkpoint of every run
(checkpoint-S) after every generation, and at the end sweep.csv and seed<S>.genome
(each run's best); --resume DIR continues a stopped or killed sweep to the results the
uninterrupted one gives. One codi at a time works in DIR (DIR/codi.lock).

)";

const OptionTable& SweepOptionTable() {
  static const OptionTable table(
      std::vector<Option>{
          TextOption("seeds", "A-B", "the runs' seeds, A <= B, at most 64 of them")} +
      ParamTableOptions(false, "seed") +
      std::vector<Option>{
          TextOption("worlds", "DIR", "every *.world file in DIR (instead of --world)"),
          TextOption("out", "DIR", "where the sweep's files go (default: none)"),
          TextOption("resume", "DIR", "continue the sweep in DIR (no other option)"),
      });
  return table;
}

std::string SweepHelp() { return kSweepUsage + SweepOptionTable().Help(); }

struct SweepOptions {
  bool help = false;
  bool resume = false;
  std::vector<std::uint64_t> seeds;
  std::string dir;
  EvolutionParams params;
};

// "A-B": seeds A to B, A <= B, at most 64 of them; errors name what (a flag or a file's line).
std::vector<std::uint64_t> SeedRange(const std::string& text, const std::string& what) {
  const std::size_t dash = text.find('-');
  std::uint64_t a = 0, b = 0;
  bool ok = dash != std::string::npos;
  try {
    if (ok) a = ToUnsigned(text.substr(0, dash), "a seed");
    if (ok) b = ToUnsigned(text.substr(dash + 1), "a seed");
  } catch (const InputError&) {
    ok = false;
  }
  if (!ok || b < a || b - a >= 64) {
    throw UsageError(what + ": expected A-B with A <= B and at most 64 seeds, found '" +
                     ShownPath(text.substr(0, 60)) + "'");
  }
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t s = a;; ++s) {
    seeds.push_back(s);
    if (s == b) break;
  }
  return seeds;
}

// sweep.txt: "codi-sweep 1", then "seeds A-B".
std::string FormatSweepFile(const std::vector<std::uint64_t>& seeds) {
  return "codi-sweep 1\nseeds " + std::to_string(seeds.front()) + "-" +
         std::to_string(seeds.back()) + "\n";
}

}  // namespace

std::vector<std::uint64_t> ParseSweepFile(const std::string& text, const std::string& name) {
  const Tokenizer tz(text, name);
  const std::vector<Line>& lines = tz.lines();
  if (lines.empty() || lines[0].tokens.size() != 2 || lines[0].tokens[0].text != "codi-sweep" ||
      lines[0].tokens[1].text != "1") {
    tz.Fail(lines.empty() ? 1 : lines[0].number, "expected the header 'codi-sweep 1'");
  }
  if (lines.size() != 2 || lines[1].tokens.size() != 2 || lines[1].tokens[0].text != "seeds") {
    tz.Fail(lines.size() > 1 ? lines[1].number : tz.last_line(),
            "expected one line 'seeds A-B' after the header");
  }
  try {
    return SeedRange(lines[1].tokens[1].text, "seeds");
  } catch (const UsageError& e) {
    tz.Fail(lines[1].number, e.what());
  }
}

namespace {

SweepOptions ParseSweep(const std::vector<std::string>& words) {
  const Args args = SweepOptionTable().Parse(words);
  SweepOptions o;
  o.help = args.help();
  if (o.help) return o;
  if (args.has("resume")) {
    for (const Option& f : SweepOptionTable().options()) {
      if (f.name != "resume" && args.has(f.name)) {
        throw UsageError("--" + f.name +
                         " cannot be combined with --resume (the sweep's options are in its "
                         "params.txt and sweep.txt)");
      }
    }
    o.resume = true;
    o.dir = args.get("resume", "");
    return o;
  }
  args.require("seeds");
  o.seeds = SeedRange(args.get("seeds", ""), "--seeds");
  o.dir = args.get("out", "");
  ApplyParamFlags(args, false, &o.params);
  const std::vector<std::string> worlds = WorldFlags(args, true);
  if (!worlds.empty()) o.params.worlds = worlds;
  CheckCommandLineParams(o.params);
  const long lanes = GenerationLaneCount(o.params) * static_cast<long>(o.seeds.size());
  if (lanes > kMaxLanes) {
    throw UsageError("--seeds: " + std::to_string(o.seeds.size()) + " runs of population x " +
                     "trials x worlds lanes are " + std::to_string(lanes) + " lanes, more than " +
                     std::to_string(kMaxLanes));
  }
  return o;
}

std::string CheckpointPath(const std::string& dir, std::uint64_t seed) {
  return dir + "/checkpoint-" + std::to_string(seed);
}

// Every file a sweep in dir writes checked before its first generation; a new sweep's params.txt
// written, save() called, then sweep.txt (a folder with it holds everything a resume needs).
template <class Save>
void PrepareFolder(const SweepOptions& o, const EvolutionParams& p, const std::string& dir,
                   const Save& save) {
  for (const std::string f : {"params.txt", "sweep.txt", "sweep.csv"}) {
    CheckOutputFile(dir + "/" + f);
  }
  for (std::uint64_t seed : o.seeds) {
    CheckOutputFile(CheckpointPath(dir, seed));
    CheckOutputFile(dir + "/seed" + std::to_string(seed) + ".genome");
  }
  RemoveStaleTemps(dir);
  if (!o.resume) {
    EvolutionParams first = p;
    first.seed = o.seeds.front();
    WriteFileAtomic(dir + "/params.txt", FormatParams(first));
  }
  save();
  if (!o.resume) WriteFileAtomic(dir + "/sweep.txt", FormatSweepFile(o.seeds));
}

// The table of the runs and its summary line on standard output; with a folder, each run's
// best genome and sweep.csv there.
void PrintAndSave(const std::vector<SweepRun>& runs, double seconds, const std::string& dir) {
  std::string table = "seed,lap,generations,best_fitness\n";
  std::printf("%8s  %-4s %11s  %s\n", "seed", "lap", "generations", "best");
  int laps = 0;
  std::string gens;
  for (const SweepRun& r : runs) {
    const bool lap = r.lap_generation > 0;
    const int generations = lap ? r.lap_generation : static_cast<int>(r.log.size());
    laps += lap ? 1 : 0;
    std::printf("%8llu  %-4s %11d  %.4f\n", static_cast<unsigned long long>(r.seed),
                lap ? "yes" : "no", generations, r.best_fitness);
    table += Printf("%llu,%s,%d,%.6f\n", static_cast<unsigned long long>(r.seed),
                    lap ? "yes" : "no", generations, r.best_fitness);
    gens += (gens.empty() ? "" : ", ") + (lap ? std::to_string(r.lap_generation) : "-");
  }
  std::printf("%d of %zu seeds with a full lap; generations to the lap, per seed: %s; %.1f s\n",
              laps, runs.size(), gens.c_str(), seconds);
  if (dir.empty()) return;
  OutputSet outs;
  for (const SweepRun& r : runs) {
    outs.Add(dir + "/seed" + std::to_string(r.seed) + ".genome", FormatGenome(r.best));
  }
  outs.Add(dir + "/sweep.csv", table);
  outs.Commit();
}

}  // namespace

void CheckSweepCommandLine(const std::vector<std::string>& words) { ParseSweep(words); }

int SweepCommand(const std::vector<std::string>& words) {
  Ranks& ranks = Ranks::Launched();
  const bool root = ranks.root();  // the one rank that prints and writes
  SweepOptions o;
  std::unique_ptr<DirLock> lock;
  // One process at a time in the sweep's folder, checked before any run starts.
  ranks.Agreed([&] {
    o = ParseSweep(words);
    if (!o.help && root) lock = LockRunFolder(o.dir, o.resume);
  });
  if (o.help) {
    if (root) std::cout << SweepHelp();
    return 0;
  }
  EvolutionParams& p = o.params;
  const std::string& dir = o.dir;
  std::unique_ptr<Sweep> runs;
  std::vector<int> saved;  // the generation of each run's checkpoint
  ranks.Agreed([&] {
    if (o.resume) {
      o.seeds = ParseSweepFile(ReadTextFile(dir + "/sweep.txt"), dir + "/sweep.txt");
      p = ParseParams(ReadTextFile(dir + "/params.txt"), dir + "/params.txt");
    } else {
      for (std::string& w : p.worlds) w = std::filesystem::absolute(w).lexically_normal().string();
    }
    if (root) CheckNoRunIn(dir, o.resume);
    runs = std::make_unique<Sweep>(p, o.seeds, ranks);  // reads the worlds: a bad file fails here
    if (!o.resume && !dir.empty() && root) {
      MakeOutputDir(dir);
      if (!lock) lock = std::make_unique<DirLock>(dir);
      CheckNoRunIn(dir, o.resume);
    }
    saved.assign(o.seeds.size(), -1);
    if (o.resume) {
      for (std::size_t k = 0; k < o.seeds.size(); ++k) {
        const std::string cp = CheckpointPath(dir, o.seeds[k]);
        if (!std::filesystem::exists(cp)) continue;
        runs->run(k).Restore(ReadTextFile(cp), cp);
        saved[k] = runs->run(k).generation();
      }
    }
  });
  Sweep& sweep = *runs;
  auto save = [&] {
    if (dir.empty() || !root) return;
    for (std::size_t k = 0; k < o.seeds.size(); ++k) {
      if (saved[k] == sweep.run(k).generation()) continue;
      WriteFileAtomic(CheckpointPath(dir, o.seeds[k]), sweep.run(k).Checkpoint());
      saved[k] = sweep.run(k).generation();
    }
  };
  ranks.Agreed([&] {
    if (!dir.empty() && root) PrepareFolder(o, p, dir, save);
  });
  const bool tty = ::isatty(2) != 0 && root;
  if (root) {
    std::cerr << "codi sweep: " << o.seeds.size() << " runs (seeds " << o.seeds.front() << "-"
              << o.seeds.back() << "), " << p.engine << " engine"
              << (ranks.size() > 1 ? " on " + std::to_string(ranks.size()) + " ranks" : "")
              << (p.islands > 1 ? ", " + std::to_string(p.islands) + " islands" : "")
              << ", population " << p.population << " x " << p.trials << " trial(s), "
              << GenerationLaneCount(p) * static_cast<long>(o.seeds.size()) << " lanes"
              << (o.resume ? ", resumed" : "") << "\n";
  }
  const auto t0 = std::chrono::steady_clock::now();
  int generation = 0;
  for (std::size_t k = 0; k < sweep.size(); ++k) {
    generation = std::max(generation, sweep.run(k).generation());
  }
  long batches = 0;
  while (!sweep.Done()) {
    const int running = sweep.Step();
    save();
    ++generation;
    ++batches;
    if (tty) {
      std::cerr << "\rgeneration " << generation << ", " << running << " run(s) going   "
                << std::flush;
    }
  }
  if (!root) return 0;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (tty) std::cerr << "\n";
  if (ranks.size() > 1) std::cerr << ranks.TrafficLine("codi sweep", batches);
  PrintAndSave(sweep.Results(), seconds, dir);
  return 0;
}

}  // namespace codi
