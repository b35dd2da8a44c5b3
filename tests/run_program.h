// run_program.h: running a program of the project as a user would, for the tests of codi and
// codi-sc: its exit status and what it wrote on each stream.
#ifndef CODI_TESTS_RUN_PROGRAM_H_
#define CODI_TESTS_RUN_PROGRAM_H_

#include <stdlib.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace codi::test_support {

struct Result {
  int status;  // exit status; -1 when killed by a signal
  std::string out;
  std::string err;
};

inline std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One temporary folder per test program.
inline std::string TempDir() {
  static const std::string dir = [] {
    char tmpl[] = "/tmp/codi-test-XXXXXX";
    const char* d = mkdtemp(tmpl);
    return std::string(d ? d : "/tmp");
  }();
  return dir;
}

// Runs "bin args" through the shell, standard output and error kept in TempDir().
inline Result RunProgram(const std::string& bin, const std::string& args) {
  const std::string out = TempDir() + "/stdout", err = TempDir() + "/stderr";
  const std::string cmd = bin + " " + args + " >" + out + " 2>" + err;
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, Slurp(out), Slurp(err)};
}

}  // namespace codi::test_support

#endif  // CODI_TESTS_RUN_PROGRAM_H_
