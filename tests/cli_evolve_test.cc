// The codi program's evolution commands as a user runs them: evolve, sweep, replay, evaluate
// and analyze, their runs resumed and their files, exit codes and one-line errors.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "tests/cli_support.h"

namespace {

using namespace codi::test_support;  // NOLINT: the tests' own helpers

}  // namespace

namespace {

TEST(Cli, EvolveWritesItsRunResumesAndReplays) {
  const std::string dir = TempDir() + "/ev", straight = TempDir() + "/ev-straight";
  const std::string common =
      "evolve --world " + kWorld + " --population 8 --max-samples 300 --density 0.1 --seed 5";
  Result r = RunCodi(common + " --generations 2 --out " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("best fitness"), std::string::npos) << r.out;
  for (const char* f : {"params.txt", "log.csv", "log.json", "best.genome", "checkpoint"}) {
    EXPECT_TRUE(Exists(dir + "/" + f)) << f;
  }
  EXPECT_EQ(Lines(Slurp(dir + "/log.csv")).size(), 3u);
  EXPECT_EQ(Slurp(dir + "/best.genome").rfind("codi-genome 1\nsize 5 5 5\n", 0), 0u);
  // log.json read back: a generation a row of log.csv, with the same numbers.
  const nlohmann::json log = nlohmann::json::parse(Slurp(dir + "/log.json"));
  const std::vector<std::string> csv = Lines(Slurp(dir + "/log.csv"));
  ASSERT_EQ(log.size(), csv.size() - 1);
  for (std::size_t g = 0; g < log.size(); ++g) {
    std::vector<double> v;
    std::istringstream in(csv[g + 1]);
    for (std::string f; std::getline(in, f, ',');) v.push_back(std::stod(f));
    EXPECT_EQ(log[g]["generation"], static_cast<int>(g));
    EXPECT_DOUBLE_EQ(log[g]["best"].get<double>(), v[1]);
    EXPECT_DOUBLE_EQ(log[g]["mean"].get<double>(), v[2]);
    EXPECT_DOUBLE_EQ(log[g]["best_so_far"].get<double>(), v[4]);
  }
  // The same --out again would overwrite the run: refused.
  Result again = RunCodi(common + " --generations 2 --out " + dir);
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("already holds a run"), std::string::npos) << again.err;
  // Resume to 4 generations = 4 generations straight.
  Result resumed = RunCodi("evolve --resume " + dir + " --generations 4");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  Result full = RunCodi(common + " --generations 4 --out " + straight);
  ASSERT_EQ(full.status, 0) << full.err;
  EXPECT_EQ(LogResults(Slurp(dir + "/log.csv")), LogResults(Slurp(straight + "/log.csv")));
  EXPECT_EQ(Slurp(dir + "/best.genome"), Slurp(straight + "/best.genome"));

  const std::string out = TempDir() + "/replay";
  Result rep = RunCodi("replay --genome " + dir + "/best.genome --params " + dir +
                       "/params.txt --out " + out);
  ASSERT_EQ(rep.status, 0) << rep.err;
  EXPECT_NE(rep.out.find("fitness "), std::string::npos) << rep.out;
  EXPECT_NE(rep.out.find("ended by "), std::string::npos) << rep.out;
  for (const char* f : {"trajectory.svg", "steps.csv", "activations.svg", "wheels.svg"}) {
    EXPECT_TRUE(Exists(out + "/" + f)) << f;
  }
  const std::vector<std::string> steps = Lines(Slurp(out + "/steps.csv"));
  ASSERT_GE(steps.size(), 2u);
  EXPECT_EQ(steps[0].rfind("sample,x,y,heading_deg,in0,in2,in3,in5,acc", 0), 0u) << steps[0];
  EXPECT_NE(steps[0].find(",out_left,out_right,speed_left,speed_right"), std::string::npos);
}

TEST(Cli, EvolveAndReplayRejectBadInput) {
  const std::string small = TempDir() + "/small.genome";
  Write(small, "codi-genome 1\nsize 1 1 1\n00\n");
  struct Case {
    std::string args;
    int status;
    std::string message;
  };
  const Case cases[] = {
      {"evolve --population 1", 2, "--population"},
      {"evolve --engine foo", 2, "--engine"},
      {"evolve --settle 0", 2, "--settle"},
      {"evolve --resume /nonexistent-run", 2, "is not a folder"},
      {"evolve --resume /nonexistent-run --seed 3", 2, "--seed"},
      {"evolve --world /nonexistent.world --out " + TempDir() + "/never", 1, "cannot open"},
      {"replay", 2, "--genome"},
      {"replay --genome " + small + " --out " + TempDir() + "/never", 1, "5x5x5"},
      {"replay --genome /nonexistent.genome", 1, "nonexistent.genome"},
  };
  for (const Case& c : cases) {
    Result r = RunCodi(c.args);
    EXPECT_EQ(r.status, c.status) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(Lines(r.err).size(), 1u) << r.err;
  }
  EXPECT_FALSE(Exists(TempDir() + "/never"));
}

// Each of these inputs once hung, crashed or was accepted with a wrong result.
TEST(Cli, BinaryWorldAndCheckpointInputsFailCleanly) {
  const std::string dir = TempDir() + "/bad-inputs";
  std::filesystem::create_directories(dir);
  // A NUL byte made the genome tokenizer loop for ever (timeout ends it if it ever does again).
  std::ofstream(dir + "/nul.genome") << std::string(
      "codi-genome 1\nsize 1 1 1\n0\0"
      "0\n",
      27);
  ExpectOneLineError(RunCodi("run --genome " + dir + "/nul.genome"), "control byte 0x00");
  const std::string head = "codi-world 1\nsize 1000 1000\n";
  const std::pair<std::string, std::string> worlds[] = {
      {head + "start 500 125 1e308\n", "w.world:3: expected a number for heading_deg"},
      {head + "start 0x1f4 125 0\n", "found '0x1f4'"},
      {head + "centre 5 5\ncentre 6 6\nstart 500 125 0\n", "w.world:4: 'centre' given twice"},
      {"codi-world 1\nsize 100000 100000\n", "100..20000 mm"},
  };
  for (const auto& [text, message] : worlds) {
    Write(dir + "/w.world", text);
    ExpectOneLineError(RunCodi("drive --world " + dir + "/w.world --speeds 1 1"), message);
    Result ev = RunCodi("evolve --world " + dir + "/w.world --out " + dir + "/never");
    EXPECT_EQ(ev.status, 1) << ev.err;
    EXPECT_NE(ev.err.find(message), std::string::npos) << ev.err;
  }
  EXPECT_FALSE(Exists(dir + "/never"));
  // 4096 walls, the most a world may have, load at once; one more is an error.
  std::string many = "codi-world 1\nsize 20000 20000\nstart 18000 10000 0\n";
  for (int i = 0; i < 4096; ++i) {
    many +=
        "wall " + std::to_string(100 + i * 4) + " 100 " + std::to_string(100 + i * 4) + " 19900\n";
  }
  Write(dir + "/many.world", many);
  EXPECT_EQ(RunCodi("drive --world " + dir + "/many.world --speeds 1 1 --steps 1").status, 0);
  Write(dir + "/many.world", many + "wall 1 1 2 2\n");
  ExpectOneLineError(RunCodi("drive --world " + dir + "/many.world --speeds 1 1"),
                     "at most 4096 walls and boxes");
  // A checkpoint at generation 0 that claims a full lap made --resume read an empty log.
  const std::string run = dir + "/run";
  ASSERT_EQ(RunCodi("evolve --world " + kWorld +
                    " --population 4 --generations 1 --max-samples 50 "
                    "--out " +
                    run)
                .status,
            0);
  std::string cp = Slurp(run + "/checkpoint");
  Write(run + "/checkpoint", cp.substr(0, cp.find("generation ")) +
                                 "generation 0\nbest-fitness 1\nbest none\n" +
                                 cp.substr(cp.find("genome ")));
  Result bad = RunCodi("evolve --resume " + run);
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find(": the best fitness 1 is not the log's best so far -1"), std::string::npos)
      << bad.err;
  EXPECT_EQ(Lines(bad.err).size(), 1u) << bad.err;
}

// Runs codi in folder cwd (shell words in args are the caller's to quote).
Result RunCodiIn(const std::string& cwd, const std::string& args) {
  return RunCodi("--help >/dev/null; cd '" + cwd + "' && " + std::string(CODI_BIN) + " " + args);
}

TEST(Cli, RunsInFoldersWithSpacesResumeFromAnywhereAndWithoutACheckpoint) {
  const std::string base = TempDir() + "/a folder";
  std::filesystem::create_directories(base + "/worlds here");
  std::filesystem::copy_file(kWorld, base + "/worlds here/my world.world",
                             std::filesystem::copy_options::overwrite_existing);
  const std::string common = "--population 6 --max-samples 200 --seed 3";
  Result first = RunCodiIn(base, "evolve --world 'worlds here/my world.world' " + common +
                                     " --generations 2 --out 'run one'");
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_NE(
      Slurp(base + "/run one/params.txt").find("world \"" + base + "/worlds here/my world.world\""),
      std::string::npos);
  // Resumed from another folder, the run finds its world.
  Result more = RunCodiIn("/", "evolve --resume '" + base + "/run one' --generations 3");
  ASSERT_EQ(more.status, 0) << more.err;
  Result straight = RunCodiIn(base, "evolve --world 'worlds here/my world.world' " + common +
                                        " --generations 3 --out straight");
  ASSERT_EQ(straight.status, 0) << straight.err;
  EXPECT_EQ(LogResults(Slurp(base + "/run one/log.csv")),
            LogResults(Slurp(base + "/straight/log.csv")));
  // A run killed before its first checkpoint holds only params.txt: it resumes from the start,
  // and the unfinished files a killed writer left are removed.
  const std::string bare = base + "/bare";
  std::filesystem::create_directories(bare);
  std::filesystem::copy_file(base + "/straight/params.txt", bare + "/params.txt");
  Write(bare + "/checkpoint.tmp.999999", "codi-check");
  Result resumed = RunCodi("evolve --resume '" + bare + "'");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("removed 1 unfinished file"), std::string::npos) << resumed.err;
  EXPECT_FALSE(Exists(bare + "/checkpoint.tmp.999999"));
  EXPECT_EQ(LogResults(Slurp(bare + "/log.csv")), LogResults(Slurp(base + "/straight/log.csv")));
  EXPECT_EQ(Slurp(bare + "/best.genome"), Slurp(base + "/straight/best.genome"));
}

TEST(Cli, ReplayOfANoisyRunGivesTheLoggedFitness) {
  const std::string run = TempDir() + "/noisy";
  Result ev = RunCodi("evolve --world " + kWorld +
                      " --population 8 --generations 3 --trials 3 "
                      "--noise on --max-samples 400 --seed 11 --out " +
                      run);
  ASSERT_EQ(ev.status, 0) << ev.err;
  const std::vector<std::string> log = Lines(Slurp(run + "/log.csv"));
  const std::string last = log.back();
  // best_so_far, the fifth column.
  std::size_t at = 0;
  for (int k = 0; k < 4; ++k) at = last.find(',', at) + 1;
  const std::string best = last.substr(at, last.find(',', at) - at);
  ASSERT_NE(best, "0.000000");  // the robots move: the comparison means something
  Result rep = RunCodi("replay --params " + run + "/params.txt --genome " + run +
                       "/best.genome --trial 2 --out " + run + "/replay");
  ASSERT_EQ(rep.status, 0) << rep.err;
  EXPECT_NE(rep.out.find("trial 2: fitness "), std::string::npos) << rep.out;
  EXPECT_NE(rep.out.find("mean fitness " + best + "\n"), std::string::npos)
      << rep.out << "logged " << best;
  // Without the run's noise the replay is another episode.
  Result quiet = RunCodi("replay --params " + run + "/params.txt --genome " + run +
                         "/best.genome --noise off --out " + run + "/replay");
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_NE(quiet.out.substr(quiet.out.find("trials:")), rep.out.substr(rep.out.find("trials:")));
  ExpectOneLineError(
      RunCodi("replay --params " + run + "/params.txt --genome " + run + "/best.genome --trial 3"),
      "--trial: expected an integer (0..2)");
}

// SIGKILL at random moments (seeded), then resume, until the run is done: the results are
// those of a run never interrupted. The checkpoint of 1000 genomes is large, so that some kills
// land during a write.
TEST(Cli, KilledRunsResumeToTheSameResults) {
  const std::string dir = TempDir() + "/killed", straight = TempDir() + "/unkilled";
  const std::string opts = "--world " + kWorld +
                           " --population 1000 --generations 30 --max-samples 60 --settle 1 "
                           "--seed 4 --threads 1 --keep-going";
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(RunCodi("evolve " + opts + " --out " + straight).status, 0);
  // Kills come within a sixth of a whole run's time, so that each session gets some way.
  const int span = static_cast<int>(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0)
          .count() /
      6);
  std::mt19937 rng(12345);
  int kills = 0, mid_write = 0;
  bool done = false;
  for (int attempt = 0; attempt < 60 && !done; ++attempt) {
    const bool fresh = !Exists(dir + "/params.txt");
    std::vector<std::string> argv = {CODI_BIN, "evolve"};
    std::istringstream words(fresh ? opts + " --out " + dir : "--resume " + dir);
    for (std::string w; words >> w;) argv.push_back(w);
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      std::freopen("/dev/null", "w", stderr);
      std::freopen("/dev/null", "w", stdout);
      std::vector<char*> args;
      for (std::string& a : argv) args.push_back(a.data());
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(
        std::uniform_int_distribution<int>(1000, attempt < 40 ? span : 100 * span)(rng)));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFEXITED(status)) {
      ASSERT_EQ(WEXITSTATUS(status), 0);
      done = true;
    } else {
      ++kills;
      for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.path().filename().string().find(".tmp.") != std::string::npos) {
          ++mid_write;
          break;
        }
      }
    }
  }
  ASSERT_TRUE(done) << "the run never finished";
  EXPECT_GE(kills, 5);
  std::cerr << kills << " kills, " << mid_write << " during a write\n";
  EXPECT_EQ(LogResults(Slurp(dir + "/log.csv")), LogResults(Slurp(straight + "/log.csv")));
  EXPECT_EQ(Slurp(dir + "/best.genome"), Slurp(straight + "/best.genome"));
  EXPECT_EQ(
      Slurp(dir + "/checkpoint").substr(Slurp(dir + "/checkpoint").find("genome ")),
      Slurp(straight + "/checkpoint").substr(Slurp(straight + "/checkpoint").find("genome ")));
}

TEST(Cli, AnalyzeDrawsTheNetworkAndLesionsOfDummiesChangeNothing) {
  const std::string dir = TempDir() + "/analyze";
  const std::string genome = std::string(CODI_SOURCE_DIR) + "/examples/controller-seed1.genome";
  Result r = RunCodi("analyze --genome " + genome + " --robot --lesion --world " + kWorld +
                     " --out " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("neurons, "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\ninput: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("lesions (world "), std::string::npos) << r.out;
  // network.json read back: the size, as many neurons and links as printed, the roles, every
  // link's face, sign and delays.
  const nlohmann::json net = nlohmann::json::parse(Slurp(dir + "/network.json"));
  EXPECT_EQ(net["size"], nlohmann::json({5, 5, 5}));
  const std::size_t neurons = std::stoul(r.out),
                    links = std::stoul(r.out.substr(r.out.find(", ") + 2));
  ASSERT_EQ(net["neurons"].size(), neurons);
  ASSERT_EQ(net["links"].size(), links);
  std::set<int> sensors;
  int wheels = 0;
  for (const auto& n : net["neurons"]) {
    if (n["role"] == "input") sensors.insert(n["sensor"].get<int>());
    wheels += n.contains("motor") && (n["motor"] == "left" || n["motor"] == "right");
  }
  EXPECT_EQ(sensors, (std::set<int>{0, 2, 3, 5}));
  EXPECT_EQ(wheels, 2);
  for (const auto& l : net["links"]) {
    EXPECT_TRUE(l["face"].is_string() && (l["sign"] == "+" || l["sign"] == "-")) << l.dump();
    EXPECT_FALSE(l["delays"].empty()) << l.dump();
  }
  EXPECT_EQ(Slurp(dir + "/network.svg").rfind("<?xml", 0), 0u);
  // lesions.csv: neuron,role,fitness,end,samples,mean_distance_mm,wheels_differ
  const std::vector<std::string> rows = Lines(Slurp(dir + "/lesions.csv"));
  ASSERT_GT(rows.size(), 5u);
  const std::string intact = r.out.substr(r.out.find("intact fitness ") + 15, 6);
  int dummies = 0, changed = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    std::vector<std::string> f;
    std::istringstream in(rows[k]);
    for (std::string v; std::getline(in, v, ',');) f.push_back(v);
    ASSERT_EQ(f.size(), 7u) << rows[k];
    if (f[1] == "dummy") {
      ++dummies;
      EXPECT_EQ(f[2].substr(0, 6), intact) << rows[k];
      EXPECT_EQ(f[5], "0.000") << rows[k];
      EXPECT_EQ(f[6], "0.000000") << rows[k];
    }
    changed += f[5] != "0.000";
  }
  EXPECT_GT(dummies, 0);
  EXPECT_GT(changed, 0);  // some lesion matters: the check above means something
  // Bad input.
  const std::string small = TempDir() + "/small3.genome";
  Write(small, "codi-genome 1\nsize 3 1 1\n40 00 00\n");
  ExpectOneLineError(RunCodi("analyze --genome " + small + " --robot --out " + dir + "/x"),
                     "the controller is 5x5x5, this genome is 3x1x1");
  Result usage = RunCodi("analyze --genome " + genome + " --lesion");
  EXPECT_EQ(usage.status, 2);
  EXPECT_NE(usage.err.find("--lesion needs --robot"), std::string::npos) << usage.err;
  Result plain = RunCodi("analyze --genome " + small + " --out " + dir + "/plain");
  ASSERT_EQ(plain.status, 0) << plain.err;
  const nlohmann::json plain_net = nlohmann::json::parse(Slurp(dir + "/plain/network.json"));
  ASSERT_FALSE(plain_net["neurons"].empty());
  EXPECT_EQ(plain_net["neurons"][0]["role"], "neuron");
}

// codi evaluate: one line per world, then the summary; trial 0 without noise is the episode
// codi replay runs; worlds are evaluated independently of each other and of their order.
TEST(Cli, EvaluateReportsEveryWorldAndMatchesReplay) {
  const std::string genome = std::string(CODI_SOURCE_DIR) + "/examples/controller-seed1.genome";
  const std::string octagon = std::string(CODI_SOURCE_DIR) + "/worlds/octagon.world";
  const std::string opts = " --max-samples 3000 --noise on --seed 5 --trials 3";
  Result both =
      RunCodi("evaluate --genome " + genome + " --world " + kWorld + " --world " + octagon + opts);
  ASSERT_EQ(both.status, 0) << both.err;
  const std::vector<std::string> lines = Lines(both.out);
  ASSERT_EQ(lines.size(), 3u) << both.out;
  double means[2], mins[2];
  int laps[2];
  for (int k = 0; k < 2; ++k) {
    const std::string& world = k == 0 ? kWorld : octagon;
    ASSERT_EQ(lines[static_cast<std::size_t>(k)].rfind(world + " mean ", 0), 0u) << both.out;
    int trials = 0;
    ASSERT_EQ(std::sscanf(lines[static_cast<std::size_t>(k)].c_str() + world.size(),
                          " mean %lf min %lf laps %d/%d", &means[k], &mins[k], &laps[k], &trials),
              4)
        << lines[static_cast<std::size_t>(k)];
    EXPECT_EQ(trials, 3);
    EXPECT_LE(mins[k], means[k]);
    EXPECT_GE(mins[k], 0.0);
    EXPECT_LE(means[k], 1.0);
  }
  EXPECT_EQ(lines[2].rfind("all 2 worlds mean ", 0), 0u) << lines[2];
  EXPECT_NE(lines[2].find(" laps " + std::to_string(laps[0] + laps[1]) + "/6"), std::string::npos)
      << lines[2];
  // The bundled controller laps the world it was evolved on from its start.
  EXPECT_GE(laps[0], 1) << both.out;
  // Each world alone, in the other order: the same lines.
  Result rev =
      RunCodi("evaluate --genome " + genome + " --world " + octagon + " --world " + kWorld + opts);
  ASSERT_EQ(rev.status, 0) << rev.err;
  EXPECT_EQ(Lines(rev.out)[0], lines[1]);
  EXPECT_EQ(Lines(rev.out)[1], lines[0]);
  // One quiet trial: codi replay's episode.
  Result one = RunCodi("evaluate --genome " + genome + " --world " + kWorld +
                       " --trials 1 --noise off --max-samples 3000");
  ASSERT_EQ(one.status, 0) << one.err;
  Result rep = RunCodi("replay --genome " + genome + " --world " + kWorld +
                       " --noise off --max-samples 3000 --out " + TempDir() + "/eval-replay");
  ASSERT_EQ(rep.status, 0) << rep.err;
  double fit = -1;
  ASSERT_EQ(std::sscanf(rep.out.c_str(), "trial 0: fitness %lf", &fit), 1) << rep.out;
  double mean = -1;
  ASSERT_EQ(std::sscanf(one.out.c_str() + kWorld.size(), " mean %lf", &mean), 1) << one.out;
  EXPECT_NEAR(mean, fit, 5e-5) << one.out << rep.out;
}

TEST(Cli, EvaluateRejectsBadWorldSets) {
  const std::string genome = std::string(CODI_SOURCE_DIR) + "/examples/controller-seed1.genome";
  const std::string empty = TempDir() + "/no-worlds";
  std::filesystem::create_directories(empty);
  const std::string broken = TempDir() + "/broken.world";
  Write(broken, "codi-world 1\nsize 1000 1000\nwall 0 0 zero 5\n");
  const struct {
    std::string args;
    int status;
    std::string words;
  } cases[] = {
      {"evaluate --genome " + genome, 2, "--world"},
      {"evaluate --genome " + genome + " --world " + kWorld + " --world " + kWorld, 2,
       "given twice"},
      {"evaluate --genome " + genome + " --world " + kWorld + " --worlds " + empty, 2, "--worlds"},
      {"evaluate --genome " + genome + " --worlds " + empty, 2, "no *.world file"},
      {"evaluate --genome " + genome + " --world /nonexistent.world", 1, "nonexistent.world"},
      {"evaluate --genome " + genome + " --world " + kWorld + " --world " + broken, 1,
       "broken.world:3"},
      {"evaluate --genome " + genome + " --world " + kWorld + " --trials 0", 2, "--trials"},
  };
  for (const auto& c : cases) {
    Result r = RunCodi(c.args);
    EXPECT_EQ(r.status, c.status) << c.args << "\n" << r.err;
    ExpectOneLineError(r, c.words);
  }
}

// codi evolve over several worlds: log.csv has the best genome's fitness on each, which codi
// evaluate of best.genome with the run's params.txt reproduces; bad world sets are refused.
TEST(Cli, EvolveOnSeveralWorldsLogsEachWorldAndEvaluateAgrees) {
  const std::string dir = TempDir() + "/several";
  const std::string octagon = std::string(CODI_SOURCE_DIR) + "/worlds/octagon.world";
  Result ev = RunCodi("evolve --world " + kWorld + " --world " + octagon +
                      " --trials 2 --noise on --population 8 --generations 1 --max-samples 600 "
                      "--seed 9 --out " +
                      dir);
  ASSERT_EQ(ev.status, 0) << ev.err;
  EXPECT_NE(ev.err.find("2 worlds (mean)"), std::string::npos) << ev.err;
  const std::vector<std::string> log = Lines(Slurp(dir + "/log.csv"));
  ASSERT_EQ(log.size(), 2u);
  EXPECT_NE(log[0].find(",best_on_default,best_on_octagon"), std::string::npos) << log[0];
  double best = 0, on[2] = {0, 0};
  ASSERT_EQ(std::sscanf(log[1].c_str(), "0,%lf,%*f,%*f,%*f,%*f,%*f,%lf,%lf", &best, &on[0], &on[1]),
            3)
      << log[1];
  EXPECT_NEAR(best, (on[0] + on[1]) / 2, 2e-6);
  Result eval = RunCodi("evaluate --genome " + dir + "/best.genome --params " + dir +
                        "/params.txt --trials 2 --world " + kWorld + " --world " + octagon);
  ASSERT_EQ(eval.status, 0) << eval.err;
  const std::vector<std::string> lines = Lines(eval.out);
  ASSERT_EQ(lines.size(), 3u) << eval.out;
  for (int k = 0; k < 2; ++k) {
    const std::string& world = k == 0 ? kWorld : octagon;
    double mean = -1;
    ASSERT_EQ(
        std::sscanf(lines[static_cast<std::size_t>(k)].c_str() + world.size(), " mean %lf", &mean),
        1);
    EXPECT_NEAR(mean, on[k], 6e-5) << lines[static_cast<std::size_t>(k)];
  }
  // With a validation set: two more columns, and the best genome's validation in the summary.
  const std::string validated = TempDir() + "/validated";
  Result va = RunCodi("evolve --world " + kWorld + " --validation-worlds 1 --population 8 " +
                      "--generations 2 --max-samples 300 --seed 9 --out " + validated);
  ASSERT_EQ(va.status, 0) << va.err;
  EXPECT_NE(va.err.find("validation on 2 worlds"), std::string::npos) << va.err;
  EXPECT_NE(va.out.find(", best validation 0."), std::string::npos) << va.out;
  const std::vector<std::string> vlog = Lines(Slurp(validated + "/log.csv"));
  ASSERT_EQ(vlog.size(), 3u);
  EXPECT_NE(vlog[0].find(",evaluations_per_s,validation,best_validation"), std::string::npos)
      << vlog[0];
  // Bad world sets: each a one-line error, and nothing written.
  const std::string blocked = TempDir() + "/blocked.world";
  Write(blocked,
        "codi-world 1\nsize 1000 1000\nbox 250 250 500 500\nwall 0 500 250 500\n"
        "start 500 125 180\ncentre 500 500\n");
  const std::string empty = TempDir() + "/no-worlds-here";
  std::filesystem::create_directories(empty);
  const std::string never = " --out " + TempDir() + "/never-several";
  const struct {
    std::string args;
    int status;
    std::string words;
  } bad[] = {
      {"evolve --world " + kWorld + " --world /nonexistent.world" + never, 1, "nonexistent.world"},
      {"evolve --world " + kWorld + " --world " + blocked + never, 1, "blocked.world: no loop"},
      {"evolve --world " + kWorld + " --world " + kWorld + never, 2, "given twice"},
      {"evolve --world " + kWorld + " --worlds " + empty + never, 2, "cannot be combined"},
      {"evolve --worlds " + empty + never, 2, "no *.world file"},
      {"evolve --aggregate max" + never, 2, "--aggregate"},
      {"evolve --random-worlds 65" + never, 2, "--random-worlds"},
      {"evolve --validation-worlds 65" + never, 2, "--validation-worlds"},
      {"evolve --random-size-range 900:800" + never, 2, "LO <= HI"},
      {"evolve --random-size-range 600:1500" + never, 2, "2.5 x the widest corridor"},
      {"evolve --validation-worlds 1 --elite 0" + never, 2, "elite 1 or more"},
      {"evolve --resume " + dir + " --world " + kWorld, 2, "--world cannot be combined"},
      {"evolve --resume " + dir + " --worlds " + empty, 2, "--worlds cannot be combined"},
      {"evaluate --genome " + dir + "/best.genome --world " + blocked, 1, "no loop"},
      {"replay --genome " + dir + "/best.genome --world " + kWorld + " --world " + octagon, 2,
       "--world"},
  };
  for (const auto& c : bad) {
    Result r = RunCodi(c.args);
    EXPECT_EQ(r.status, c.status) << c.args << "\n" << r.err;
    ExpectOneLineError(r, c.words);
  }
  EXPECT_FALSE(Exists(TempDir() + "/never-several"));
}

// codi world: a random arena is a file every command reads, with a loop; the same seed gives
// the same file; --check tells a world with a loop from one without.
TEST(Cli, ReplayWindowSnapshotsAndReport) {
  const std::string dir = TempDir() + "/replay-window";
  const std::string genome = std::string(CODI_SOURCE_DIR) + "/examples/controller-seed1.genome";
  Result r = RunCodi("replay --genome " + genome + " --world " + kWorld +
                     " --window 200:700 --snapshots 0,250 --out " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"snapshot-0.svg", "snapshot-250.svg", "report.txt", "activations.svg",
                        "wheels.svg", "trajectory.svg", "steps.csv"}) {
    EXPECT_TRUE(Exists(dir + "/" + f)) << f;
  }
  const std::string report = Slurp(dir + "/report.txt");
  EXPECT_NE(report.find("samples 200..700"), std::string::npos) << report;
  EXPECT_NE(report.find("Wall approaches"), std::string::npos);
  EXPECT_NE(report.find("(input n"), std::string::npos) << report;
  EXPECT_NE(report.find("turned "), std::string::npos) << report;
  EXPECT_NE(report.find("n3 output right"), std::string::npos) << report;
  EXPECT_NE(report.find("follows"), std::string::npos);
  const std::string act = Slurp(dir + "/activations.svg");
  EXPECT_NE(act.find("n21 output left"), std::string::npos);
  EXPECT_NE(act.find("n5 dummy"), std::string::npos);
  EXPECT_NE(act.find(">sample</text>"), std::string::npos);  // the x axis label
  EXPECT_NE(Slurp(dir + "/snapshot-250.svg").find("sample 250"), std::string::npos);
  // steps.csv holds the whole episode, whatever the window.
  EXPECT_EQ(Lines(Slurp(dir + "/steps.csv")).size(), 1u + 2515u);
  // A window or snapshot outside the episode, or a malformed one, is refused.
  const std::string never = TempDir() + "/replay-never";
  const std::pair<std::string, std::string> bad[] = {
      {"--window 3000:3100", "--window 3000:3100: the episode has samples 0..2514"},
      {"--window 100:3000", "the episode has samples 0..2514"},
      {"--snapshots 10,4000", "--snapshots 4000: the episode has samples 0..2514"},
      {"--window 7:3", "--window: expected A <= B"},
      {"--window 7", "--window: expected A:B"},
      {"--snapshots 1,,2", "--snapshots: expected an integer"},
  };
  for (const auto& [flag, message] : bad) {
    Result e = RunCodi("replay --genome " + genome + " --world " + kWorld + " " + flag + " --out " +
                       never);
    EXPECT_EQ(e.status, 2) << flag << "\n" << e.err;
    EXPECT_NE(e.err.find(message), std::string::npos) << flag << "\n" << e.err;
  }
  EXPECT_FALSE(Exists(never + "/steps.csv"));
}

}  // namespace
