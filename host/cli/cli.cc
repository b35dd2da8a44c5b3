#include "host/cli/cli.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <new>
#include <set>

#include "common/files.h"
#include "common/input_error.h"
#include "common/tokenizer.h"
#include "format/text_format.h"
#include "host/ga/run_setup.h"
#include "host/io/controller_io.h"
#include "host/mpi/ranks.h"

namespace codi {

namespace {

// Fills a closed standard descriptor with /dev/null opened the other way, so that a file the
// program opens never takes its number and writes to it fail.
void HoldStandardDescriptors() {
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    const int got = ::open("/dev/null", fd == 0 ? O_WRONLY : O_RDONLY);
    if (got >= 0 && got != fd) {
      ::dup2(got, fd);
      ::close(got);
    }
  }
}

// A message on one line: control bytes (a newline in a path) escaped as \n, \t, \xHH.
std::string OneLine(const std::string& message) {
  std::string out;
  for (char c : message) {
    const auto u = static_cast<unsigned char>(c);
    out += u < 0x20 || u == 0x7f ? ShownPath(std::string(1, c)) : std::string(1, c);
  }
  return out;
}

}  // namespace

int GuardedMain(const std::string& prefix, const std::function<int()>& body) {
  HoldStandardDescriptors();
  // A reader that went away (a pipe, a FIFO written in place) is a write error with a message
  // and status 1, not a silent death by SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  // Off a terminal, output is written in large pieces, mostly at the flush below, whose errno
  // then says why it failed.
  if (::isatty(1) == 0) std::setvbuf(stdout, nullptr, _IOFBF, 1 << 20);
  int status = 0;
  bool failed = true;
  try {
    status = body();
    failed = false;
  } catch (const QuietExit& q) {
    status = q.status;  // another rank failed and said why
    failed = false;
  } catch (const UsageError& e) {
    std::cerr << prefix << ": error: " << OneLine(e.what()) << "\n";
    status = 2;
  } catch (const std::bad_alloc&) {
    std::cerr << prefix << ": error: out of memory\n";
    status = 1;
  } catch (const std::exception& e) {
    std::cerr << prefix << ": error: " << OneLine(e.what()) << "\n";
    status = 1;
  }
  // An error this rank met alone, after the ranks agreed to run, ends the whole job: the other
  // ranks would wait for it for ever.
  Ranks* ranks = Ranks::IfLaunched();
  if (failed && ranks && ranks->size() > 1 && !ranks->agreed_failure()) {
    std::cout.flush();
    std::fflush(stdout);
    ranks->Abort(status);
  }
  std::cout.flush();
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;
  int why = errno;
  if (!flushed || std::ferror(stdout) || !std::cout.good()) {
    // A write that failed earlier left no errno; an empty write still names a closed stream.
    if (why == 0 && ::write(1, "", 0) < 0) why = errno;
    std::cerr << prefix
              << ": error: standard output: " << (why != 0 ? std::strerror(why) : "write error")
              << "\n";
    return status == 0 ? 1 : status;
  }
  return status;
}

Args::Args(const std::vector<std::string>& words, const std::vector<FlagSpec>& specs) {
  std::map<std::string, int> arity{{"help", 0}};
  std::map<std::string, bool> repeatable;
  for (const FlagSpec& s : specs) {
    arity[s.name] = s.values;
    repeatable[s.name] = s.repeatable;
  }
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& w = words[i];
    if (w.size() < 3 || w.compare(0, 2, "--") != 0) {
      throw UsageError("unexpected argument '" + w + "' (see --help)");
    }
    std::string name = w.substr(2);
    auto it = arity.find(name);
    if (it == arity.end()) throw UsageError("unknown option '" + w + "' (see --help)");
    if (values_.count(name) && !repeatable[name]) {
      throw UsageError("option '" + w + "' given twice");
    }
    std::vector<std::string>& vals = values_[name];
    for (int k = 0; k < it->second; ++k) {
      if (i + 1 >= words.size() || (words[i + 1].compare(0, 2, "--") == 0 &&
                                    words[i + 1].size() > 2 && !std::isdigit(words[i + 1][2]))) {
        throw UsageError("option '" + w + "' needs " + std::to_string(it->second) +
                         (it->second == 1 ? " value" : " values"));
      }
      if (words[i + 1].empty()) throw UsageError("option '" + w + "' needs a value, found ''");
      vals.push_back(words[++i]);
    }
  }
}

std::string Args::get(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() || it->second.empty() ? fallback : it->second.front();
}

const std::vector<std::string>& Args::all(const std::string& name) const {
  static const std::vector<std::string> kNone;
  auto it = values_.find(name);
  return it == values_.end() ? kNone : it->second;
}

void Args::require(const std::string& name) const {
  if (!has(name)) throw UsageError("missing option --" + name + " (see --help)");
}

long Args::integer(const std::string& flag, const std::string& text, long lo, long hi) const {
  try {
    return static_cast<long>(ToInteger(text, lo, hi, "an integer"));
  } catch (const InputError& e) {
    throw UsageError("--" + flag + ": " + e.what());
  }
}

double Args::real(const std::string& flag, const std::string& text, double lo, double hi) const {
  try {
    return ToReal(text, lo, hi, "a number");
  } catch (const InputError& e) {
    throw UsageError("--" + flag + ": " + e.what());
  }
}

std::uint64_t Args::seed(const std::string& flag, const std::string& text) const {
  try {
    return ToUnsigned(text, "an integer");
  } catch (const InputError& e) {
    throw UsageError("--" + flag + ": " + e.what());
  }
}

std::string Args::choice(const std::string& flag, const std::string& text,
                         const std::vector<std::string>& options) const {
  std::string list;
  for (const std::string& o : options) {
    if (o == text) return text;
    list += (list.empty() ? "" : "|") + o;
  }
  throw UsageError("--" + flag + ": expected " + list + ", found '" + text + "'");
}

std::vector<std::string> WorldFlags(const Args& args, bool list_folder) {
  if (args.has("world") && args.has("worlds")) {
    throw UsageError("--world and --worlds cannot be combined (see --help)");
  }
  std::vector<std::string> worlds = args.all("world");
  if (args.has("worlds") && list_folder) {
    const std::string dir = args.get("worlds", "");
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
      throw UsageError("--worlds: '" + dir + "' is not a folder");
    }
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      if (entry.path().extension() == ".world") worlds.push_back(entry.path().string());
    }
    if (ec) throw UsageError("--worlds: cannot list '" + dir + "': " + ec.message());
    std::sort(worlds.begin(), worlds.end());
    if (worlds.empty()) throw UsageError("--worlds: no *.world file in '" + dir + "'");
  }
  // The same file twice, by any name: the same path after resolving links, or the same
  // device and inode (a hard link).
  std::set<std::string> seen;
  for (std::size_t i = 0; i < worlds.size(); ++i) {
    const std::string& w = worlds[i];
    std::error_code ec;
    const std::filesystem::path canon = std::filesystem::weakly_canonical(w, ec);
    const std::string key = ec ? w : canon.string();
    bool twice = !seen.insert(key).second;
    for (std::size_t j = 0; j < i && !twice; ++j) twice = SameFile(worlds[j], w);
    if (twice) throw UsageError("--world: '" + ShownPath(w) + "' is given twice");
  }
  return worlds;
}

bool HoldsRun(const std::string& dir) {
  std::error_code ec;
  for (const char* f : {"params.txt", "checkpoint", "sweep.txt"}) {
    if (std::filesystem::exists(std::filesystem::symlink_status(dir + "/" + f, ec))) return true;
  }
  return false;
}

std::unique_ptr<DirLock> LockRunFolder(const std::string& dir, bool resume) {
  if (resume) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
      throw UsageError("--resume: '" + ShownPath(dir) + "' is not a folder");
    }
    return std::make_unique<DirLock>(dir);
  }
  if (dir.empty()) return nullptr;
  CheckOutputDir(dir);
  std::error_code ec;
  return std::filesystem::is_directory(dir, ec) ? std::make_unique<DirLock>(dir) : nullptr;
}

void CheckNoRunIn(const std::string& dir, bool resume) {
  if (!resume && !dir.empty() && HoldsRun(dir)) {
    throw UsageError(ShownPath(dir) + " already holds a run (use --resume " + ShownPath(dir) +
                     " to continue it, or another --out)");
  }
}

void CheckCommandLineParams(const EvolutionParams& p) {
  try {
    CheckParams(p);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

EvolutionParams ReplayParams(const std::string& params_file, const Args& args) {
  EvolutionParams p;
  if (!params_file.empty()) p = ParseParams(ReadTextFile(params_file), params_file);
  ApplyParamFlags(args, true, &p);
  CheckCommandLineParams(p);
  return p;
}

Genome ReadModule(const std::string& path, bool controller, bool force_io) {
  Genome g = ReadGenomeFile(path);
  if (!controller) return g;
  if (g.size != kControllerSize) {
    throw InputError(path + ": the controller is " + kControllerSize.str() + ", this genome is " +
                     g.size.str());
  }
  return force_io ? ForceIoNeurons(g) : g;
}

void ApplyParamFlags(const Args& args, bool replay, EvolutionParams* p) {
  for (const ParamOption& o : ParamOptions()) {
    if ((replay && !o.replay) || !args.has(o.name)) continue;
    try {
      if (o.repeatable) {
        o.clear(*p);
        for (const std::string& v : args.all(o.name)) o.parse(*p, v);
      } else {
        o.parse(*p, o.value.empty() ? "on" : args.get(o.name, ""));
      }
    } catch (const InputError& e) {
      throw UsageError("--" + o.name + ": " + e.what());
    }
  }
}

std::string HelpLine(const std::string& flag, const std::string& help) {
  // The help from column 21, its words wrapped before column 89.
  constexpr std::size_t kIndent = 21, kWidth = 88;
  std::string out = "  " + flag;
  out += out.size() < kIndent ? std::string(kIndent - out.size(), ' ')
                              : "\n" + std::string(kIndent, ' ');
  std::size_t column = kIndent;
  std::size_t at = 0;
  bool first = true;
  while (at < help.size()) {
    std::size_t end = help.find(' ', at);
    if (end == std::string::npos) end = help.size();
    const std::string word = help.substr(at, end - at);
    at = end + 1;
    if (word.empty()) continue;
    if (!first && column + 1 + word.size() > kWidth) {
      out += "\n" + std::string(kIndent, ' ');
      column = kIndent;
      first = true;
    }
    out += (first ? "" : " ") + word;
    column += (first ? 0 : 1) + word.size();
    first = false;
  }
  return out + "\n";
}

}  // namespace codi
