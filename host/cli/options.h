// options.h: a subcommand's options declared once, each with its values, kind, range, default
// and help; the table parses the command line, reads each value within its range and writes
// the option lines of --help.
#ifndef CODI_HOST_CLI_OPTIONS_H_
#define CODI_HOST_CLI_OPTIONS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "host/cli/cli.h"

namespace codi {

struct Option {
  enum class Kind { kText, kInteger, kReal, kChoice, kSeed, kSwitch };
  std::string name;         // without the leading "--"
  std::string values;       // its values in --help ("N", "X Y H"); "" for a switch
  Kind kind = Kind::kText;  // how each value is read
  std::string help;
  std::string fallback;              // the default, "" for none
  double lo = 0, hi = 0;             // kInteger and kReal: the range of every value
  std::vector<std::string> choices;  // kChoice
  int count = 1;                     // values after the flag (a switch: 0)
  bool required = false;             // the command needs it (unless --help)
  bool repeatable = false;           // may be given more than once (Args::all holds each value)
};

// The kinds of option, for the tables' declarations. count: values after the flag, each read
// with the same range.
Option TextOption(const std::string& name, const std::string& values, const std::string& help,
                  int count = 1);
Option IntegerOption(const std::string& name, const std::string& values, long lo, long hi,
                     const std::string& fallback, const std::string& help, int count = 1);
Option RealOption(const std::string& name, const std::string& values, double lo, double hi,
                  const std::string& fallback, const std::string& help, int count = 1);
Option ChoiceOption(const std::string& name, const std::vector<std::string>& choices,
                    const std::string& fallback, const std::string& help);
Option SeedOption(const std::string& name, const std::string& fallback, const std::string& help);
Option SwitchOption(const std::string& name, const std::string& help);
// The option, needed; the option, repeatable.
Option Required(Option o);
Option Repeatable(Option o);
// The options of the run's parameter table (host/ga/evolve_options.h) a command takes, with
// their help and defaults: replay, those marked .replay (a replay's world not repeatable);
// never the option named except. ApplyParamFlags reads their values.
std::vector<Option> ParamTableOptions(bool replay, const std::string& except = "");
// a's options, then b's.
std::vector<Option> operator+(std::vector<Option> a, const std::vector<Option>& b);

class OptionTable {
 public:
  explicit OptionTable(std::vector<Option> options);

  // The command line parsed against the table (UsageError for an unknown, repeated or short
  // option); unless it asks for --help, every required option must be there.
  Args Parse(const std::vector<std::string>& words) const;
  // The option lines of --help, in the table's order, each help followed by its range and
  // default.
  std::string Help() const;
  const std::vector<Option>& options() const { return options_; }

  // Value k of an option, or its default when absent, read within its range (UsageError
  // "--NAME: ..." otherwise). Asking for an option the table lacks is a logic_error.
  long Integer(const Args& args, const std::string& name, int k = 0) const;
  double Real(const Args& args, const std::string& name, int k = 0) const;
  std::string Text(const Args& args, const std::string& name) const;
  std::string Choice(const Args& args, const std::string& name) const;
  std::uint64_t Seed(const Args& args, const std::string& name) const;

 private:
  const Option& Find(const std::string& name, Option::Kind kind) const;
  std::string Value(const Args& args, const Option& o, int k) const;

  std::vector<Option> options_;
};

}  // namespace codi

#endif  // CODI_HOST_CLI_OPTIONS_H_
