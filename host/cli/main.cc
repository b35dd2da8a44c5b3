// codi: the command-line program of the CoDi-1Bit machine.
#include <iostream>
#include <string>
#include <vector>

#include "host/cli/cli.h"
#include "host/cli/commands.h"

int main(int argc, char** argv) {
  std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty() || words[0] == "--help" || words[0] == "help") {
    return codi::GuardedMain("codi", [&] {
      std::cout << codi::ProgramHelp();
      return words.empty() ? 2 : 0;
    });
  }
  const std::string name = words[0];
  words.erase(words.begin());
  return codi::GuardedMain("codi " + name, [&] {
    const codi::Command* command = codi::FindCommand(name);
    if (!command) throw codi::UsageError("unknown command '" + name + "' (see codi --help)");
    return command->run(words);
  });
}
