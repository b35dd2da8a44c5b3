// commands.h: the codi subcommands. Each takes the words after its name and returns the
// process exit status; bad command lines throw UsageError, bad files and other failures
// throw std::exception with a one-line message.
#ifndef CODI_HOST_COMMANDS_H_
#define CODI_HOST_COMMANDS_H_

#include <cstdint>
#include <string>
#include <vector>

namespace codi {

// One subcommand: its name, its line in codi --help, the command, and its command line checked
// alone (as the command checks it, without reading a file or running anything).
struct Command {
  const char* name;
  const char* summary;
  int (*run)(const std::vector<std::string>& args);
  void (*check)(const std::vector<std::string>& args);
};

// Every subcommand, in the order codi --help lists them.
const std::vector<Command>& Commands();
// The subcommand called name, or null.
const Command* FindCommand(const std::string& name);
// Whether the subcommand spreads its work over MPI ranks (evolve, sweep, evaluate, analyze);
// the others run on one.
bool SpreadsOverRanks(const Command& command);
// codi --help.
std::string ProgramHelp();

int RunCommand(const std::vector<std::string>& args);
int RandomGenomeCommand(const std::vector<std::string>& args);
int RegressCommand(const std::vector<std::string>& args);
int SenseCommand(const std::vector<std::string>& args);
int DriveCommand(const std::vector<std::string>& args);
int EvolveCommand(const std::vector<std::string>& args);
int ReplayCommand(const std::vector<std::string>& args);
int EvaluateCommand(const std::vector<std::string>& args);
int AnalyzeCommand(const std::vector<std::string>& args);
int RenderCommand(const std::vector<std::string>& args);
int WorldCommand(const std::vector<std::string>& args);
int SweepCommand(const std::vector<std::string>& args);

// Each command's command line checked as the command checks it, without reading a file or
// running anything: throws UsageError (or InputError) exactly where the command would.
void CheckRunCommandLine(const std::vector<std::string>& args);
void CheckRandomGenomeCommandLine(const std::vector<std::string>& args);
void CheckRegressCommandLine(const std::vector<std::string>& args);
void CheckSenseCommandLine(const std::vector<std::string>& args);
void CheckDriveCommandLine(const std::vector<std::string>& args);
void CheckEvolveCommandLine(const std::vector<std::string>& args);
void CheckReplayCommandLine(const std::vector<std::string>& args);
void CheckEvaluateCommandLine(const std::vector<std::string>& args);
void CheckAnalyzeCommandLine(const std::vector<std::string>& args);
void CheckRenderCommandLine(const std::vector<std::string>& args);
void CheckWorldCommandLine(const std::vector<std::string>& args);
void CheckSweepCommandLine(const std::vector<std::string>& args);

// sweep.txt of a sweep's folder: its seeds. Throws InputError "NAME:LINE: ..." unless it is
// "codi-sweep 1" and one line "seeds A-B" (A <= B, at most 64 seeds).
std::vector<std::uint64_t> ParseSweepFile(const std::string& text, const std::string& name);

}  // namespace codi

#endif  // CODI_HOST_COMMANDS_H_
