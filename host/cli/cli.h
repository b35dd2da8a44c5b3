// cli.h: command-line parsing for the codi subcommands: flags with a fixed number of values,
// strict value parsing, and one-line errors.
#ifndef CODI_HOST_CLI_H_
#define CODI_HOST_CLI_H_

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/files.h"
#include "common/input_error.h"
#include "format/genome.h"
#include "host/ga/evolve_options.h"

namespace codi {

// Runs a program's body as every program of the project runs: standard input, output and error
// held open (a closed one reads as an error, never as a file opened in its place); a
// UsageError printed as "PREFIX: error: WHAT" with status 2, any other exception with status
// 1, a QuietExit (another rank failed and said why) with its status and nothing printed; then
// standard output flushed and checked, so that output lost (a full device, a closed stream) is
// "PREFIX: error: standard output: WHY" and status 1, never 0. Under MPI, an error this rank met
// alone after the ranks agreed to run ends the job (Ranks::Abort).
int GuardedMain(const std::string& prefix, const std::function<int()>& body);

struct FlagSpec {
  std::string name;         // without the leading "--"
  int values;               // how many values follow the flag
  bool repeatable = false;  // may be given more than once (Args::all holds every value)
};

class Args {
 public:
  // Parses argv-style words against the flags a subcommand accepts. "--help" is always
  // accepted. Throws UsageError for an unknown flag, a missing value, a repeated flag (unless
  // repeatable) or a stray word.
  Args(const std::vector<std::string>& words, const std::vector<FlagSpec>& specs);

  bool has(const std::string& name) const { return values_.count(name) != 0; }
  bool help() const { return has("help"); }
  // The single value of a flag, or fallback when absent.
  std::string get(const std::string& name, const std::string& fallback) const;
  const std::vector<std::string>& all(const std::string& name) const;
  // Throws UsageError unless the flag was given.
  void require(const std::string& name) const;

  // Strict conversions of a flag's value; the message names the flag and the range.
  long integer(const std::string& flag, const std::string& text, long lo, long hi) const;
  double real(const std::string& flag, const std::string& text, double lo, double hi) const;
  std::string choice(const std::string& flag, const std::string& text,
                     const std::vector<std::string>& options) const;
  // A generator seed, 0..2^64-1.
  std::uint64_t seed(const std::string& flag, const std::string& text) const;

 private:
  std::map<std::string, std::vector<std::string>> values_;
};

// Sets every option of the table given on the command line; throws UsageError
// "--NAME: expected ...".
void ApplyParamFlags(const Args& args, bool replay, EvolutionParams* p);
// One --help line: "  --NAME VALUE   help", the help from column 21, wrapped before 89.
std::string HelpLine(const std::string& flag, const std::string& help);

// CheckParams for parameters a command line set or changed: its reason as a UsageError.
void CheckCommandLineParams(const EvolutionParams& p);

// The episode and machine options of a command that replays a controller: from params_file
// (an evolve run's params.txt) when not empty, then the flags of the table marked .replay;
// checked (CheckParams).
EvolutionParams ReplayParams(const std::string& params_file, const Args& args);

// The genome at path; with controller, it must be a kControllerSize controller (else an
// InputError naming the file), and force_io forces its I/O neurons (ForceIoNeurons).
Genome ReadModule(const std::string& path, bool controller, bool force_io = true);

// The worlds of --world W (repeatable) or --worlds DIR (every *.world file in DIR, in name
// order; the folder is listed only when list_folder), never both, none twice (after resolving
// the path): a UsageError otherwise. Empty when neither flag is given.
std::vector<std::string> WorldFlags(const Args& args, bool list_folder);

// Whether folder dir holds a run of codi evolve or codi sweep (its params.txt, checkpoint or
// sweep.txt), which a new run there would overwrite.
bool HoldsRun(const std::string& dir);
// A run's folder made ready before anything in it is read: with resume, dir must be a folder,
// and is locked; otherwise it must take new outputs (CheckOutputDir) and is locked if it exists
// (so that a run going on in it is named as such). Null when nothing was locked.
std::unique_ptr<DirLock> LockRunFolder(const std::string& dir, bool resume);
// For a new run (not resume): a UsageError naming --resume when dir already holds a run.
void CheckNoRunIn(const std::string& dir, bool resume);

}  // namespace codi

#endif  // CODI_HOST_CLI_H_
