// The codi program as a user runs it: exit codes, one-line errors, no partial output files.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace {

struct Result {
  int status;
  std::string out;
  std::string err;
};

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string TempDir() {
  static const std::string dir = [] {
    char tmpl[] = "/tmp/codi-cli-XXXXXX";
    const char* d = mkdtemp(tmpl);
    return std::string(d ? d : "/tmp");
  }();
  return dir;
}

Result RunCodi(const std::string& args) {
  const std::string out = TempDir() + "/stdout", err = TempDir() + "/stderr";
  const std::string cmd = std::string(CODI_BIN) + " " + args + " >" + out + " 2>" + err;
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, Slurp(out), Slurp(err)};
}

void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

bool Exists(const std::string& path) { return std::ifstream(path).good(); }

const std::string kExample = std::string(CODI_SOURCE_DIR) + "/examples/seed7-5x5x5.genome";
const std::string kExampleInject = std::string(CODI_SOURCE_DIR) + "/examples/seed7-5x5x5.inject";

void ExpectOneLineError(const Result& r, const std::string& words) {
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}

TEST(Cli, EveryCommandHasHelp) {
  for (const char* cmd : {"--help", "run --help", "random-genome --help"}) {
    Result r = RunCodi(cmd);
    EXPECT_EQ(r.status, 0) << cmd;
    EXPECT_NE(r.out.find("usage: codi"), std::string::npos) << cmd;
  }
}

TEST(Cli, RunWritesTheSameDumpWithEveryEngine) {
  const std::string a = TempDir() + "/a.state", b = TempDir() + "/b.state",
                    c = TempDir() + "/c.state";
  const std::string inject = " --inject " + kExampleInject;
  Result ra = RunCodi("run --genome " + kExample + inject + " --signal 40 --dump " + a);
  Result rb =
      RunCodi("run --genome " + kExample + inject + " --engine verilator --signal 40 --dump " + b);
  Result rc =
      RunCodi("run --genome " + kExample + inject + " --engine packed --signal 40 --dump " + c);
  ASSERT_EQ(ra.status, 0) << ra.err;
  ASSERT_EQ(rb.status, 0) << rb.err;
  ASSERT_EQ(rc.status, 0) << rc.err;
  EXPECT_EQ(Slurp(a), Slurp(b));
  EXPECT_EQ(Slurp(a), Slurp(c));
  EXPECT_EQ(Slurp(a).rfind("codi-state 1\nsize 5 5 5\n", 0), 0u);
  EXPECT_NE(ra.err.find("growth"), std::string::npos);
  EXPECT_NE(ra.err.find("neuron"), std::string::npos);
}

TEST(Cli, VcdIsWrittenForTheVerilatorEngine) {
  const std::string vcd = TempDir() + "/run.vcd";
  Result r = RunCodi("run --genome " + kExample + " --engine verilator --signal 3 --dump " +
                     TempDir() + "/v.state --vcd " + vcd);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = Slurp(vcd);
  EXPECT_NE(text.find("$enddefinitions"), std::string::npos);
  EXPECT_NE(text.find("rd_word_o"), std::string::npos);
  ExpectOneLineError(RunCodi("run --genome " + kExample + " --vcd " + vcd), "--vcd needs");
}

TEST(Cli, RandomGenomeIsDeterministic) {
  Result a = RunCodi("random-genome --size 7 3 5 --seed 42");
  Result b = RunCodi("random-genome --size 7 3 5 --seed 42");
  Result c = RunCodi("random-genome --size 7 3 5 --seed 43");
  ASSERT_EQ(a.status, 0);
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, c.out);
}

TEST(Cli, BadCommandLinesFailCleanly) {
  ExpectOneLineError(RunCodi("frobnicate"), "unknown command");
  ExpectOneLineError(RunCodi("run"), "missing option --genome");
  ExpectOneLineError(RunCodi("run --genome " + kExample + " --bogus 1"),
                     "unknown option '--bogus'");
  ExpectOneLineError(RunCodi("run --genome " + kExample + " --threshold 7"), "--threshold");
  ExpectOneLineError(RunCodi("run --genome " + kExample + " --threshold"), "needs 1 value");
  ExpectOneLineError(RunCodi("run --genome " + kExample + " --engine fast"), "--engine");
  ExpectOneLineError(RunCodi("run --genome " + kExample + " --dendrite and"), "--dendrite");
  ExpectOneLineError(RunCodi("run --genome " + kExample + " --grow soon"), "--grow");
  ExpectOneLineError(RunCodi("run --genome " + kExample + " --signal -3"), "--signal");
  ExpectOneLineError(RunCodi("random-genome --size 0 1 1 --seed 1"), "--size");
  ExpectOneLineError(RunCodi("random-genome --size 2 2 2 --seed x"), "--seed");
  ExpectOneLineError(RunCodi("random-genome --size 2 2 2 --seed 1 --neuron-density 2"),
                     "--neuron-density");
}

TEST(Cli, BadFilesFailWithFileAndLineAndLeaveNoOutput) {
  const std::string dir = TempDir();
  const std::string out = dir + "/never.state";
  Write(dir + "/bad.genome", "codi-genome 1\nsize 2 1 1\n00 zz\n");
  Result r = RunCodi("run --genome " + dir + "/bad.genome --dump " + out);
  ExpectOneLineError(r, dir + "/bad.genome:3:");
  EXPECT_FALSE(Exists(out));
  ExpectOneLineError(RunCodi("run --genome " + dir + "/missing.genome --dump " + out),
                     "cannot open");
  Write(dir + "/other.inject", "codi-inject 1\nsize 2 2 2\n0 1\n");
  ExpectOneLineError(
      RunCodi("run --genome " + kExample + " --inject " + dir + "/other.inject --dump " + out),
      "does not match the genome's size 5x5x5");
  Write(dir + "/bad.inject", "codi-inject 1\nsize 5 5 5\n0 125\n");
  ExpectOneLineError(RunCodi("run --genome " + kExample + " --inject " + dir + "/bad.inject"),
                     "bad.inject:3:");
  Write(dir + "/six.genome", "codi-genome 1\nsize 6 1 1\n00 00 00 00 00 00\n");
  ExpectOneLineError(
      RunCodi("run --genome " + dir + "/six.genome --engine verilator --dump " + out),
      "no model of size 6x1x1");
  EXPECT_FALSE(Exists(out));
}

TEST(Cli, InjectScheduleDrivesTheRun) {
  const std::string dir = TempDir();
  Write(dir + "/g.genome", "codi-genome 1\nsize 3 1 1\n40 00 00\n");  // neuron, axis x
  Write(dir + "/i.inject", "codi-inject 1\nsize 3 1 1\n0 0\n");
  Result quiet = RunCodi("run --genome " + dir + "/g.genome --signal 2");
  Result fired =
      RunCodi("run --genome " + dir + "/g.genome --signal 2 --inject " + dir + "/i.inject");
  ASSERT_EQ(fired.status, 0) << fired.err;
  // the neuron grows one axon, (1,0,0) with its parent at -x; the spike injected at step 0
  // is in the neuron after step 0 and in the axon after step 1
  EXPECT_EQ(quiet.out, "codi-state 1\nsize 3 1 1\n001 006 000\n");
  EXPECT_EQ(fired.out, "codi-state 1\nsize 3 1 1\n001 026 000\n");
  Result one =
      RunCodi("run --genome " + dir + "/g.genome --signal 1 --inject " + dir + "/i.inject");
  EXPECT_EQ(one.out, "codi-state 1\nsize 3 1 1\n021 006 000\n");
}

}  // namespace
