// codi evolve and codi replay: the seed paper's experiment end to end.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "common/files.h"
#include "format/text_format.h"
#include "host/cli.h"
#include "host/commands.h"
#include "host/controller.h"
#include "host/evolution.h"
#include "robot/svg.h"
#include "sim/engine_factory.h"

namespace codi {

namespace {

const char kEvolveHelp[] =
    R"(usage: codi evolve [--world W] [--population P] [--generations G] [--seed S]
                   [--settle K] [--max-samples N] [--trials N]
                   [--engine packed|reference|verilator] [--out DIR] [--resume DIR]
                   [more options below]

Evolves 5x5x5 CoDi-1Bit controllers that drive the Khepera clockwise round world W
(spec section 8): each genome is grown, Khepera sensors 0, 2, 3, 5 are injected on
the module's side faces, the wheels follow the top and bottom face-centre neurons,
and fitness is the clockwise lap fraction reached before a crash (1.0 = a full lap).
Each generation is evaluated as one batch, one engine lane per genome and trial.
Every random number comes from the seed, so a run is reproduced exactly, on any
engine. After every generation DIR holds: params.txt, log.csv, log.json,
best.genome (the best so far, I/O neurons forced) and checkpoint, each written
atomically; --resume DIR continues a stopped run with the same results.

  --world W          world file (default: the bundled worlds/default.world)
  --population P     genomes per generation, 2..4096 (default 100)
  --generations G    generations, 1..1000000 (default 100)
  --seed S           seed of the run (default 1)
  --settle K         signaling steps per sensor sample, 1..1000 (default 4)
  --max-samples N    sensor samples (robot steps) per episode (default 30000)
  --trials N         start poses per genome, fitness is the mean, 1..64 (default 1)
  --engine E         packed (default), reference or verilator
  --threads N        packed engine threads (default 2)
  --out DIR          where the results go (default out/evolve)
  --resume DIR       continue the run in DIR (other options come from DIR/params.txt;
                     --generations may raise the total)
  --density P        neuron-seed probability per cell (default 0.1)
  --mutation P       mutation probability per cell (default 0.02)
  --crossover P      two-point crossover probability (default 0.9)
  --tournament K     tournament size (default 3)
  --elite N          best genomes kept unchanged (default 2)
  --threshold T      neuron threshold 0..6 (default 2)
  --dendrite M       xor (default) or or
  --noise on|off     sensor and motor noise (default off)
  --keep-going       run every generation even after a full lap
)";

const char kReplayHelp[] =
    R"(usage: codi replay --genome G [--world W] [--engine E] [--out DIR]
                   [--params FILE] [--settle K] [--max-samples N] [--threshold T]
                   [--dendrite M] [--noise on|off] [--seed S]

Runs one episode of genome G (a 5x5x5 controller) from the world's start pose and
writes to DIR (default out/replay): trajectory.svg (the world and the path),
steps.csv (per sample: pose, the four scaled inputs, the counter of every neuron,
the two outputs and the wheel speeds), activations.svg (neuron counters over time)
and wheels.svg (the wheel speeds). Prints the fitness and why the episode ended.
--params takes world, settle, max-samples, threshold, dendrite and noise from an
evolve run's params.txt; explicit options override it.
)";

std::string Csv(const std::vector<GenerationLog>& log) {
  std::string s = "generation,best,mean,spread,best_so_far,elapsed_s,evaluations_per_s\n";
  char buf[200];
  for (const GenerationLog& e : log) {
    std::snprintf(buf, sizeof buf, "%d,%.6f,%.6f,%.6f,%.6f,%.3f,%.1f\n", e.generation, e.best,
                  e.mean, e.spread, e.best_so_far, e.elapsed, e.evaluations_per_second);
    s += buf;
  }
  return s;
}

std::string Json(const std::vector<GenerationLog>& log) {
  std::string s = "[\n";
  char buf[300];
  for (std::size_t i = 0; i < log.size(); ++i) {
    const GenerationLog& e = log[i];
    std::snprintf(buf, sizeof buf,
                  "  {\"generation\": %d, \"best\": %.6f, \"mean\": %.6f, \"spread\": %.6f, "
                  "\"best_so_far\": %.6f, \"elapsed_s\": %.3f, \"evaluations_per_s\": %.1f}%s\n",
                  e.generation, e.best, e.mean, e.spread, e.best_so_far, e.elapsed,
                  e.evaluations_per_second, i + 1 < log.size() ? "," : "");
    s += buf;
  }
  return s + "]\n";
}

std::string Clock(double seconds) {
  const long s = std::lround(seconds);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

void Progress(const Evolution& ev, bool tty) {
  const GenerationLog& e = ev.log().back();
  const int total = ev.params().generations;
  const double per_gen = e.elapsed / static_cast<double>(ev.log().size());
  const int done = e.generation + 1;
  const int width = 24;
  const int filled = width * done / total;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(static_cast<std::size_t>(width), '.');
  char buf[256];
  std::snprintf(buf, sizeof buf, "[%s] gen %d/%d  best %.3f  mean %.3f  %.0f evals/s  left %s",
                bar.c_str(), done, total, e.best_so_far, e.mean, e.evaluations_per_second,
                Clock(per_gen * (total - done)).c_str());
  if (tty) {
    std::cerr << "\r" << buf << "\x1b[K" << std::flush;
  } else {
    std::cerr << buf << "\n";
  }
}

}  // namespace

int EvolveCommand(const std::vector<std::string>& words) {
  Args args(words, {{"world", 1},     {"population", 1},  {"generations", 1}, {"seed", 1},
                    {"settle", 1},    {"max-samples", 1}, {"trials", 1},      {"engine", 1},
                    {"threads", 1},   {"out", 1},         {"resume", 1},      {"density", 1},
                    {"mutation", 1},  {"crossover", 1},   {"tournament", 1},  {"elite", 1},
                    {"threshold", 1}, {"dendrite", 1},    {"noise", 1},       {"keep-going", 0}});
  if (args.help()) {
    std::cout << kEvolveHelp;
    return 0;
  }
  EvolutionParams p;
  std::string dir = args.get("out", "out/evolve");
  const bool resume = args.has("resume");
  if (resume) {
    for (const char* f : {"world", "population", "seed", "settle", "max-samples", "trials",
                          "engine", "threads", "out", "density", "mutation", "crossover",
                          "tournament", "elite", "threshold", "dendrite", "noise", "keep-going"}) {
      if (args.has(f)) {
        throw UsageError(std::string("--") + f +
                         " cannot be combined with --resume (the run's options are in its "
                         "params.txt)");
      }
    }
    dir = args.get("resume", "");
    p = ParseParams(ReadTextFile(dir + "/params.txt"), dir + "/params.txt");
    if (args.has("generations")) {
      p.generations =
          static_cast<int>(args.integer("generations", args.get("generations", ""), 1, 1000000));
    }
  } else {
    p.world = args.get("world", p.world);
    p.population =
        static_cast<int>(args.integer("population", args.get("population", "100"), 2, 4096));
    p.generations =
        static_cast<int>(args.integer("generations", args.get("generations", "100"), 1, 1000000));
    p.seed = args.seed("seed", args.get("seed", "1"));
    p.episode.settle = static_cast<int>(args.integer("settle", args.get("settle", "4"), 1, 1000));
    p.episode.max_samples = static_cast<int>(
        args.integer("max-samples", args.get("max-samples", "30000"), 1, 10000000));
    p.trials = static_cast<int>(args.integer("trials", args.get("trials", "1"), 1, 64));
    p.engine = args.choice("engine", args.get("engine", "packed"), EngineNames());
    p.threads = static_cast<int>(args.integer("threads", args.get("threads", "2"), 1, kMaxThreads));
    p.density = args.real("density", args.get("density", "0.1"), 0, 1);
    p.mutation = args.real("mutation", args.get("mutation", "0.02"), 0, 1);
    p.crossover = args.real("crossover", args.get("crossover", "0.9"), 0, 1);
    p.tournament =
        static_cast<int>(args.integer("tournament", args.get("tournament", "3"), 1, p.population));
    p.elite = static_cast<int>(args.integer("elite", args.get("elite", "2"), 0, p.population - 1));
    p.threshold = static_cast<int>(args.integer("threshold", args.get("threshold", "2"), 0, 6));
    p.dendrite = DendriteFlag(args, Dendrite::kXor);
    p.episode.noise = args.choice("noise", args.get("noise", "off"), {"on", "off"}) == "on";
    p.keep_going = args.has("keep-going");
    if (std::filesystem::exists(dir + "/checkpoint")) {
      throw UsageError(dir + " already holds a run (use --resume " + dir +
                       " to continue it, or another --out)");
    }
  }
  CheckParams(p);
  Evolution ev(p);  // reads the world: a bad file fails here, before anything is written
  if (resume) {
    ev.Restore(ReadTextFile(dir + "/checkpoint"), dir + "/checkpoint");
  } else {
    ev.Start();
    std::filesystem::create_directories(dir);
    WriteFileAtomic(dir + "/params.txt", FormatParams(p));
  }
  if (resume && args.has("generations")) WriteFileAtomic(dir + "/params.txt", FormatParams(p));
  const bool tty = ::isatty(2) != 0;
  std::cerr << "codi evolve: " << p.engine << " engine, population " << p.population << " x "
            << p.trials << " trial(s), settle " << p.episode.settle << ", world " << p.world
            << (resume ? ", resumed at generation " + std::to_string(ev.generation()) : "") << "\n";
  while (!ev.Done()) {
    const double before = ev.log().empty() ? 0 : ev.log().back().elapsed;
    ev.Step(before);
    WriteFileAtomic(dir + "/log.csv", Csv(ev.log()));
    WriteFileAtomic(dir + "/log.json", Json(ev.log()));
    WriteFileAtomic(dir + "/best.genome", FormatGenome(ev.best()));
    WriteFileAtomic(dir + "/checkpoint", ev.Checkpoint());
    Progress(ev, tty);
  }
  if (tty) std::cerr << "\n";
  const GenerationLog& last = ev.log().back();
  std::printf("best fitness %.4f after %d generations (%.1f s); results in %s/\n",
              ev.best_fitness(), last.generation + 1, last.elapsed, dir.c_str());
  return 0;
}

int ReplayCommand(const std::vector<std::string>& words) {
  Args args(words, {{"genome", 1},
                    {"world", 1},
                    {"engine", 1},
                    {"out", 1},
                    {"params", 1},
                    {"settle", 1},
                    {"max-samples", 1},
                    {"threshold", 1},
                    {"dendrite", 1},
                    {"noise", 1},
                    {"seed", 1}});
  if (args.help()) {
    std::cout << kReplayHelp;
    return 0;
  }
  args.require("genome");
  EvolutionParams p;
  if (args.has("params"))
    p = ParseParams(ReadTextFile(args.get("params", "")), args.get("params", ""));
  p.world = args.get("world", p.world);
  p.episode.settle = static_cast<int>(
      args.integer("settle", args.get("settle", std::to_string(p.episode.settle)), 1, 1000));
  p.episode.max_samples = static_cast<int>(args.integer(
      "max-samples", args.get("max-samples", std::to_string(p.episode.max_samples)), 1, 10000000));
  p.threshold = static_cast<int>(
      args.integer("threshold", args.get("threshold", std::to_string(p.threshold)), 0, 6));
  p.dendrite = DendriteFlag(args, p.dendrite);
  if (args.has("noise"))
    p.episode.noise = args.choice("noise", args.get("noise", ""), {"on", "off"}) == "on";
  const std::string engine_name =
      args.choice("engine", args.get("engine", "packed"), EngineNames());
  const std::uint64_t seed = args.seed("seed", args.get("seed", "1"));
  const std::string dir = args.get("out", "out/replay");

  const Genome genome = ReadGenomeFile(args.get("genome", ""));
  if (genome.size != kControllerSize) {
    throw std::runtime_error(args.get("genome", "") + ": the controller is " +
                             kControllerSize.str() + ", this genome is " + genome.size.str());
  }
  const robot::World world = robot::ReadWorldFile(p.world);
  MachineParams m;
  m.size = kControllerSize;
  m.threshold = p.threshold;
  m.dendrite = p.dendrite;
  auto engine = MakeEngine(engine_name, m);
  EpisodeTrace trace;
  const EpisodeResult r = RunEpisodes(*engine, {genome}, world,
                                      {{world.start(), DeriveSeed(seed, 0)}}, p.episode, &trace)[0];

  std::filesystem::create_directories(dir);
  WriteFileAtomic(dir + "/trajectory.svg",
                  robot::TrajectorySvg(world, trace.poses, r.end == EpisodeEnd::kCrash));
  std::string csv = "sample,x,y,heading_deg,in0,in2,in3,in5";
  for (int cell : trace.neurons) csv += ",acc" + std::to_string(cell);
  csv += ",out_left,out_right,speed_left,speed_right\n";
  char buf[128];
  for (std::size_t i = 0; i < trace.scaled.size(); ++i) {
    const robot::Pose& q = trace.poses[i];
    std::snprintf(buf, sizeof buf, "%zu,%.3f,%.3f,%.3f", i, q.p.x(), q.p.y(),
                  robot::HeadingDegrees(q.heading));
    csv += buf;
    for (int v : trace.scaled[i]) csv += "," + std::to_string(v);
    for (int v : trace.acc[i]) csv += "," + std::to_string(v);
    csv += "," + std::to_string(trace.outputs[i][0]) + "," + std::to_string(trace.outputs[i][1]) +
           "," + std::to_string(trace.speeds[i][0]) + "," + std::to_string(trace.speeds[i][1]) +
           "\n";
  }
  WriteFileAtomic(dir + "/steps.csv", csv);
  std::vector<robot::Series> acts;
  for (std::size_t k = 0; k < trace.neurons.size(); ++k) {
    const int cell = trace.neurons[k];
    robot::Series s{"neuron " + std::to_string(cell % 5) + "," + std::to_string(cell / 5 % 5) +
                        "," + std::to_string(cell / 25),
                    {}};
    for (const auto& a : trace.acc) s.values.push_back(a[k]);
    acts.push_back(std::move(s));
  }
  WriteFileAtomic(dir + "/activations.svg",
                  robot::LinePlotSvg("neuron counters (acc) per sample", acts, true));
  robot::Series left{"left wheel", {}}, right{"right wheel", {}};
  for (const auto& s : trace.speeds) {
    left.values.push_back(s[0]);
    right.values.push_back(s[1]);
  }
  WriteFileAtomic(dir + "/wheels.svg", robot::LinePlotSvg("wheel speeds", {left, right}, false));
  std::printf("fitness %.4f, episode ended by %s after %d samples; pictures in %s/\n", r.fitness,
              EpisodeEndName(r.end), r.samples, dir.c_str());
  return 0;
}

}  // namespace codi
