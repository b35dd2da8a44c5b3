// codi evaluate: a controller's fitness on worlds it may never have seen, several start poses
// each, one line per world.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "common/printf.h"
#include "host/cli/cli.h"
#include "host/cli/commands.h"
#include "host/cli/options.h"
#include "host/ga/evolution.h"
#include "host/ga/evolve_options.h"
#include "host/mpi/ranks.h"

namespace codi {

namespace {

const char kEvaluateUsage[] =
    R"(usage: codi evaluate --genome G (--world W ... | --worlds DIR) [--params FILE]
                     [--trials N] [--noise on|off] [--seed S] [--engine E]
                     [--settle K] [--max-samples N] [--threshold T] [--dendrite M]

Runs the episodes of controller G (a 5x5x5 genome) on every world given, N start
poses each (trial 0 at the world's start, the others shifted and turned from the
seed, as codi evolve draws them; with --noise on, each trial's own sensor and motor
noise), and prints one line per world:
  <world file> mean <m> min <n> laps <k>/<t>
(the fitness's mean and minimum over the trials, and how many trials reached a full
lap), then a summary line over every trial of every world:
  all <w> worlds mean <m> min <n> laps <k>/<t>
--params takes the options of an evolve run's params.txt (explicit options override
them; its world is not used). --worlds DIR takes every *.world file in DIR, in name
order. A world given twice is an error.

)";

const OptionTable& EvaluateOptionTable() {
  static const OptionTable table(
      std::vector<Option>{
          Required(TextOption("genome", "G", "the controller's genome (codi-genome 1, 5x5x5)")),
          Repeatable(TextOption("world", "W", "a world file (repeatable)")),
          TextOption("worlds", "DIR", "every *.world file in DIR"),
          TextOption("params", "FILE", "an evolve run's params.txt"),
          IntegerOption("trials", "N", 1, 64, "5", "start poses per world"),
      } +
      ParamTableOptions(true, "world"));
  return table;
}

std::string EvaluateHelp() { return kEvaluateUsage + EvaluateOptionTable().Help(); }

struct EvaluateOptions {
  bool help = false;
  std::string genome, params_file;
  std::vector<std::string> worlds;
  int trials = 5;
};

// The command line alone, without reading any file but the --worlds folder's listing.
EvaluateOptions ParseEvaluate(const std::vector<std::string>& words, Args* args_out,
                              bool list_folder) {
  const Args args = EvaluateOptionTable().Parse(words);
  EvaluateOptions o;
  o.help = args.help();
  if (o.help) return o;
  if (args.has("world") == args.has("worlds")) {
    throw UsageError("expected --world W (one or more) or --worlds DIR (see --help)");
  }
  EvolutionParams defaults;
  ApplyParamFlags(args, true, &defaults);  // each value in its range
  o.genome = args.get("genome", "");
  o.params_file = args.get("params", "");
  o.trials = static_cast<int>(EvaluateOptionTable().Integer(args, "trials"));
  o.worlds = WorldFlags(args, list_folder);
  if (args_out) *args_out = args;
  return o;
}

}  // namespace

void CheckEvaluateCommandLine(const std::vector<std::string>& words) {
  ParseEvaluate(words, nullptr, false);
}

int EvaluateCommand(const std::vector<std::string>& words) {
  Ranks& ranks = Ranks::Launched();
  Args args({}, {});
  EvaluateOptions o;
  EvolutionParams p;
  Genome genome;
  std::vector<robot::World> worlds;
  ranks.Agreed([&] {
    o = ParseEvaluate(words, &args, true);
    if (o.help) return;
    p = ReplayParams(o.params_file, args);
    p.trials = o.trials;
    const long lanes = static_cast<long>(o.worlds.size()) * p.trials;
    if (lanes > kMaxLanes) {
      throw UsageError(std::to_string(o.worlds.size()) + " worlds x --trials " +
                       std::to_string(p.trials) + " are " + std::to_string(lanes) +
                       " episodes, more than one batch's " + std::to_string(kMaxLanes));
    }
    genome = ReadModule(o.genome, true, false);
    // Every world read before any runs, so a bad file stops the command before it prints.
    for (const std::string& w : o.worlds) worlds.push_back(ReadRunWorld(w));
  });
  if (o.help) {
    if (ranks.root()) std::cout << EvaluateHelp();
    return 0;
  }
  // One batch: every world's trials, world-major.
  std::vector<LaneStart> starts;
  for (const robot::World& w : worlds) {
    for (LaneStart s : TrialStarts(w, p.seed, p.trials)) {
      s.world = &w;
      starts.push_back(s);
    }
  }
  EngineOptions options;
  options.threads = p.threads;
  auto engine = RankEpisodeEngine(ranks, starts.size(), p.engine, ControllerMachine(p), options);
  const std::vector<EpisodeResult> all =
      RunEpisodesOnRanks(ranks, *engine, std::vector<Genome>(starts.size(), genome), worlds.front(),
                         starts, p.episode, EpisodeExtras());
  if (!ranks.root()) return 0;

  double all_sum = 0, all_min = 1e300;
  int all_laps = 0, all_trials = 0;
  std::string out;
  for (std::size_t k = 0; k < worlds.size(); ++k) {
    const auto first =
        all.begin() + static_cast<std::ptrdiff_t>(k * static_cast<std::size_t>(p.trials));
    const std::vector<EpisodeResult> results(first, first + p.trials);
    double sum = 0, min = 1e300;
    int laps = 0;
    for (const EpisodeResult& r : results) {
      sum += r.fitness;
      min = std::min(min, r.fitness);
      laps += r.end == EpisodeEnd::kLap ? 1 : 0;
    }
    out += Printf("%s mean %.4f min %.4f laps %d/%d\n", o.worlds[k].c_str(),
                  sum / static_cast<double>(results.size()), min, laps,
                  static_cast<int>(results.size()));
    all_sum += sum;
    all_min = std::min(all_min, min);
    all_laps += laps;
    all_trials += static_cast<int>(results.size());
  }
  out += Printf("all %d worlds mean %.4f min %.4f laps %d/%d\n", static_cast<int>(worlds.size()),
                all_sum / static_cast<double>(all_trials), all_min, all_laps, all_trials);
  std::cout << out;
  return 0;
}

}  // namespace codi
