// codi: the command-line program of the CoDi-1Bit machine.
#include <iostream>
#include <string>
#include <vector>

#include "host/cli.h"
#include "host/commands.h"

namespace {

const char kHelp[] = R"(usage: codi COMMAND [OPTIONS]

The CoDi-1Bit CAM-Brain machine: grows and runs CoDi-1Bit neural modules on a
reference engine, the cycle-accurate Verilator model of the RTL or the bit-packed
engine, and drives a simulated Khepera robot in 2-D worlds.

commands:
  run             load a genome, grow it, run signaling steps, write the state dump
  random-genome   write a seeded random genome
  sense           the Khepera's 8 IR readings at a pose in a world
  drive           drive the Khepera with fixed motor values, one line per step
  world           write a random arena (a closed corridor loop), or check a world's loop
  evolve          evolve controllers that drive the Khepera clockwise round a world
  sweep           one evolution per seed, side by side in one batch, and their table
  replay          run one controller episode and draw its trajectory and signals
  evaluate        a controller's fitness and laps on several worlds, several starts each
  analyze         read the network a genome grows into: neurons, links, signs, delays
  render          draw a grown module in 3-D

'codi COMMAND --help' describes a command.
)";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty() || words[0] == "--help" || words[0] == "help") {
    return codi::GuardedMain("codi", [&] {
      std::cout << kHelp;
      return words.empty() ? 2 : 0;
    });
  }
  const std::string cmd = words[0];
  words.erase(words.begin());
  return codi::GuardedMain("codi " + cmd, [&] {
    if (cmd == "run") return codi::RunCommand(words);
    if (cmd == "random-genome") return codi::RandomGenomeCommand(words);
    if (cmd == "sense") return codi::SenseCommand(words);
    if (cmd == "drive") return codi::DriveCommand(words);
    if (cmd == "evolve") return codi::EvolveCommand(words);
    if (cmd == "replay") return codi::ReplayCommand(words);
    if (cmd == "evaluate") return codi::EvaluateCommand(words);
    if (cmd == "analyze") return codi::AnalyzeCommand(words);
    if (cmd == "render") return codi::RenderCommand(words);
    if (cmd == "world") return codi::WorldCommand(words);
    if (cmd == "sweep") return codi::SweepCommand(words);
    throw codi::UsageError("unknown command '" + cmd + "' (see codi --help)");
  });
}
