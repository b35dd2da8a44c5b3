// codi replay: one controller episode, drawn and written sample by sample.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "analysis/network.h"
#include "common/files.h"
#include "common/printf.h"
#include "format/text_format.h"
#include "host/cli/cli.h"
#include "host/cli/commands.h"
#include "host/cli/engines.h"
#include "host/cli/network_roles.h"
#include "host/cli/options.h"
#include "host/ga/evolution.h"
#include "host/ga/evolve_options.h"
#include "host/io/replay_trace.h"
#include "robot/plot.h"
#include "robot/svg.h"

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
It also writes report.txt: every wall approach (samples in which a sensor reads
close, so that only its face-centre input neuron is injected: which sensor, which
input neurons, what the outputs and wheels did, which way the robot turned) and each
neuron's correlation with each scaled input and each wheel, which says which neuron
serves which sensor. Neurons carry the numbers and roles of codi analyze --robot.
steps.csv is written as the episode runs; the pictures keep at most 4096 samples.

)";

const OptionTable& ReplayOptionTable() {
  static const OptionTable table(
      std::vector<Option>{
          Required(TextOption("genome", "G", "the controller's genome (codi-genome 1, 5x5x5)")),
          TextOption("params", "FILE", "an evolve run's params.txt"),
          TextOption("trial", "T", "the trial drawn, 0..trials-1 (default 0)"),
          TextOption("window", "A:B",
                     "the plots, correlations and approaches cover samples A..B (default: the "
                     "whole episode)"),
          TextOption("snapshots", "S,...",
                     "a picture of the robot and its sensor rays at each sample S "
                     "(snapshot-S.svg)"),
      } +
      ParamTableOptions(true) +
      std::vector<Option>{TextOption("out", "DIR", "where the pictures go (default out/replay)")});
  return table;
}

std::string ReplayHelp() { return kReplayUsage + ReplayOptionTable().Help(); }

constexpr long kMaxSample = 10000000;

struct ReplayOptions {
  bool help = false;
  std::string genome, params_file, dir;
  long trial = 0;
  long first = 0, last = kMaxSample;  // --window
  std::vector<long> snapshots;
};

// "A:B" with 0 <= A <= B.
void ParseWindow(const Args& args, ReplayOptions* o) {
  if (!args.has("window")) return;
  const std::string text = args.get("window", "");
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) {
    throw UsageError("--window: expected A:B (samples A to B), found '" + text + "'");
  }
  o->first = args.integer("window", text.substr(0, colon), 0, kMaxSample);
  o->last = args.integer("window", text.substr(colon + 1), 0, kMaxSample);
  if (o->last < o->first) {
    throw UsageError("--window: expected A <= B, found '" + text + "'");
  }
}

void ParseSnapshots(const Args& args, ReplayOptions* o) {
  if (!args.has("snapshots")) return;
  const std::string text = args.get("snapshots", "");
  std::size_t at = 0;
  for (;;) {
    const std::size_t comma = text.find(',', at);
    o->snapshots.push_back(args.integer(
        "snapshots", text.substr(at, comma == std::string::npos ? std::string::npos : comma - at),
        0, kMaxSample));
    if (o->snapshots.size() > 64) throw UsageError("--snapshots: at most 64 samples");
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
}

// The command line alone, without reading any file.
ReplayOptions ParseReplay(const std::vector<std::string>& words, Args* args_out) {
  const Args args = ReplayOptionTable().Parse(words);
  ReplayOptions o;
  o.help = args.help();
  if (o.help) return o;
  EvolutionParams defaults;
  ApplyParamFlags(args, true, &defaults);  // each value in its range
  o.genome = args.get("genome", "");
  o.params_file = args.get("params", "");
  o.trial = args.integer("trial", args.get("trial", "0"), 0, 63);
  o.dir = args.get("out", "out/replay");
  ParseWindow(args, &o);
  ParseSnapshots(args, &o);
  if (args_out) *args_out = args;
  return o;
}

// The neuron id of a cell, 0 when the cell is not a neuron.
int NeuronAt(const Network& net, int cell) {
  for (const NeuronInfo& n : net.neurons) {
    if (n.cell == cell) return n.id;
  }
  return 0;
}

std::string Report(const ReplayTrace& trace, const Network& net, const std::vector<Role>& roles,
                   const EpisodeResult& r, const std::string& window) {
  std::string s = Printf("episode: %ld samples, ended by %s, fitness %.6f; %s\n\n", trace.count(),
                         EpisodeEndName(r.end), r.fitness, window.c_str());
  s += "Wall approaches: runs of samples in which a sensor reads close (scaled value <= 10),\n"
       "so that only its face-centre input neuron is injected.\n";
  if (trace.approaches().empty()) s += "  none\n";
  for (const Approach& a : trace.approaches()) {
    const long n = a.last - a.first + 1;
    std::string sensors;
    for (int j = 0; j < 4; ++j) {
      if (!((a.slots >> j) & 1)) continue;
      const int id = NeuronAt(net, InputCentre(j));
      sensors += (sensors.empty() ? "" : ", ") +
                 Printf("sensor %d (input n%d)", kInputSensors[static_cast<std::size_t>(j)], id);
    }
    const double deg = a.turn * 180 / M_PI;
    s += Printf(
        "  samples %ld-%ld: %s; outputs' mean counters left %.2f, right %.2f; wheels: forward %ld, "
        "turning left %ld, turning right %ld, back %ld, other %ld; turned %s by %.0f degrees\n",
        a.first, a.last, sensors.c_str(), a.out_sum[0] / static_cast<double>(n),
        a.out_sum[1] / static_cast<double>(n), a.forward, a.left_turn, a.right_turn, a.back,
        a.other, deg > 0 ? "left" : "right", std::fabs(deg));
  }
  s += "\nCorrelation of each neuron's counter with the scaled inputs (high = far) and the wheel\n"
       "speeds over the window (Pearson r; 0 where a signal is constant), and the input it\n"
       "follows most:\n";
  s += Printf("  %-20s %6s %6s %6s %6s %6s %6s  %s\n", "neuron", "s0", "s2", "s3", "s5", "left",
              "right", "follows");
  for (std::size_t k = 0; k < trace.correlations().size(); ++k) {
    const auto& c = trace.correlations()[k];
    std::string row = Printf("  %-20s", RoleLabel(static_cast<int>(k) + 1, roles[k]).c_str());
    int best = -1;
    double best_r = 0;
    for (std::size_t j = 0; j < 6; ++j) {
      row += Printf(" %6.2f", c[j].r());
      if (j < 4 && std::fabs(c[j].r()) > std::fabs(best_r)) {
        best_r = c[j].r();
        best = static_cast<int>(j);
      }
    }
    s += row + (best >= 0 ? Printf("  sensor %d (r %.2f)\n",
                                   kInputSensors[static_cast<std::size_t>(best)], best_r)
                          : std::string("  -\n"));
  }
  return s;
}

// The window and snapshots given must lie in the episode's samples 0..count-1.
void CheckSamples(const ReplayOptions& o, long count) {
  const bool window_given = o.last != kMaxSample;
  if (o.first >= count || (window_given && o.last >= count)) {
    throw UsageError("--window " + std::to_string(o.first) + ":" + std::to_string(o.last) +
                     ": the episode has samples 0.." + std::to_string(count - 1));
  }
  for (long shot : o.snapshots) {
    if (shot >= count) {
      throw UsageError("--snapshots " + std::to_string(shot) + ": the episode has samples 0.." +
                       std::to_string(count - 1));
    }
  }
}

struct Pictures {
  std::string activations, wheels;
};

// The window's counters and wheels over the samples kept (the first at sample `first`), with
// the spans where a sensor reads close and where the robot turns.
Pictures Draw(const ReplayTrace& trace, const std::vector<Role>& roles, long first,
              const std::string& window) {
  const auto& kept = trace.samples().kept();
  const long stride = trace.samples().stride();
  std::vector<double> xs;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    xs.push_back(static_cast<double>(first + static_cast<long>(i) * stride));
  }
  robot::PlotSpans close{"a sensor reads close (s <= 10)", "#ff7f0e", {}};
  robot::PlotSpans turning{"turning (wheels differ)", "#9467bd", {}};
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const double x0 = xs[i], x1 = x0 + static_cast<double>(stride);
    bool near = false;
    for (int v : kept[i].scaled) near = near || RegionLevel(v) == 1;
    if (near) close.spans.push_back({x0, x1});
    if (kept[i].speeds[0] != kept[i].speeds[1]) turning.spans.push_back({x0, x1});
  }
  std::vector<robot::PlotPanel> panels;
  robot::PlotPanel inputs{"scaled inputs", {}, 0, 33, 120};
  for (int j = 0; j < 4; ++j) {
    robot::PlotSeries se{"sensor " + std::to_string(kInputSensors[static_cast<std::size_t>(j)]) +
                             " (1 near, 32 far)",
                         xs,
                         {},
                         true};
    for (const SampleRecord& a : kept) se.y.push_back(a.scaled[static_cast<std::size_t>(j)]);
    inputs.series.push_back(std::move(se));
  }
  panels.push_back(std::move(inputs));
  for (std::size_t k = 0; k < trace.neurons().size(); ++k) {
    robot::PlotSeries se{"", xs, {}, true};
    for (const SampleRecord& a : kept) se.y.push_back(a.acc[k]);
    panels.push_back({RoleLabel(static_cast<int>(k) + 1, roles[k]), {std::move(se)}, -8, 7, 44});
  }
  Pictures out;
  out.activations = robot::PanelsSvg("neuron counters (acc, -8..7) after each sample, " + window,
                                     "sample", panels, {close, turning});
  std::vector<robot::PlotPanel> wheels;
  for (int w = 0; w < 2; ++w) {
    robot::PlotSeries se{w == 0 ? "left wheel" : "right wheel", xs, {}, true};
    for (const SampleRecord& a : kept) se.y.push_back(a.speeds[static_cast<std::size_t>(w)]);
    wheels.push_back({w == 0 ? "left wheel" : "right wheel", {std::move(se)}, -6, 6, 110});
  }
  out.wheels =
      robot::PanelsSvg("wheel speeds (-5, 0, +5), " + window, "sample", wheels, {close, turning});
  return out;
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
  const EvolutionParams p = ReplayParams(o.params_file, args);
  const int trial =
      static_cast<int>(args.integer("trial", args.get("trial", "0"), 0, p.trials - 1));
  const std::string dir = o.dir;

  const Genome genome = ReadModule(o.genome, true, false);
  const robot::World world = robot::ReadWorldFile(p.worlds.front());
  auto engine = ControllerEngine(p);
  // Lane 0 runs the trial drawn; the others follow in trial order.
  const std::vector<LaneStart> trial_starts = TrialStarts(world, p.seed, p.trials);
  std::vector<int> order{trial};
  for (int t = 0; t < p.trials; ++t) {
    if (t != trial) order.push_back(t);
  }
  std::vector<LaneStart> starts;
  for (int t : order) starts.push_back(trial_starts[static_cast<std::size_t>(t)]);

  // Every output checked before the episode runs; all of them appear at the end, or none.
  MakeOutputDir(dir);
  OutputSet outs;
  std::FILE* csv = outs.Reserve(dir + "/steps.csv").Open();
  for (const char* f : {"trajectory.svg", "activations.svg", "wheels.svg", "report.txt"}) {
    outs.Reserve(dir + "/" + f);
  }
  for (long shot : o.snapshots) outs.Reserve(dir + "/snapshot-" + std::to_string(shot) + ".svg");
  ReplayTrace trace(csv, o.first, o.last, o.snapshots);
  const std::vector<EpisodeResult> lanes =
      RunEpisodes(*engine, std::vector<Genome>(static_cast<std::size_t>(p.trials), genome), world,
                  starts, p.episode, &trace);
  CheckSamples(o, trace.count());
  std::vector<EpisodeResult> results(lanes.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    results[static_cast<std::size_t>(order[k])] = lanes[k];
  }
  const EpisodeResult& r = results[static_cast<std::size_t>(trial)];
  const long last = std::min(o.last, trace.count() - 1);

  // The network, for the neurons' numbers and roles (codi analyze --robot).
  const Genome forced = ForceIoNeurons(genome);
  const Network net =
      ExtractNetwork(GrownEngine("reference", p, forced)->Dump(), forced, p.dendrite);
  const std::vector<Role> roles = ControllerRoles(net);

  outs.Add(dir + "/trajectory.svg",
           robot::TrajectorySvg(world, trace.Path(), r.end == EpisodeEnd::kCrash));
  const std::string window = "samples " + std::to_string(o.first) + ".." + std::to_string(last);
  const Pictures pictures = Draw(trace, roles, o.first, window);
  outs.Add(dir + "/activations.svg", pictures.activations);
  outs.Add(dir + "/wheels.svg", pictures.wheels);
  for (const auto& [sample, pose] : trace.snapshots()) {
    int readings[robot::kSensorCount];
    const int all[robot::kSensorCount] = {0, 1, 2, 3, 4, 5, 6, 7};
    robot::ReadSensors(world, pose, all, robot::kSensorCount, readings, nullptr);
    outs.Add(
        dir + "/snapshot-" + std::to_string(sample) + ".svg",
        robot::SnapshotSvg(world, trace.Path(), pose, readings,
                           "sample " + std::to_string(sample) + " (noise-free readings 0..1023)"));
  }
  outs.Add(dir + "/report.txt", Report(trace, net, roles, r, window));
  outs.Commit();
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
