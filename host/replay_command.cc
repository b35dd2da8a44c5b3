// codi replay: one controller episode, drawn and written sample by sample.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "common/files.h"
#include "common/printf.h"
#include "format/text_format.h"
#include "host/cli.h"
#include "host/commands.h"
#include "host/evolution.h"
#include "host/evolve_options.h"
#include "host/replay_trace.h"
#include "robot/svg.h"
#include "sim/engine_factory.h"

namespace codi {

namespace {

const char kReplayUsage[] =
    R"(usage: codi replay --genome G [--params FILE] [--trial T] [--world W] [--engine E]
                   [--out DIR] [--settle K] [--max-samples N] [--threshold T]
                   [--dendrite M] [--noise on|off] [--seed S]

Runs the episodes of genome G (a 5x5x5 controller), one per trial of the run, and
writes to DIR (default out/replay) the pictures of trial T: trajectory.svg (the
world and the path), steps.csv (per sample: pose, the four scaled inputs, the
counter of every neuron, the two outputs and the wheel speeds), activations.svg
(neuron counters over time) and wheels.svg (the wheel speeds). Prints trial T's
fitness and why it ended, and with several trials every trial's fitness and their
mean. --params takes the options of an evolve run's params.txt (explicit options
override them); then trial t starts from the pose and noise stream that codi
evolve gave trial t, so the mean is the fitness the run logged for this genome.
steps.csv is written as the episode runs; the pictures keep at most 4096 samples.

)";

std::string ReplayHelp() {
  return kReplayUsage + HelpLine("--genome G", "the controller's genome (codi-genome 1, 5x5x5)") +
         HelpLine("--params FILE", "an evolve run's params.txt") +
         HelpLine("--trial T", "the trial drawn, 0..trials-1 (default 0)") + ParamHelp(true) +
         HelpLine("--out DIR", "where the pictures go (default out/replay)");
}

struct ReplayOptions {
  bool help = false;
  std::string genome, params_file, dir;
  long trial = 0;
};

// The command line alone, without reading any file.
ReplayOptions ParseReplay(const std::vector<std::string>& words, Args* args_out) {
  std::vector<FlagSpec> flags = ParamFlags(true);
  for (const char* f : {"genome", "params", "trial", "out"}) flags.push_back({f, 1});
  Args args(words, flags);
  ReplayOptions o;
  o.help = args.help();
  if (o.help) return o;
  args.require("genome");
  EvolutionParams defaults;
  ApplyParamFlags(args, true, &defaults);  // each value in its range
  o.genome = args.get("genome", "");
  o.params_file = args.get("params", "");
  o.trial = args.integer("trial", args.get("trial", "0"), 0, 63);
  o.dir = args.get("out", "out/replay");
  if (args_out) *args_out = args;
  return o;
}

}  // namespace

void CheckReplayCommandLine(const std::vector<std::string>& words) { ParseReplay(words, nullptr); }

int ReplayCommand(const std::vector<std::string>& words) {
  Args args({}, {});
  const ReplayOptions o = ParseReplay(words, &args);
  if (o.help) {
    std::cout << ReplayHelp();
    return 0;
  }
  EvolutionParams p;
  if (!o.params_file.empty()) p = ParseParams(ReadTextFile(o.params_file), o.params_file);
  ApplyParamFlags(args, true, &p);
  CheckParams(p);
  const int trial =
      static_cast<int>(args.integer("trial", args.get("trial", "0"), 0, p.trials - 1));
  const std::string dir = o.dir;

  const std::string genome_path = o.genome;
  const Genome genome = ReadGenomeFile(genome_path);
  if (genome.size != kControllerSize) {
    throw InputError(genome_path + ": the controller is " + kControllerSize.str() +
                     ", this genome is " + genome.size.str());
  }
  const robot::World world = robot::ReadWorldFile(p.world);
  MachineParams m;
  m.size = kControllerSize;
  m.threshold = p.threshold;
  m.dendrite = p.dendrite;
  EngineOptions lanes_of_trials;
  lanes_of_trials.lanes = p.trials;
  auto engine = MakeEngine(p.engine, m, lanes_of_trials);
  // Lane 0 runs the trial drawn; the others follow in trial order.
  const std::vector<LaneStart> trial_starts = TrialStarts(world, p.seed, p.trials);
  std::vector<int> order{trial};
  for (int t = 0; t < p.trials; ++t) {
    if (t != trial) order.push_back(t);
  }
  std::vector<LaneStart> starts;
  for (int t : order) starts.push_back(trial_starts[static_cast<std::size_t>(t)]);

  std::filesystem::create_directories(dir);
  ReplayTrace trace(dir + "/steps.csv");
  const std::vector<EpisodeResult> lanes =
      RunEpisodes(*engine, std::vector<Genome>(static_cast<std::size_t>(p.trials), genome), world,
                  starts, p.episode, &trace);
  trace.Finish();
  std::vector<EpisodeResult> results(lanes.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    results[static_cast<std::size_t>(order[k])] = lanes[k];
  }
  const EpisodeResult& r = results[static_cast<std::size_t>(trial)];

  WriteFileAtomic(dir + "/trajectory.svg",
                  robot::TrajectorySvg(world, trace.Path(), r.end == EpisodeEnd::kCrash));
  const auto& kept = trace.samples().kept();
  std::vector<robot::Series> acts;
  for (std::size_t k = 0; k < trace.neurons().size(); ++k) {
    const int cell = trace.neurons()[k];
    robot::Series s{"neuron " + std::to_string(cell % 5) + "," + std::to_string(cell / 5 % 5) +
                        "," + std::to_string(cell / 25),
                    {}};
    for (const SampleRecord& a : kept) s.values.push_back(a.acc[k]);
    acts.push_back(std::move(s));
  }
  const long stride = trace.samples().stride();
  WriteFileAtomic(dir + "/activations.svg",
                  robot::LinePlotSvg("neuron counters (acc) per sample", acts, true, stride));
  robot::Series left{"left wheel", {}}, right{"right wheel", {}};
  for (const SampleRecord& a : kept) {
    left.values.push_back(a.speeds[0]);
    right.values.push_back(a.speeds[1]);
  }
  WriteFileAtomic(dir + "/wheels.svg",
                  robot::LinePlotSvg("wheel speeds", {left, right}, false, stride));
  std::printf("trial %d: fitness %.6f, episode ended by %s after %d samples; pictures in %s/\n",
              trial, r.fitness, EpisodeEndName(r.end), r.samples, dir.c_str());
  if (p.trials > 1) {
    double sum = 0;
    std::string each;
    for (const EpisodeResult& e : results) {
      sum += e.fitness;
      each += Printf(" %.6f", e.fitness);
    }
    std::printf("trials:%s; mean fitness %.6f\n", each.c_str(), sum / p.trials);
  }
  return 0;
}

}  // namespace codi
