// cli_support.h: the tests of the codi program: running it, its files and its one-line errors.
#ifndef CODI_TESTS_CLI_SUPPORT_H_
#define CODI_TESTS_CLI_SUPPORT_H_

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/run_program.h"

namespace codi::test_support {

inline Result RunCodi(const std::string& args) { return RunProgram(CODI_BIN, args); }

inline void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

inline bool Exists(const std::string& path) { return std::ifstream(path).good(); }

inline const std::string kExample = std::string(CODI_SOURCE_DIR) + "/examples/seed7-5x5x5.genome";
inline const std::string kExampleInject =
    std::string(CODI_SOURCE_DIR) + "/examples/seed7-5x5x5.inject";
inline const std::string kWorld = std::string(CODI_SOURCE_DIR) + "/worlds/default.world";

// A failure: a non-zero status, nothing on standard output, one line on standard error that
// holds words.
inline void ExpectOneLineError(const Result& r, const std::string& words) {
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}

inline std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// log.csv without the timing columns.
inline std::string LogResults(const std::string& csv) {
  std::string out;
  for (const std::string& line : Lines(csv)) {
    std::size_t cut = 0;
    for (int commas = 0; commas < 5 && cut != std::string::npos; ++commas) {
      cut = line.find(',', cut + 1);
    }
    out += line.substr(0, cut) + "\n";
  }
  return out;
}

}  // namespace codi::test_support

#endif  // CODI_TESTS_CLI_SUPPORT_H_
