// codi render: a grown module in 3-D.
#include <iostream>
#include <string>
#include <vector>

#include "analysis/network.h"
#include "analysis/render.h"
#include "common/files.h"
#include "format/text_format.h"
#include "host/cli/cli.h"
#include "host/cli/commands.h"
#include "host/cli/engines.h"
#include "host/cli/options.h"
#include "host/episode/episodes.h"
#include "host/ga/evolution.h"
#include "host/ga/evolve_options.h"
#include "sim/engine_factory.h"

namespace codi {

namespace {

const char kUsage[] =
    R"(usage: codi render --genome G [--robot] [--slab Z0:Z1] [--signal N] [--params FILE]
                   [--world W] [--out cube.svg] [episode options]

Grows genome G and draws it in 3-D (an isometric SVG): every neuron with its number,
its axon cells (squares) and dendrite cells (diamonds) in the neuron's own hue, so
each tree reads as one colour, drawn translucent and back to front. --slab Z0:Z1
draws only those z layers (for large modules). --signal N also runs the module and
rings the cells that carry a spike at the end: with --robot (a 5x5x5 controller, its
I/O neurons forced), N samples of its episode in the world (--params or --world);
without, N signaling steps with no input.

)";

const OptionTable& RenderOptionTable() {
  static const OptionTable table(
      std::vector<Option>{
          Required(TextOption("genome", "G", "the genome (codi-genome 1)")),
          SwitchOption("robot", "a 5x5x5 controller: force its I/O neurons"),
          TextOption("slab", "Z0:Z1", "the z layers drawn (default all)"),
          IntegerOption("signal", "N", 0, 1000000, "0",
                        "run N samples (--robot) or signaling steps first"),
          TextOption("params", "FILE", "an evolve run's params.txt (episode options)"),
      } +
      ParamTableOptions(true) +
      std::vector<Option>{TextOption("out", "FILE", "the picture (default cube.svg)")});
  return table;
}

std::string Help() { return kUsage + RenderOptionTable().Help(); }

struct RenderArgs {
  bool help = false, robot = false, slab = false;
  std::string genome, params_file, out;
  long z_lo = 0, z_hi = 63, signal = 0;
};

RenderArgs ParseRender(const std::vector<std::string>& words, Args* args_out) {
  const Args args = RenderOptionTable().Parse(words);
  RenderArgs o;
  o.help = args.help();
  if (o.help) return o;
  EvolutionParams defaults;
  ApplyParamFlags(args, true, &defaults);
  o.robot = args.has("robot");
  o.genome = args.get("genome", "");
  o.params_file = args.get("params", "");
  o.out = args.get("out", "cube.svg");
  o.signal = RenderOptionTable().Integer(args, "signal");
  o.slab = args.has("slab");
  if (o.slab) {
    const std::string text = args.get("slab", "");
    const std::size_t colon = text.find(':');
    if (colon == std::string::npos) {
      throw UsageError("--slab: expected Z0:Z1, found '" + text + "'");
    }
    o.z_lo = args.integer("slab", text.substr(0, colon), 0, kMaxDim - 1);
    o.z_hi = args.integer("slab", text.substr(colon + 1), 0, kMaxDim - 1);
    if (o.z_hi < o.z_lo) throw UsageError("--slab: expected Z0 <= Z1, found '" + text + "'");
  }
  if (args_out) *args_out = args;
  return o;
}

}  // namespace

void CheckRenderCommandLine(const std::vector<std::string>& words) { ParseRender(words, nullptr); }

int RenderCommand(const std::vector<std::string>& words) {
  Args args({}, {});
  const RenderArgs o = ParseRender(words, &args);
  if (o.help) {
    std::cout << Help();
    return 0;
  }
  const EvolutionParams ep = ReplayParams(o.params_file, args);
  const Genome genome = ReadModule(o.genome, o.robot);
  if (o.slab && o.z_hi >= genome.size.z) {
    throw UsageError("--slab " + std::to_string(o.z_lo) + ":" + std::to_string(o.z_hi) +
                     ": the module has z layers 0.." + std::to_string(genome.size.z - 1));
  }
  OutputSet outs;
  outs.Reserve(o.out);
  auto engine = GrownEngine(ep.engine, ep, genome);
  const Network net = ExtractNetwork(engine->Dump(), genome, ep.dendrite);
  std::string what = "grown";
  if (o.signal > 0 && o.robot) {
    const robot::World world = robot::ReadWorldFile(ep.worlds.front());
    EpisodeParams episode = ep.episode;
    episode.max_samples = static_cast<int>(o.signal);
    const EpisodeResult r =
        RunEpisodes(*engine, {genome}, world, TrialStarts(world, ep.seed, 1), episode, nullptr)[0];
    what = "after " + std::to_string(r.samples) + " samples in " + ep.worlds.front();
  } else if (o.signal > 0) {
    engine->SignalSteps(static_cast<int>(o.signal));
    what = "after " + std::to_string(o.signal) + " signaling steps";
  }
  RenderOptions ro;
  ro.z_lo = static_cast<int>(o.z_lo);
  ro.z_hi = static_cast<int>(o.z_hi);
  ro.title =
      genome.size.str() + " module, " + std::to_string(net.neurons.size()) + " neurons, " + what;
  outs.Add(o.out, ModuleSvg(net, engine->Dump(), ro));
  outs.Commit();
  std::cout << "drew " << net.neurons.size() << " neurons of " << o.genome << " (" << what
            << ") in " << o.out << "\n";
  return 0;
}

}  // namespace codi
