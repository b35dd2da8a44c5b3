// mpi_test.cc: codi's commands spread over MPI ranks (mpirun -np 1, 2 and 3 on this machine, the
// ranks oversubscribing its cores): the same files and tables as one process, a bad command
// line or file failing once with the one process's message and status, a rank killed mid-run,
// and its run resumed on other numbers of ranks to the uninterrupted run's results.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "common/files.h"
#include "tests/cli_support.h"

namespace {

using namespace codi::test_support;  // NOLINT: the tests' own helpers

// mpirun of codi on n ranks; -q keeps mpirun's own notices of a failed rank off standard error.
std::string Mpirun(int n) {
  return std::string(CODI_MPIRUN) + " -q --oversubscribe -np " + std::to_string(n) + " " + CODI_BIN;
}

// The environment mpirun needs here: OpenMPI refuses to start as root without the first two
// (CI runs as root). Under the sanitizers, OpenMPI's own allocations that outlive
// MPI_Finalize are suppressed (tests/lsan-mpi.supp), which takes whole stacks (its libraries
// keep no frame pointers) and its components kept loaded (so that their frames have names).
void MpiEnvironment() {
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
#ifdef CODI_SANITIZED
  const char* asan = std::getenv("ASAN_OPTIONS");
  setenv("ASAN_OPTIONS", (std::string(asan ? asan : "") + ":fast_unwind_on_malloc=0").c_str(), 1);
  setenv("LSAN_OPTIONS",
         "print_suppressions=0:suppressions=" CODI_SOURCE_DIR "/tests/lsan-mpi.supp", 1);
  setenv("OMPI_MCA_mca_base_component_disable_dlclose", "1", 1);
#endif
}

Result RunRanks(int n, const std::string& args) {
  MpiEnvironment();
  return RunProgram(Mpirun(n), args);
}

// log.csv without its two timing columns (elapsed_s, evaluations_per_s).
std::string WithoutTiming(const std::string& csv) {
  std::string out;
  for (const std::string& line : Lines(csv)) {
    std::vector<std::string> cells;
    std::size_t from = 0;
    for (std::size_t comma; (comma = line.find(',', from)) != std::string::npos; from = comma + 1) {
      cells.push_back(line.substr(from, comma - from));
    }
    cells.push_back(line.substr(from));
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (k != 5 && k != 6) out += cells[k] + (k + 1 < cells.size() ? "," : "");
    }
    out += "\n";
  }
  return out;
}

nlohmann::json JsonWithoutTiming(const std::string& text) {
  nlohmann::json log = nlohmann::json::parse(text);
  for (nlohmann::json& g : log) {
    g.erase("elapsed_s");
    g.erase("evaluations_per_s");
  }
  return log;
}

// A checkpoint from its genomes on (its log lines hold the timing).
std::string CheckpointGenomes(const std::string& dir) {
  const std::string text = Slurp(dir + "/checkpoint");
  return text.substr(std::min(text.find("\ngenome "), text.size()));
}

// Expects dir's run to be the run in want, bit for bit but for the time it took.
void ExpectSameRun(const std::string& dir, const std::string& want) {
  EXPECT_EQ(WithoutTiming(Slurp(dir + "/log.csv")), WithoutTiming(Slurp(want + "/log.csv")));
  EXPECT_EQ(JsonWithoutTiming(Slurp(dir + "/log.json")),
            JsonWithoutTiming(Slurp(want + "/log.json")));
  EXPECT_EQ(Slurp(dir + "/best.genome"), Slurp(want + "/best.genome"));
  EXPECT_EQ(CheckpointGenomes(dir), CheckpointGenomes(want));
  EXPECT_NE(CheckpointGenomes(dir), "");
}

const std::string kWorlds = std::string(CODI_SOURCE_DIR) + "/worlds";

// Noise, two world files and two random arenas redrawn every two generations, a validation
// set, and more lanes (2 x 4 x 13 + 2 x 3 = 110) than divide evenly by 2 or 3.
const std::string kRun = "--world " + kWorlds + "/default.world --world " + kWorlds +
                         "/narrow.world --random-worlds 2 --random-every 2 "
                         "--validation-worlds 1 --population 13 --generations 5 --max-samples "
                         "800 --noise on --seed 9 --threads 1 --keep-going";

TEST(Mpi, EvolveGivesTheOneProcessRunOnAnyNumberOfRanks) {
  const std::string one = TempDir() + "/evolve-plain";
  Result plain = RunCodi("evolve " + kRun + " --out " + one);
  ASSERT_EQ(plain.status, 0) << plain.err;
  for (int n : {1, 2, 3}) {
    const std::string dir = TempDir() + "/evolve-" + std::to_string(n);
    Result r = RunRanks(n, "evolve " + kRun + " --out " + dir);
    ASSERT_EQ(r.status, 0) << r.err;
    ExpectSameRun(dir, one);
    // Progress and the last line once, from rank 0.
    EXPECT_EQ(r.out,
              plain.out.substr(0, plain.out.find(" after")) + r.out.substr(r.out.find(" after")))
        << r.out;
    EXPECT_EQ(Lines(r.err).size(), Lines(plain.err).size() + (n > 1 ? 1 : 0)) << r.err;
    if (n > 1) {
      EXPECT_NE(r.err.find(std::to_string(n) + " ranks,"), std::string::npos) << r.err;
    }
  }
}

// The islands are the model's, not the machine's: 3 islands give one run on any ranks.
TEST(Mpi, IslandsGiveTheSameRunOnAnyNumberOfRanks) {
  const std::string run =
      "--islands 3 --migrate-every 2 --migrants 2 --population 9 "
      "--generations 5 --max-samples 600 --noise on --validation-worlds 1 "
      "--seed 3 --threads 1 --keep-going --out ";
  const std::string one = TempDir() + "/islands-plain";
  Result plain = RunCodi("evolve " + run + one);
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_NE(Slurp(one + "/params.txt").find("islands 3\n"), std::string::npos);
  for (int n : {2, 3}) {
    const std::string dir = TempDir() + "/islands-" + std::to_string(n);
    Result r = RunRanks(n, "evolve " + run + dir);
    ASSERT_EQ(r.status, 0) << r.err;
    ExpectSameRun(dir, one);
  }
}

TEST(Mpi, SweepEvaluateAndLesionsGiveTheOneProcessTables) {
  const std::string sweep =
      "sweep --seeds 4-6 --population 12 --generations 3 --max-samples 600 --noise on "
      "--random-worlds 1 --threads 1";
  Result plain = RunCodi(sweep + " --out " + TempDir() + "/sweep-plain");
  ASSERT_EQ(plain.status, 0) << plain.err;
  const std::string genome = std::string(CODI_SOURCE_DIR) + "/examples/controller-seed1.genome";
  const std::string evaluate =
      "evaluate --genome " + genome + " --worlds " + kWorlds + " --trials 2 --noise on";
  Result plain_eval = RunCodi(evaluate);
  ASSERT_EQ(plain_eval.status, 0) << plain_eval.err;
  const std::string lesion = "analyze --genome " + genome +
                             " --robot --lesion --max-samples 4000 --world " + kWorlds +
                             "/default.world --out ";
  Result plain_lesion = RunCodi(lesion + TempDir() + "/lesion-plain");
  ASSERT_EQ(plain_lesion.status, 0) << plain_lesion.err;
  auto table = [](const std::string& out) { return out.substr(0, out.rfind(';')); };
  for (int n : {2, 3}) {
    const std::string dir = TempDir() + "/sweep-" + std::to_string(n);
    Result r = RunRanks(n, sweep + " --out " + dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(table(r.out), table(plain.out));
    EXPECT_EQ(Slurp(dir + "/sweep.csv"), Slurp(TempDir() + "/sweep-plain/sweep.csv"));
    for (int seed = 4; seed <= 6; ++seed) {
      const std::string g = "/seed" + std::to_string(seed) + ".genome";
      EXPECT_EQ(Slurp(dir + g), Slurp(TempDir() + "/sweep-plain" + g));
    }
    Result e = RunRanks(n, evaluate);
    ASSERT_EQ(e.status, 0) << e.err;
    EXPECT_EQ(e.out, plain_eval.out);
    const std::string ldir = TempDir() + "/lesion-" + std::to_string(n);
    Result l = RunRanks(n, lesion + ldir);
    ASSERT_EQ(l.status, 0) << l.err;
    EXPECT_EQ(Slurp(ldir + "/lesions.csv"), Slurp(TempDir() + "/lesion-plain/lesions.csv"));
    EXPECT_EQ(Lines(Slurp(ldir + "/lesions.csv")).size(),
              Lines(Slurp(TempDir() + "/lesion-plain/lesions.csv")).size());
  }
}

// Bad input fails on every rank alike: one line, from one rank, and the status one process
// gives; an error only rank 0 meets (the run's folder locked, an output folder it cannot make)
// too, without a hang.
TEST(Mpi, BadInputFailsOnceWithTheOneProcessStatus) {
  const std::string run = TempDir() + "/locked";
  ASSERT_EQ(RunCodi("evolve --population 4 --generations 1 --max-samples 50 --out " + run).status,
            0);
  const std::vector<std::string> cases = {
      "evolve --population 1",
      "evolve --world /nonexistent.world",
      "evolve --out /proc/codi-cannot-be-made",
      "sweep --seeds 3-1",
      "evaluate --genome /nonexistent.genome --world " + kWorlds + "/default.world",
      "analyze --genome " + kWorlds + "/default.world --robot --lesion",
      "frobnicate",
      "replay --genome " + std::string(CODI_SOURCE_DIR) + "/examples/controller-seed1.genome",
  };
  for (const std::string& c : cases) {
    Result plain = RunCodi(c);
    Result r = RunRanks(3, c);
    EXPECT_NE(r.status, 0) << c;
    if (c.rfind("replay", 0) == 0) {
      EXPECT_EQ(r.status, 2);  // one rank only: refused under mpirun
      EXPECT_NE(r.err.find("runs on one rank"), std::string::npos) << r.err;
    } else {
      EXPECT_EQ(r.status, plain.status) << c;
      EXPECT_EQ(r.err, plain.err) << c;
    }
    EXPECT_EQ(r.out, "") << c;
    EXPECT_EQ(Lines(r.err).size(), 1u) << c << ": " << r.err;
  }
  codi::DirLock held(run);
  Result plain = RunCodi("evolve --resume " + run + " --generations 2");
  Result r = RunRanks(3, "evolve --resume " + run + " --generations 2");
  EXPECT_EQ(r.status, plain.status);
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(r.err, plain.err);
  EXPECT_EQ(Lines(r.err).size(), 1u) << r.err;
}

// The pid of the rank-r process of a codi run writing to dir, or -1.
pid_t RankPid(int r, const std::string& dir) {
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string cmd = Slurp(e.path().string() + "/cmdline");
    if (cmd.find("evolve") == std::string::npos || cmd.find(dir) == std::string::npos ||
        cmd.find("mpirun") != std::string::npos) {
      continue;
    }
    std::string env = Slurp(e.path().string() + "/environ");
    const std::string want = "OMPI_COMM_WORLD_RANK=" + std::to_string(r);
    for (std::size_t at = 0; at < env.size(); at = env.find('\0', at) + 1) {
      if (env.compare(at, want.size() + 1, want + '\0') == 0) return std::stoi(name);
      if (env.find('\0', at) == std::string::npos) break;
    }
  }
  return -1;
}

// A SIGKILL of rank 1 ends the 3-rank job (mpirun's abort) with every file whole; the run then
// resumes on 2 ranks, and on one process without mpirun, to the results of a run never stopped.
TEST(Mpi, AKilledRankEndsTheJobAndTheRunResumesOnOtherRanks) {
  const std::string opts = "--world " + kWorlds +
                           "/default.world --population 400 --max-samples 80 --settle 1 --seed 6 "
                           "--noise on --threads 1 --keep-going";
  const std::string dir = TempDir() + "/killed", straight = TempDir() + "/unkilled";
  ASSERT_EQ(RunCodi("evolve " + opts + " --generations 24 --out " + straight).status, 0);
  MpiEnvironment();
  const pid_t job = fork();
  ASSERT_GE(job, 0);
  if (job == 0) {
    const std::string cmd =
        Mpirun(3) + " evolve " + opts + " --generations 12 --out " + dir + " >/dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Once a few generations are logged, rank 1 is killed.
  pid_t victim = -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    if (Lines(Slurp(dir + "/log.csv")).size() >= 3) victim = RankPid(1, dir);
    if (victim > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_GT(victim, 0) << "rank 1 not found";
  ASSERT_EQ(kill(victim, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(job, &status, 0), job);
  EXPECT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the job went on";
  const std::size_t logged = Lines(Slurp(dir + "/log.csv")).size();
  EXPECT_LT(logged, 13u) << "the kill came after the run's end";
  std::cerr << "rank 1 killed after " << logged - 1 << " generations logged\n";
  Result two = RunRanks(2, "evolve --resume " + dir + " --generations 18");
  ASSERT_EQ(two.status, 0) << two.err;
  Result one = RunCodi("evolve --resume " + dir + " --generations 24");
  ASSERT_EQ(one.status, 0) << one.err;
  ExpectSameRun(dir, straight);
}

}  // namespace
