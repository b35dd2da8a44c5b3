// codi-sc, the episode on the SystemC platform, against codi replay on the Verilator engine:
// the same steps.csv (pose, inputs, every neuron's counter, outputs and wheels per sample),
// the same fitness and end, for several genomes, with noise on and off.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/run_program.h"

namespace {

using codi::test_support::Result;
using codi::test_support::RunProgram;
using codi::test_support::Slurp;
using codi::test_support::TempDir;

// "trial T: fitness F, episode ended by E after N samples" from either program's output.
std::string Outcome(const std::string& out) {
  return out.substr(0, std::min(out.find(';'), out.find('\n')));
}

void ExpectSameEpisode(const std::string& genome, const std::string& options) {
  const std::string a = TempDir() + "/replay", b = TempDir() + "/sc";
  const Result replay = RunProgram(
      CODI_BIN, "replay --genome " + genome + " --engine verilator " + options + " --out " + a);
  ASSERT_EQ(replay.status, 0) << replay.err;
  const Result sc = RunProgram(CODI_SC_BIN, "--genome " + genome + " " + options + " --out " + b);
  ASSERT_EQ(sc.status, 0) << sc.err;
  EXPECT_EQ(Outcome(sc.out), Outcome(replay.out)) << options;
  const std::string steps = Slurp(a + "/steps.csv");
  EXPECT_GT(steps.size(), 1000u);
  EXPECT_EQ(Slurp(b + "/steps.csv"), steps) << genome << " " << options;
  EXPECT_NE(sc.out.find("platform: "), std::string::npos) << sc.out;
  EXPECT_EQ(sc.err, "");
}

const std::string kController = std::string(CODI_SOURCE_DIR) + "/examples/controller-seed1.genome";

TEST(PlatformEpisode, TheEvolvedControllerDrivesAsInReplay) {
  ExpectSameEpisode(kController, "--max-samples 400");
  ExpectSameEpisode(kController, "--max-samples 400 --noise on --seed 5");
  // Without steps.csv the host reads only the outputs: the same episode, fewer bus reads.
  const Result full = RunProgram(
      CODI_SC_BIN, "--genome " + kController + " --max-samples 400 --out " + TempDir() + "/f");
  const Result lean =
      RunProgram(CODI_SC_BIN, "--genome " + kController + " --max-samples 400 --no-steps");
  ASSERT_EQ(lean.status, 0) << lean.err;
  EXPECT_EQ(Outcome(lean.out), Outcome(full.out));
  EXPECT_NE(Outcome(lean.out).find("fitness 0."), std::string::npos) << lean.out;
  EXPECT_EQ(lean.out.find("steps.csv"), std::string::npos);
}

TEST(PlatformEpisode, RandomGenomesAndOtherRulesDriveAsInReplay) {
  for (int seed : {3, 11}) {
    const std::string g = TempDir() + "/g" + std::to_string(seed) + ".genome";
    ASSERT_EQ(RunProgram(CODI_BIN, "random-genome --size 5 5 5 --seed " + std::to_string(seed) +
                                       " --neuron-density 0.3 --out " + g)
                  .status,
              0);
    ExpectSameEpisode(g, "--max-samples 300 --noise on --seed 2 --settle 3 --threshold 1");
    ExpectSameEpisode(g, "--max-samples 300 --dendrite or --input-coding binary");
    ExpectSameEpisode(g, "--max-samples 600 --noise on --seed 4 --stall 40");
  }
}

TEST(PlatformEpisode, BadCommandLinesGetOneLineErrors) {
  for (const char* args :
       {"", "--genome", "--genome x.genome --engine packed", "--genome x.genome --bogus 1",
        "--genome x.genome --settle 0", "--genome /nonexistent.genome"}) {
    const Result r = RunProgram(CODI_SC_BIN, args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_EQ(r.out, "") << args;
    EXPECT_EQ(r.err.find("codi-sc: error: "), 0u) << args << ": " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  }
  // A FIFO genome is refused at once; a write that fails says why, and leaves no steps.csv.
  const std::string dir = TempDir() + "/sc-files";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir + "/out");
  ASSERT_EQ(::mkfifo((dir + "/fifo").c_str(), 0644), 0);
  const Result fifo =
      RunProgram("timeout 60 " + std::string(CODI_SC_BIN), "--genome " + dir + "/fifo");
  EXPECT_EQ(fifo.status, 1);
  EXPECT_NE(fifo.err.find("is a FIFO, not a regular file"), std::string::npos) << fifo.err;
  std::filesystem::create_symlink("/dev/full", dir + "/out/steps.csv");
  const Result full = RunProgram(
      CODI_SC_BIN, "--genome " + kController + " --max-samples 100 --out " + dir + "/out");
  EXPECT_EQ(full.status, 1);
  EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
  const Result help = RunProgram(CODI_SC_BIN, "--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_EQ(help.out.find("usage: codi-sc"), 0u);
  EXPECT_EQ(help.out.find("--engine"), std::string::npos);
}

}  // namespace
