// codi-sc: one controller episode on the SystemC virtual platform (platform.h), with the
// options of codi replay; writes the same steps.csv.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <systemc>
#include <vector>

#include "common/files.h"
#include "host/cli/cli.h"
#include "host/cli/options.h"
#include "host/ga/run_setup.h"
#include "host/io/controller_io.h"
#include "host/io/replay_trace.h"
#include "platform/platform.h"
#include "platform/register_map.h"
#include "robot/world.h"

namespace codi {
namespace {

const char kUsage[] =
    R"(usage: codi-sc --genome G [--params FILE] [--trial T] [--out DIR] [--world W]
               [--settle K] [--max-samples N] [--threshold T] [--dendrite M]
               [--noise on|off] [--seed S] [--no-steps]

Runs one episode of genome G (a 5x5x5 controller) on the SystemC virtual platform: the
machine's RTL, verilated as a SystemC module on a 100 MHz clock, behind a TLM-2.0
register interface; a host initiator that runs the controller loop over the bus; and
the simulated Khepera. Writes DIR/steps.csv (default out/sc), sample for sample the file
codi replay writes for trial T with the same options, and prints the trial's fitness
and the platform's figures: clock cycles, bus transactions and simulated time.

)";

// The platform is the engine: no --engine.
const OptionTable& Options() {
  static const OptionTable table(
      std::vector<Option>{
          Required(TextOption("genome", "G", "the controller's genome (codi-genome 1, 5x5x5)")),
          TextOption("params", "FILE", "an evolve run's params.txt"),
          TextOption("trial", "T",
                     "the trial's start pose and noise stream, 0..trials-1 (default 0)"),
      } +
      ParamTableOptions(true, "engine") +
      std::vector<Option>{
          TextOption("out", "DIR", "where steps.csv goes (default out/sc)"),
          SwitchOption("no-steps",
                       "no steps.csv: the host reads only the two output neurons per sample, as "
                       "a board's controller would"),
      });
  return table;
}

std::string Help() { return kUsage + Options().Help(); }

int Main(const std::vector<std::string>& words) {
  const Args args = Options().Parse(words);
  if (args.help()) {
    std::cout << Help();
    return 0;
  }
  EvolutionParams defaults;
  ApplyParamFlags(args, true, &defaults);
  const EvolutionParams p = ReplayParams(args.get("params", ""), args);
  const int trial =
      static_cast<int>(args.integer("trial", args.get("trial", "0"), 0, p.trials - 1));
  const std::string dir = args.get("out", "out/sc");
  const Genome genome = ReadModule(args.get("genome", ""), true, false);
  const robot::World world = robot::ReadWorldFile(p.worlds.front());

  platform::EpisodeSetup setup;
  setup.genome = genome;
  setup.machine = MachineParams{kControllerSize, p.threshold, p.dendrite};
  setup.world = &world;
  setup.start = TrialStarts(world, p.seed, p.trials)[static_cast<std::size_t>(trial)];
  setup.episode = p.episode;
  const bool steps = !args.has("no-steps");
  std::unique_ptr<ReplayTrace> trace;
  OutputSet outs;
  if (steps) {
    MakeOutputDir(dir);
    std::FILE* csv = outs.Reserve(dir + "/steps.csv").Open();
    trace = std::make_unique<ReplayTrace>(csv, 0, 10000000, std::vector<long>{});
    setup.observer = trace.get();
  }
  const platform::PlatformReport r = platform::RunPlatformEpisode(setup);
  outs.Commit();

  const double samples = static_cast<double>(r.samples);
  const double bus = static_cast<double>(r.reads + r.writes);
  const std::string where = steps ? "; steps.csv in " + dir + "/" : "";
  std::printf("trial %d: fitness %.6f, episode ended by %s after %d samples%s\n", trial,
              r.result.fitness, EpisodeEndName(r.result.end), r.result.samples, where.c_str());
  std::printf(
      "platform: %llu clock cycles (%.3f ms simulated at %.0f MHz; growth done at %.3f ms), "
      "%llu bus transactions (%llu reads, %llu writes); per sample %.1f transactions, %.1f "
      "cycles, %.2f us simulated; %.2f s wall, %.0f cycles/s, %.0f samples/s\n",
      static_cast<unsigned long long>(r.cycles), r.sim_seconds * 1e3, 1e3 / platform::kClockNs,
      r.grown_sim_seconds * 1e3, static_cast<unsigned long long>(r.reads + r.writes),
      static_cast<unsigned long long>(r.reads), static_cast<unsigned long long>(r.writes),
      bus / samples, static_cast<double>(r.cycles) / samples,
      (r.sim_seconds - r.grown_sim_seconds) / samples * 1e6, r.wall_seconds,
      static_cast<double>(r.cycles) / r.wall_seconds, samples / r.wall_seconds);
  return 0;
}

}  // namespace
}  // namespace codi

int sc_main(int argc, char* argv[]) {
  const std::vector<std::string> words(argv + 1, argv + argc);
  return codi::GuardedMain("codi-sc", [&] { return codi::Main(words); });
}

int main(int argc, char** argv) { return codi::platform::PlatformMain(argc, argv); }
