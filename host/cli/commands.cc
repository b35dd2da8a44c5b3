#include "host/cli/commands.h"

#include <string>

namespace codi {

const std::vector<Command>& Commands() {
  static const std::vector<Command> kCommands = {
      {"run", "load a genome, grow it, run signaling steps, write the state dump", RunCommand,
       CheckRunCommandLine},
      {"random-genome", "write a seeded random genome", RandomGenomeCommand,
       CheckRandomGenomeCommandLine},
      {"sense", "the Khepera's 8 IR readings at a pose in a world", SenseCommand,
       CheckSenseCommandLine},
      {"drive", "drive the Khepera with fixed motor values, one line per step", DriveCommand,
       CheckDriveCommandLine},
      {"world", "write a random arena (a closed corridor loop), or check a world's loop",
       WorldCommand, CheckWorldCommandLine},
      {"evolve", "evolve controllers that drive the Khepera clockwise round a world", EvolveCommand,
       CheckEvolveCommandLine},
      {"sweep", "one evolution per seed, side by side in one batch, and their table", SweepCommand,
       CheckSweepCommandLine},
      {"replay", "run one controller episode and draw its trajectory and signals", ReplayCommand,
       CheckReplayCommandLine},
      {"evaluate", "a controller's fitness and laps on several worlds, several starts each",
       EvaluateCommand, CheckEvaluateCommandLine},
      {"analyze", "read the network a genome grows into: neurons, links, signs, delays",
       AnalyzeCommand, CheckAnalyzeCommandLine},
      {"render", "draw a grown module in 3-D", RenderCommand, CheckRenderCommandLine},
      {"regress", "run engines side by side on drawn cases; explain and shrink a divergence",
       RegressCommand, CheckRegressCommandLine},
  };
  return kCommands;
}

const Command* FindCommand(const std::string& name) {
  for (const Command& c : Commands()) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

bool SpreadsOverRanks(const Command& command) {
  const std::string name = command.name;
  return name == "evolve" || name == "sweep" || name == "evaluate" || name == "analyze";
}

std::string ProgramHelp() {
  std::string s =
      "usage: codi COMMAND [OPTIONS]\n\n"
      "The CoDi-1Bit CAM-Brain machine: grows and runs CoDi-1Bit neural modules on a\n"
      "reference engine, the cycle-accurate Verilator model of the RTL or the bit-packed\n"
      "engine, and drives a simulated Khepera robot in 2-D worlds.\n\ncommands:\n";
  for (const Command& c : Commands()) {
    std::string name = c.name;
    name.resize(16, ' ');
    s += "  " + name + c.summary + "\n";
  }
  return s + "\n'codi COMMAND --help' describes a command.\n";
}

}  // namespace codi
