// codi sweep: one evolution per seed, side by side in one batch (host/sweep.h), and the table
// of seeds, laps and generations.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "common/files.h"
#include "common/printf.h"
#include "format/text_format.h"
#include "host/cli.h"
#include "host/commands.h"
#include "host/evolve_options.h"
#include "host/sweep.h"

namespace codi {
namespace {

const char kSweepUsage[] =
    R"(usage: codi sweep --seeds A-B [--out DIR] [evolve options but --seed]

Runs one evolution per seed A..B (at most 64 seeds) with the options of codi evolve,
all of them side by side: every generation of every run still going is one batch on
one engine, so a sweep fills the machine's lanes where one run would not. Each run
gives the results codi evolve --seed S gives with the same options. Prints, per seed,
whether the best controller completed a lap, the generations it took and the best
fitness, then the summary line of the README's tables. With --out, writes DIR/sweep.csv
and DIR/seed<S>.genome (each run's best).

)";

std::string SweepHelp() {
  return kSweepUsage + HelpLine("--seeds A-B", "the runs' seeds, A <= B, at most 64 of them") +
         ParamHelp(false, "seed") +
         HelpLine("--worlds DIR", "every *.world file in DIR (instead of --world)") +
         HelpLine("--out DIR", "where sweep.csv and the best genomes go (default: none)");
}

struct SweepOptions {
  bool help = false;
  std::vector<std::uint64_t> seeds;
  std::string dir;
  EvolutionParams params;
};

SweepOptions ParseSweep(const std::vector<std::string>& words) {
  std::vector<FlagSpec> flags = ParamFlags(false, "seed");
  flags.push_back({"seeds", 1});
  flags.push_back({"worlds", 1});
  flags.push_back({"out", 1});
  const Args args(words, flags);
  SweepOptions o;
  o.help = args.help();
  if (o.help) return o;
  args.require("seeds");
  const std::string text = args.get("seeds", "");
  const std::size_t dash = text.find('-');
  if (dash == std::string::npos) {
    throw UsageError("--seeds: expected A-B (seeds A to B), found '" + text + "'");
  }
  const std::uint64_t a = args.seed("seeds", text.substr(0, dash));
  const std::uint64_t b = args.seed("seeds", text.substr(dash + 1));
  if (b < a || b - a >= 64) {
    throw UsageError("--seeds: expected A-B with A <= B and at most 64 seeds, found '" + text +
                     "'");
  }
  for (std::uint64_t s = a;; ++s) {
    o.seeds.push_back(s);
    if (s == b) break;
  }
  o.dir = args.get("out", "");
  ApplyParamFlags(args, false, &o.params);
  const std::vector<std::string> worlds = WorldFlags(args, true);
  if (!worlds.empty()) o.params.worlds = worlds;
  CheckParams(o.params);
  const long lanes = GenerationLaneCount(o.params) * static_cast<long>(o.seeds.size());
  if (lanes > kMaxLanes) {
    throw UsageError("--seeds: " + std::to_string(o.seeds.size()) + " runs of population x " +
                     "trials x worlds lanes are " + std::to_string(lanes) + " lanes, more than " +
                     std::to_string(kMaxLanes));
  }
  return o;
}

}  // namespace

void CheckSweepCommandLine(const std::vector<std::string>& words) { ParseSweep(words); }

int SweepCommand(const std::vector<std::string>& words) {
  SweepOptions o = ParseSweep(words);
  if (o.help) {
    std::cout << SweepHelp();
    return 0;
  }
  EvolutionParams& p = o.params;
  for (std::string& w : p.worlds) w = std::filesystem::absolute(w).lexically_normal().string();
  const bool tty = ::isatty(2) != 0;
  std::cerr << "codi sweep: " << o.seeds.size() << " runs (seeds " << o.seeds.front() << "-"
            << o.seeds.back() << "), " << p.engine << " engine, population " << p.population
            << " x " << p.trials << " trial(s), "
            << GenerationLaneCount(p) * static_cast<long>(o.seeds.size()) << " lanes\n";
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<SweepRun> runs = RunSweep(p, o.seeds, [&](int generation, int running) {
    if (!tty) return;
    std::cerr << "\rgeneration " << generation << ", " << running << " run(s) going   "
              << std::flush;
  });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (tty) std::cerr << "\n";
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
  if (!o.dir.empty()) {
    std::filesystem::create_directories(o.dir);
    for (const SweepRun& r : runs) {
      WriteFileAtomic(o.dir + "/seed" + std::to_string(r.seed) + ".genome", FormatGenome(r.best));
    }
    WriteFileAtomic(o.dir + "/sweep.csv", table);
  }
  return 0;
}

}  // namespace codi
