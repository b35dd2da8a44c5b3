// codi: the command-line program of the CoDi-1Bit machine.
#include <iostream>
#include <string>
#include <vector>

#include "host/cli/cli.h"
#include "host/cli/commands.h"
#include "host/mpi/ranks.h"

int main(int argc, char** argv) {
  std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty() || words[0] == "--help" || words[0] == "help") {
    const int status = codi::GuardedMain("codi", [&] {
      if (codi::Ranks::Launched().root()) std::cout << codi::ProgramHelp();
      return words.empty() ? 2 : 0;
    });
    codi::Ranks::Finish();
    return status;
  }
  const std::string name = words[0];
  words.erase(words.begin());
  const int status = codi::GuardedMain("codi " + name, [&] {
    codi::Ranks& ranks = codi::Ranks::Launched();
    const codi::Command* command = nullptr;
    ranks.Agreed([&] {
      command = codi::FindCommand(name);
      if (!command) throw codi::UsageError("unknown command '" + name + "' (see codi --help)");
      if (ranks.size() > 1 && !codi::SpreadsOverRanks(*command)) {
        std::string spread;
        for (const codi::Command& c : codi::Commands()) {
          if (codi::SpreadsOverRanks(c)) spread += std::string(spread.empty() ? "" : ", ") + c.name;
        }
        throw codi::UsageError("codi " + name + " runs on one rank; under mpirun only " + spread +
                               " spread their work (mpirun -np 1, or no mpirun)");
      }
    });
    return command->run(words);
  });
  codi::Ranks::Finish();
  return status;
}
