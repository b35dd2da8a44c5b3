// The codi program as a user runs it: exit codes, one-line errors, no partial output files.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <thread>

#include "tests/cli_support.h"

namespace {

using namespace codi::test_support;  // NOLINT: the tests' own helpers

TEST(Cli, EveryCommandHasHelp) {
  for (const char* cmd : {"--help", "run --help", "random-genome --help", "sense --help",
                          "drive --help", "evolve --help", "replay --help", "evaluate --help",
                          "analyze --help", "render --help", "world --help", "sweep --help"}) {
    Result r = RunCodi(cmd);
    EXPECT_EQ(r.status, 0) << cmd;
    EXPECT_NE(r.out.find("usage: codi"), std::string::npos) << cmd;
  }
}

TEST(Cli, SweepPrintsTheTableOfSeedsAndWritesEachBestGenome) {
  const std::string dir = TempDir() + "/sweep";
  Result r = RunCodi(
      "sweep --seeds 1-3 --population 30 --generations 8 --max-samples 3000 "
      "--mutation 0.02 --density 0.1 --out " +
      dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("       1  yes            7  1.0000\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 of 3 seeds with a full lap; generations to the lap, per seed: 7, -, -;"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(Slurp(dir + "/sweep.csv").substr(0, 51),
            "seed,lap,generations,best_fitness\n1,yes,7,1.000000\n");
  EXPECT_TRUE(Exists(dir + "/seed3.genome"));
  // The same seed alone: the same best genome.
  const std::string alone = TempDir() + "/sweep-alone";
  ASSERT_EQ(RunCodi("evolve --seed 1 --population 30 --generations 8 --max-samples 3000 "
                    "--mutation 0.02 --density 0.1 --out " +
                    alone)
                .status,
            0);
  EXPECT_EQ(Slurp(alone + "/best.genome"), Slurp(dir + "/seed1.genome"));
  for (const char* bad : {"sweep", "sweep --seeds 5", "sweep --seeds 5-3", "sweep --seeds 1-65",
                          "sweep --seeds 1-2 --seed 4", "sweep --seeds 1-64 --population 2000"}) {
    ExpectOneLineError(RunCodi(bad), "");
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

// A clamp list silences its neuron: the injected spike never leaves it.
TEST(Cli, ClampListSilencesTheNeuron) {
  const std::string dir = TempDir();
  Write(dir + "/g.genome", "codi-genome 1\nsize 3 1 1\n40 00 00\n");
  Write(dir + "/i.inject", "codi-inject 1\nsize 3 1 1\n0 0\n");
  Write(dir + "/c.clamp", "codi-clamp 1\nsize 3 1 1\n0\n");
  Result r = RunCodi("run --genome " + dir + "/g.genome --signal 1 --inject " + dir +
                     "/i.inject --clamp " + dir + "/c.clamp");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "codi-state 1\nsize 3 1 1\n001 006 000\n");  // no spike at the neuron
  Write(dir + "/big.clamp", "codi-clamp 1\nsize 3 1 1\n3\n");
  ExpectOneLineError(RunCodi("run --genome " + dir + "/g.genome --clamp " + dir + "/big.clamp"),
                     "big.clamp:3:");
  Write(dir + "/other.clamp", "codi-clamp 1\nsize 2 1 1\n0\n");
  ExpectOneLineError(RunCodi("run --genome " + dir + "/g.genome --clamp " + dir + "/other.clamp"),
                     "does not match the genome's size 3x1x1");
}

TEST(Cli, RegressComparesEveryStepAndRejectsBadInput) {
  // Sizes every build has: the sanitizer builds compile the Verilator model of 5x5x5 only.
  Result r = RunCodi(
      "regress --cases 130 --engines reference,packed --size 5x5x5,3x4x2,8x8x8 "
      "--steps 12 --out " +
      TempDir() + "/regress");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("every engine agrees on every step of every case"), std::string::npos);
  EXPECT_NE(r.out.find("       130 "), std::string::npos) << r.out;  // the cases
  Result rtl = RunCodi("regress --cases 64 --engines reference,verilator,packed --steps 12");
  ASSERT_EQ(rtl.status, 0) << rtl.err;
  Result files = RunCodi("regress --genome " + kExample + " --inject " + kExampleInject +
                         " --engines reference,verilator --steps 40");
  ASSERT_EQ(files.status, 0) << files.err;
  EXPECT_NE(files.out.find("         1 "), std::string::npos) << files.out;
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--engines reference,foo", "unknown engine 'foo'"},
      {"--engines packed", "two engines or more"},
      {"--size 65x1x1", "every side must be 1..64"},
      {"--size 5x5x5junk", "expected sizes like"},
      {"--engines reference,verilator --size 7x7x7", "no model of size 7x7x7"},
      {"--threshold 3:1", "0 <= LO <= HI <= 6"},
      {"--dendrite nor", "--dendrite"},
      {"--inject " + kExampleInject, "come with --genome"},
      {"--genome " + kExample + " --size 5x5x5", "--size cannot be combined"},
      {"--vcd x.vcd", "needs verilator"},
      {"--size 5x5x5,", "expected sizes like"},
      {"--threshold 2:", "expected T or LO:HI"},
      {"--genome " + kExample + " --threshold 1:3", "one --threshold T"},
  };
  for (const auto& [args, words] : bad) {
    Result e = RunCodi("regress " + args);
    EXPECT_EQ(e.status, 2) << args;
    ExpectOneLineError(e, words);
  }
}

}  // namespace

namespace {

TEST(Cli, SensePrintsEightReadings) {
  // Heading west in the bottom corridor, the robot's right side faces north, toward the block
  // at y = 250; its left side faces the south wall, 190 mm away.
  Result r = RunCodi("sense --world " + kWorld + " --pose 500 190 180");
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream in(r.out);
  std::vector<int> v;
  for (int x; in >> x;) v.push_back(x);
  ASSERT_EQ(v.size(), 8u) << r.out;
  // Sensor 5 (right 90) is 60 - 23 = 37 mm from the block: 280 on the flat-wall curve.
  EXPECT_EQ(v[5], 280) << r.out;
  EXPECT_EQ(v[0], 0) << r.out;
  Result again = RunCodi("sense --world " + kWorld + " --pose 500 190 180 --noise on --seed 9");
  Result same = RunCodi("sense --world " + kWorld + " --pose 500 190 180 --noise on --seed 9");
  EXPECT_EQ(again.out, same.out);
}

TEST(Cli, DriveStopsAtTheCrashAndDrawsThePath) {
  const std::string svg = TempDir() + "/drive.svg";
  Result r = RunCodi("drive --world " + kWorld + " --speeds 5 5 --steps 1000 --svg " + svg);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> lines = Lines(r.out);
  ASSERT_GE(lines.size(), 3u);
  EXPECT_EQ(lines[0], "# step x y heading_deg s0 s1 s2 s3 s4 s5 s6 s7 fitness crashed");
  EXPECT_EQ(lines[1].rfind("0 500.000 125.000 180.000 ", 0), 0u) << lines[1];
  // West from x = 500 at 2.5 mm per step; the body touches the wall at x = 27.5.
  EXPECT_EQ(lines.back().rfind("189 30.000 125.000", 0), 0u) << lines.back();
  EXPECT_EQ(lines.back().substr(lines.back().size() - 2), " 1");
  EXPECT_EQ(lines.size(), 191u);
  EXPECT_NE(Slurp(svg).find("<polyline"), std::string::npos);
  Result few = RunCodi("drive --world " + kWorld + " --speeds 5 -5 --steps 10");
  EXPECT_EQ(Lines(few.out).size(), 12u);
  EXPECT_EQ(Lines(few.out).back().rfind("10 500.000 125.000 122.704", 0), 0u) << few.out;
}

TEST(Cli, RobotCommandsRejectBadInput) {
  const std::string bad = TempDir() + "/bad.world", svg = TempDir() + "/never.svg";
  Write(bad, "codi-world 1\nsize 1000 1000\nbox 400 400 200 200\nstart 500 500 0\n");
  struct Case {
    std::string args;
    int status;
    std::string message;
  };
  const Case cases[] = {
      {"drive --world " + kWorld + " --speeds 11 5", 2, "--speeds"},
      {"drive --world " + kWorld, 2, "--speeds"},
      {"drive --world " + kWorld + " --speeds 5 5 --steps -1", 2, "--steps"},
      {"drive --world " + kWorld + " --speeds 5 5 --noise maybe", 2, "--noise"},
      {"drive --world /nonexistent.world --speeds 5 5 --svg " + svg, 1, "cannot open"},
      {"drive --world " + bad + " --speeds 5 5 --svg " + svg, 1, "bad.world:4:"},
      {"sense --world " + kWorld + " --pose 500 500 0", 1, "inside or against"},
      {"sense --world " + kWorld + " --pose 500 x 0", 2, "--pose"},
      {"sense --world " + kWorld, 2, "--pose"},
      {"sense --world " + kWorld + " --pose 500 125 0 --seed -3", 2, "--seed"},
  };
  for (const Case& c : cases) {
    Result r = RunCodi(c.args);
    EXPECT_EQ(r.status, c.status) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(Lines(r.err).size(), 1u) << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
  EXPECT_FALSE(Exists(svg));
}

TEST(Cli, WorldRandomWritesALoopAndCheckTellsOne) {
  const std::string dir = TempDir() + "/world-random";
  std::filesystem::create_directories(dir);
  Result a = RunCodi("world --random --seed 3 --shape lshape --out " + dir + "/a.world --svg " +
                     dir + "/a.svg");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_NE(a.out.find("lshape, corridor "), std::string::npos) << a.out;
  Result b = RunCodi("world --random --seed 3 --shape lshape --out " + dir + "/b.world");
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(Slurp(dir + "/a.world"), Slurp(dir + "/b.world"));
  EXPECT_NE(Slurp(dir + "/a.svg").find("<svg"), std::string::npos);
  Result c = RunCodi("world --random --seed 4 --width-range 200:200 --out " + dir + "/c.world");
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_NE(c.out.find("corridor 200 mm"), std::string::npos) << c.out;
  EXPECT_NE(Slurp(dir + "/a.world"), Slurp(dir + "/c.world"));
  Result ok = RunCodi("world --check " + dir + "/a.world");
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(ok.out.find(": a loop round the centre"), std::string::npos) << ok.out;
  Write(dir + "/blocked.world",
        "codi-world 1\nsize 1000 1000\nbox 250 250 500 500\nwall 0 500 250 500\n"
        "start 500 125 180\ncentre 500 500\n");
  Result no = RunCodi("world --check " + dir + "/blocked.world");
  EXPECT_EQ(no.status, 1);
  EXPECT_NE(no.out.find(": no loop round the centre"), std::string::npos) << no.out;
  const struct {
    std::string args;
    std::string words;
  } bad[] = {
      {"world", "--random"},
      {"world --random --out " + dir + "/x.world", "--seed"},
      {"world --random --seed 1", "--out"},
      {"world --random --seed 1 --check " + dir + "/a.world", "--random"},
      {"world --check " + dir + "/a.world --seed 1", "--seed goes with --random"},
      {"world --random --seed 1 --shape hexagon --out " + dir + "/x.world", "--shape"},
      {"world --random --seed 1 --width-range 300:200 --out " + dir + "/x.world", "width range"},
      {"world --random --seed 1 --width-range 250 --out " + dir + "/x.world", "LO:HI"},
      {"world --random --seed 1 --size-range 400:900 --out " + dir + "/x.world", "2.5 x"},
      {"world --random --seed 1 --size-range a:900 --out " + dir + "/x.world", "--size-range"},
  };
  for (const auto& k : bad) {
    Result r = RunCodi(k.args);
    EXPECT_EQ(r.status, 2) << k.args << "\n" << r.err;
    ExpectOneLineError(r, k.words);
  }
  EXPECT_FALSE(Exists(dir + "/x.world"));
  Result missing = RunCodi("world --check /nonexistent.world");
  EXPECT_EQ(missing.status, 1);
  ExpectOneLineError(missing, "nonexistent.world");
}

TEST(Cli, RenderDrawsTheModule) {
  const std::string out = TempDir() + "/cube.svg";
  const std::string genome = std::string(CODI_SOURCE_DIR) + "/examples/controller-seed1.genome";
  Result r = RunCodi("render --genome " + genome + " --robot --signal 300 --world " + kWorld +
                     " --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string svg = Slurp(out);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("22 neurons, after 300 samples"), std::string::npos);
  EXPECT_NE(svg.find(">22</text>"), std::string::npos);          // the last neuron's number
  EXPECT_NE(svg.find("stroke=\"#ffb000\""), std::string::npos);  // some cell carries a spike
  Result slab = RunCodi("render --genome " + genome + " --slab 2:2 --out " + out);
  ASSERT_EQ(slab.status, 0) << slab.err;
  EXPECT_NE(Slurp(out).find("z 2..2"), std::string::npos);
  ExpectOneLineError(RunCodi("render --genome " + genome + " --slab 7:9 --out " + out),
                     "the module has z layers 0..4");
  ExpectOneLineError(RunCodi("render --genome " + genome + " --slab 3:1"), "Z0 <= Z1");
}

}  // namespace
