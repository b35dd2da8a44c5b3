// The codi program against hostile and unlucky use: outputs that are devices, FIFOs or links,
// standard output that fails, inputs that would block, resumes of another run, interrupted
// sweeps, unbounded memory, exit codes, partial results and degenerate worlds.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "tests/run_program.h"

namespace {

using codi::test_support::Result;
using codi::test_support::Slurp;
using codi::test_support::TempDir;

// Every run has a time limit: a command that blocks fails the test instead of hanging it.
Result Codi(const std::string& args) {
  return codi::test_support::RunProgram("timeout 60 " + std::string(CODI_BIN), args);
}

const std::string kSource = CODI_SOURCE_DIR;
const std::string kWorld = kSource + "/worlds/default.world";
const std::string kGenome = kSource + "/examples/seed7-5x5x5.genome";
const std::string kController = kSource + "/examples/controller-seed1.genome";

std::string Dir(const std::string& name) {
  const std::string d = TempDir() + "/" + name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

bool Exists(const std::string& p) {
  std::error_code ec;
  return std::filesystem::exists(std::filesystem::symlink_status(p, ec));
}

int Lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

void ExpectError(const Result& r, int status, const std::string& words, const std::string& what) {
  EXPECT_EQ(r.status, status) << what << "\n" << r.err;
  EXPECT_NE(r.err.find(words), std::string::npos) << what << "\n" << r.err;
  EXPECT_EQ(Lines(r.err), 1) << what << "\n" << r.err;
}

bool IsCharDevice(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
}

bool IsFifo(const std::string& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
}

const std::string kGenomeArgs = "random-genome --size 5 5 5 --seed 1";

TEST(Outputs, ADeviceThroughALinkIsWrittenInPlaceAndTheLinkStays) {
  const std::string d = Dir("out-device");
  std::filesystem::create_symlink("/dev/null", d + "/null");
  const std::string null = d + "/null";
  const std::string commands[] = {
      kGenomeArgs + " --out " + null,
      "run --genome " + kGenome + " --dump " + null,
      "render --genome " + kGenome + " --out " + null,
      "world --random --seed 3 --out " + null,
      "world --random --seed 3 --out " + d + "/w.world --svg " + null,
      "drive --world " + kWorld + " --speeds 5 5 --steps 3 --svg " + null,
  };
  for (const std::string& c : commands) {
    const Result r = Codi(c);
    EXPECT_EQ(r.status, 0) << c << "\n" << r.err;
    EXPECT_TRUE(std::filesystem::is_symlink(null)) << c;
    EXPECT_TRUE(IsCharDevice("/dev/null")) << c;
  }
  if (::geteuid() == 0) {
    // A device node of its own, as root: written in place, never renamed over.
    ASSERT_EQ(::mknod((d + "/node").c_str(), S_IFCHR | 0666, makedev(1, 3)), 0);
    EXPECT_EQ(Codi(kGenomeArgs + " --out " + d + "/node").status, 0);
    EXPECT_TRUE(IsCharDevice(d + "/node"));
  }
}

TEST(Outputs, ALinkToAFileIsFollowedAndAFolderIsRefused) {
  const std::string d = Dir("out-link");
  Write(d + "/real", "old\n");
  std::filesystem::create_symlink("real", d + "/link");
  ASSERT_EQ(Codi(kGenomeArgs + " --out " + d + "/link").status, 0);
  EXPECT_TRUE(std::filesystem::is_symlink(d + "/link"));
  EXPECT_EQ(Slurp(d + "/real").rfind("codi-genome 1", 0), 0u);
  ExpectError(Codi(kGenomeArgs + " --out " + d), 1, "is a folder, not a file", "folder");
  // Two names of one file are one output, not two that overwrite each other.
  ExpectError(Codi("world --random --seed 1 --out " + d + "/a.world --svg " + d + "/./a.world"), 1,
              "the same file as", "one file twice");
  EXPECT_FALSE(Exists(d + "/a.world"));
  ExpectError(Codi(kGenomeArgs + " --out " + d + "/missing/x"), 1, "missing", "no folder");
}

TEST(Outputs, AFifoIsWrittenThroughWithAReaderAndRefusedWithout) {
  const std::string d = Dir("out-fifo");
  const std::string fifo = d + "/f";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  ExpectError(Codi(kGenomeArgs + " --out " + fifo), 1, "a FIFO with no reader", "no reader");
  EXPECT_TRUE(IsFifo(fifo));
  const Result r =
      Codi("--help >/dev/null; (timeout 20 cat " + fifo + " > " + d + "/got &); sleep 0.3; " +
           std::string(CODI_BIN) + " " + kGenomeArgs + " --out " + fifo + "; sleep 0.3");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(IsFifo(fifo));
  EXPECT_EQ(Slurp(d + "/got"), Codi(kGenomeArgs).out);
}

TEST(Stdout, OutputThatDoesNotArriveIsAnError) {
  for (const std::string& c :
       {kGenomeArgs, "sense --world " + kWorld + " --pose 500 125 0", "run --genome " + kGenome,
        "evaluate --genome " + kController + " --world " + kWorld +
            " --trials 1 "
            "--max-samples 50"}) {
    // The braces' own redirection comes after RunProgram's, so it is the one that holds.
    const std::string bin = " --help >/dev/null; { " + std::string(CODI_BIN) + " " + c;
    // (codi run also prints its summary line on standard error.)
    const Result full = Codi(bin + " > /dev/full; }");
    EXPECT_EQ(full.status, 1) << c;
    EXPECT_NE(full.err.find("error: standard output: No space left on device\n"), std::string::npos)
        << c << full.err;
    const Result closed = Codi(bin + " >&-; }");
    EXPECT_EQ(closed.status, 1) << c;
    EXPECT_NE(closed.err.find("error: standard output: Bad file descriptor\n"), std::string::npos)
        << c << closed.err;
  }
}

TEST(Inputs, AFifoIsRefusedAtOnceWhereverAFileIsRead) {
  const std::string d = Dir("in-fifo");
  const std::string fifo = d + "/f";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  std::filesystem::create_directories(d + "/worlds");
  ASSERT_EQ(::mkfifo((d + "/worlds/a.world").c_str(), 0644), 0);
  ASSERT_EQ(
      Codi("evolve --population 4 --generations 1 --max-samples 20 --out " + d + "/run").status, 0);
  std::filesystem::remove(d + "/run/checkpoint");
  ASSERT_EQ(::mkfifo((d + "/run/checkpoint").c_str(), 0644), 0);
  const std::string cases[] = {
      "run --genome " + fifo,
      "run --genome " + kGenome + " --inject " + fifo,
      "world --check " + fifo,
      "evolve --worlds " + d + "/worlds --out " + d + "/never",
      "evolve --resume " + d + "/run",
      "replay --genome " + kController + " --params " + fifo + " --out " + d + "/never",
  };
  for (const std::string& c : cases) {
    const auto t0 = std::chrono::steady_clock::now();
    ExpectError(Codi(c), 1, "is a FIFO, not a regular file", c);
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(30)) << c;
  }
  EXPECT_FALSE(Exists(d + "/never"));
}

// A small run that the resume cases below change one thing of.
std::string SmallRun(const std::string& dir, const std::string& world, const std::string& extra) {
  const Result r = Codi("evolve --world " + world +
                        " --population 8 --generations 3 --max-samples 300 --keep-going --out " +
                        dir + " " + extra);
  EXPECT_EQ(r.status, 0) << r.err;
  return Slurp(dir + "/params.txt");
}

void Replace(const std::string& path, const std::string& from, const std::string& to) {
  std::string text = Slurp(path);
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  Write(path, text);
}

TEST(Resume, AnotherRunsParametersOrWorldsAreRefused) {
  const std::string d = Dir("resume");
  Write(d + "/w.world", Slurp(kWorld));
  for (const auto& [from, to, words] :
       {std::tuple<std::string, std::string, std::string>{"seed 7\n", "seed 8\n",
                                                          "started with seed 7"},
        {"mutation 0.02\n", "mutation 0.5\n", "started with mutation 0.02"}}) {
    const std::string run = d + "/edit";
    std::filesystem::remove_all(run);
    SmallRun(run, d + "/w.world", "--seed 7");
    Replace(run + "/params.txt", from, to);
    ExpectError(Codi("evolve --resume " + run + " --generations 5"), 1, words, from);
  }
  // The world's contents changed between the kill and the resume.
  const std::string changed = d + "/changed";
  SmallRun(changed, d + "/w.world", "");
  Write(d + "/w.world", Slurp(kWorld) + "wall 10 10 20 20\n");
  ExpectError(Codi("evolve --resume " + changed + " --generations 5"), 1,
              "is not the one the run started with", "world changed");
  // A symlinked world retargeted.
  std::filesystem::create_symlink(kWorld, d + "/link.world");
  const std::string linked = d + "/linked";
  SmallRun(linked, d + "/link.world", "");
  std::filesystem::remove(d + "/link.world");
  std::filesystem::create_symlink(kSource + "/worlds/octagon.world", d + "/link.world");
  ExpectError(Codi("evolve --resume " + linked + " --generations 5"), 1,
              "is not the one the run started with", "link retargeted");
  // Fewer generations than done: an error, and params.txt as it was.
  const std::string before = Slurp(linked + "/params.txt");
  std::filesystem::remove(d + "/link.world");
  std::filesystem::create_symlink(kWorld, d + "/link.world");
  ExpectError(Codi("evolve --resume " + linked + " --generations 2"), 2,
              "has done 3 generations; give 3 or more", "fewer generations");
  EXPECT_EQ(Slurp(linked + "/params.txt"), before);
  EXPECT_EQ(Codi("evolve --resume " + linked + " --generations 4").status, 0);
  EXPECT_NE(Slurp(linked + "/params.txt").find("generations 4\n"), std::string::npos);
}

TEST(Resume, TheSameWorldThroughAHardLinkIsGivenTwice) {
  const std::string d = Dir("hardlink");
  Write(d + "/a.world", Slurp(kWorld));
  std::filesystem::create_hard_link(d + "/a.world", d + "/b.world");
  ExpectError(
      Codi("evolve --world " + d + "/a.world --world " + d + "/b.world --out " + d + "/never"), 2,
      "is given twice", "hard link");
  ExpectError(Codi("evolve --worlds " + d + " --out " + d + "/never"), 2, "is given twice",
              "hard link in a folder");
  EXPECT_FALSE(Exists(d + "/never"));
}

TEST(Resume, OneCodiAtATimeInAFolder) {
  const std::string d = Dir("busy");
  const std::string run = d + "/run";
  // A run that goes on for minutes, killed at the end of the test.
  const std::string pid_file = d + "/pid";
  // (timeout stays its parent, so it ends by itself if the test does not get to kill it.)
  ASSERT_EQ(
      std::system(("timeout 120 sh -c 'echo $$ > " + pid_file + "; exec " + std::string(CODI_BIN) +
                   " evolve --population 50 --generations 100000 --keep-going --out " + run +
                   "' >/dev/null 2>&1 &")
                      .c_str()),
      0);
  for (int i = 0; i < 100 && !Exists(run + "/checkpoint"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(Exists(run + "/checkpoint"));
  ExpectError(Codi("evolve --population 4 --out " + run), 1, "in use by another codi (pid",
              "second --out");
  ExpectError(Codi("evolve --resume " + run), 1, "in use by another codi (pid", "second resume");
  const pid_t pid = std::stoi(Slurp(pid_file));
  ::kill(pid, SIGKILL);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  // The lock dies with its holder: the folder is free again (and holds the killed run).
  ExpectError(Codi("evolve --population 4 --out " + run), 2, "already holds a run", "after kill");
}

TEST(Sweep, AKilledSweepResumesToTheUninterruptedTable) {
  const std::string d = Dir("sweep");
  const std::string opts = " --population 30 --generations 10 --max-samples 2000 --trials 2 ";
  const Result whole = Codi("sweep --seeds 1-3" + opts + "--out " + d + "/whole");
  ASSERT_EQ(whole.status, 0) << whole.err;
  std::mt19937 rng(5);
  for (int attempt = 0; attempt < 3; ++attempt) {
    const std::string run = d + "/killed" + std::to_string(attempt);
    const int ms = 30 + static_cast<int>(rng() % 400);
    std::system(("timeout -s KILL " + std::to_string(ms / 1000.0) + " " + CODI_BIN +
                 " sweep --seeds 1-3" + opts + "--out " + run + " >/dev/null 2>&1")
                    .c_str());
    Result resumed = Codi("sweep --resume " + run);
    if (!Exists(run + "/sweep.txt")) {  // killed before it wrote its first files: start again
      resumed = Codi("sweep --seeds 1-3" + opts + "--out " + run);
    }
    ASSERT_EQ(resumed.status, 0) << resumed.err;
    EXPECT_EQ(Slurp(run + "/sweep.csv"), Slurp(d + "/whole/sweep.csv")) << ms << " ms";
    for (int s = 1; s <= 3; ++s) {
      const std::string g = "/seed" + std::to_string(s) + ".genome";
      EXPECT_EQ(Slurp(run + g), Slurp(d + "/whole" + g)) << ms << " ms";
    }
  }
  // A file as --out fails before the sweep runs; --resume takes no other option.
  Write(d + "/file", "x");
  const Result file = Codi("sweep --seeds 1-3" + opts + "--out " + d + "/file");
  ExpectError(file, 1, "is not a folder", "--out FILE");
  EXPECT_EQ(file.out, "");
  ExpectError(Codi("sweep --resume " + d + "/whole --population 4"), 2, "cannot be combined",
              "resume and options");
  ExpectError(Codi("sweep --seeds 1-3" + opts + "--out " + d + "/whole"), 2, "already holds a run",
              "twice");
  // Neither command starts in a folder that holds the other's run.
  ExpectError(Codi("evolve --population 4 --out " + d + "/whole"), 2, "already holds a run",
              "evolve on a sweep");
  ASSERT_EQ(
      Codi("evolve --population 4 --generations 1 --max-samples 20 --out " + d + "/run").status, 0);
  ExpectError(Codi("sweep --seeds 1-2 --out " + d + "/run"), 2, "already holds a run",
              "sweep on a run");
}

TEST(Analyze, TheLesionRunsMemoryIsBoundedBeforeItStarts) {
  const std::string d = Dir("analyze-memory");
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = Codi("analyze --genome " + kController +
                        " --robot --lesion --max-samples 10000000 --out " + d + "/out");
  ExpectError(r, 2, "--max-samples 10000000: the lesion run records", "lesion bound");
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(20));
  EXPECT_FALSE(Exists(d + "/out/network.json"));
}

TEST(Analyze, ALargeNetworkIsSummarizedAndGraphvizDiesWithCodi) {
  const std::string d = Dir("analyze-large");
  ASSERT_EQ(
      Codi("random-genome --size 24 24 24 --seed 3 --neuron-density 0.2 --out " + d + "/big.genome")
          .status,
      0);
  const Result r = Codi("analyze --genome " + d + "/big.genome --out " + d + "/out");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("network.svg not drawn"), std::string::npos) << r.out;
  EXPECT_TRUE(Exists(d + "/out/network.json"));
  EXPECT_FALSE(Exists(d + "/out/network.svg"));
  // With --draw, Graphviz runs for minutes: killing codi ends it too.
  const std::string pid_file = d + "/pid";
  ASSERT_EQ(
      std::system((std::string(CODI_BIN) + " analyze --draw --genome " + d + "/big.genome --out " +
                   d + "/drawn >/dev/null 2>&1 & echo $! > " + pid_file)
                      .c_str()),
      0);
  const std::string pid = std::to_string(std::stoi(Slurp(pid_file)));
  std::string child;  // the dot process whose parent is codi
  for (int i = 0; i < 400 && child.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    for (const auto& e : std::filesystem::directory_iterator("/proc")) {
      const std::string stat = Slurp(e.path().string() + "/stat");
      const std::size_t close = stat.rfind(')');
      if (close == std::string::npos || stat.find("(dot)") == std::string::npos) continue;
      const std::string rest = stat.substr(close + 2);  // "S PPID ..."
      if (rest.substr(2, rest.find(' ', 2) - 2) == pid) child = e.path().filename().string();
    }
  }
  ASSERT_FALSE(child.empty()) << "dot never started";
  ::kill(std::stoi(pid), SIGKILL);
  bool gone = false;
  for (int i = 0; i < 100 && !gone; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const std::string stat = Slurp("/proc/" + child + "/stat");
    gone = stat.empty() || stat.find(") Z ") != std::string::npos;
  }
  EXPECT_TRUE(gone) << "dot (pid " << child << ") outlived codi";
  EXPECT_FALSE(Exists(d + "/drawn/network.json"));
}

TEST(ExitCodes, CommandLineErrorsExitTwoWithOneStrictNumberParser) {
  const std::string scratch = Dir("exit-codes");  // where a command that wrongly ran would write
  const std::string w = " --world " + kWorld;
  const std::pair<std::string, std::string> cases[] = {
      {"evolve --population 10 --tournament 11", "tournament"},
      {"evolve --population 10 --elite 10", "elite"},
      {"evolve --population 4096 --trials 20", "65536"},
      {"evolve --random-worlds 1 --random-size-range 300:400", "2.5 x the widest corridor"},
      {"world --random --seed 1 --size-range 300:400 --out " + scratch + "/x.world",
       "2.5 x the widest corridor"},
      {"sense" + w + " --pose 0x1F4 125 0", "found '0x1F4'"},
      {"random-genome --size 5 5 5 --seed 1 --neuron-density 0x1p-1", "found '0x1p-1'"},
      {"world --random --seed 1 --width-range 0xb4:300 --out " + scratch + "/x.world",
       "found '0xb4'"},
      {"evolve --density 0x0.2", "found '0x0.2'"},
      {"random-genome --size +5 5 5 --seed 1", "found '+5'"},
      {"drive" + w + " --speeds 1 1 --steps +2", "found '+2'"},
      {"random-genome --size 5 5 5 --seed +1", "found '+1'"},
      {"render --genome " + kGenome + " --slab 0:10 --out " + scratch + "/c.svg", "z layers 0..4"},
  };
  for (const auto& [args, words] : cases) ExpectError(Codi(args), 2, words, args);
  EXPECT_TRUE(std::filesystem::is_empty(scratch));
  // The smallest positive double is a number (the pose is then against the wall: exit 1).
  const Result tiny = Codi("sense" + w + " --pose 4.9e-324 125 0");
  EXPECT_EQ(tiny.err.find("expected"), std::string::npos) << tiny.err;
  // A newline in a path is printed escaped: the message stays one line.
  ExpectError(Codi(kGenomeArgs + " --out \"$(printf '" + TempDir() + "/no\\nsuch/x')\""), 1,
              "no\\nsuch", "newline");
  // Whatever the message, it stays on one line.
  const std::string odd = TempDir() + "/odd\nname.genome";
  Write(odd, "codi-genome 1\nsize 0 0 0\n");
  ExpectError(Codi("run --genome \"$(printf '" + TempDir() + "/odd\\nname.genome')\""), 1,
              "odd\\nname.genome:2:", "newline in a file's name");
  // evaluate's help lists --world once.
  const std::string help = Codi("evaluate --help").out;
  EXPECT_NE(help.find("\n  --world W "), std::string::npos) << help;
  EXPECT_EQ(help.find("\n  --world W "), help.rfind("\n  --world W ")) << help;
}

TEST(ExitCodes, AFailedWriteSaysWhy) {
  const std::string d = Dir("write-why");
  std::filesystem::create_directories(d + "/out");
  std::filesystem::create_symlink("/dev/full", d + "/out/steps.csv");
  const Result r =
      Codi("replay --genome " + kController + " --max-samples 200 --out " + d + "/out");
  ExpectError(r, 1, "No space left on device", "replay on a full device");
  EXPECT_FALSE(Exists(d + "/out/trajectory.svg"));
}

TEST(NoResultOnError, AFailingCommandLeavesNoneOfItsFiles) {
  const std::string d = Dir("no-result");
  // world: the picture's path is a folder, so neither file is written.
  ExpectError(Codi("world --random --seed 1 --out " + d + "/b.world --svg " + d), 1, "is a folder",
              "world --svg DIR");
  EXPECT_FALSE(Exists(d + "/b.world"));
  // drive: the same, before any step is printed.
  const Result drive = Codi("drive --world " + kWorld + " --speeds 5 5 --svg " + d);
  ExpectError(drive, 1, "is a folder", "drive --svg DIR");
  EXPECT_EQ(drive.out, "");
  // analyze: one output on a full device, and none of the others appears.
  std::filesystem::create_directories(d + "/analyze");
  std::filesystem::create_symlink("/dev/full", d + "/analyze/network.dot");
  ExpectError(Codi("analyze --genome " + kController + " --robot --out " + d + "/analyze"), 1,
              "No space left on device", "analyze on a full device");
  EXPECT_FALSE(Exists(d + "/analyze/network.json"));
  EXPECT_FALSE(Exists(d + "/analyze/network.svg"));
}

TEST(Worlds, ALoopMustGoRoundAnIslandTheRobotCannotReach) {
  const std::string d = Dir("degenerate");
  const std::string head = "codi-world 1\nsize 1000 1000\n";
  const std::pair<std::string, std::string> worlds[] = {
      {"centre-at-start", head + "start 500 500 0\ncentre 500 500\n"},
      {"empty-room", head + "start 300 500 0\ncentre 500 500\n"},
  };
  for (const auto& [name, text] : worlds) {
    const std::string w = d + "/" + name + ".world";
    Write(w, text);
    const Result check = Codi("world --check " + w);
    EXPECT_EQ(check.status, 1) << name;
    EXPECT_NE(check.out.find("no loop"), std::string::npos) << name << check.out;
    ExpectError(Codi("evolve --world " + w + " --out " + d + "/never"), 1, "no loop", name);
    ExpectError(Codi("evaluate --genome " + kController + " --world " + w), 1, "no loop", name);
  }
  // The bundled worlds all keep their loop.
  for (const auto& e : std::filesystem::recursive_directory_iterator(kSource + "/worlds")) {
    if (e.path().extension() != ".world") continue;
    EXPECT_EQ(Codi("world --check " + e.path().string()).status, 0) << e.path();
  }
}

}  // namespace
