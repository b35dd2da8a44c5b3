// Every subcommand on fuzzed files and paths, in a scratch folder: inputs that are damaged
// copies of good files, FIFOs, folders, devices, links that loop or dangle; outputs that are
// folders, missing folders, full devices or FIFOs without a reader. Whatever the case, codi
// ends (no hang) with status 0, 1 or 2, and when it fails it prints one line and leaves no new
// file in the scratch folder but its own lock.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "tests/run_program.h"

namespace {

namespace fs = std::filesystem;
using codi::test_support::Result;
using codi::test_support::Slurp;
using codi::test_support::TempDir;

const std::string kSource = CODI_SOURCE_DIR;

// Every file and folder under dir, recursively, by path.
std::set<std::string> Listing(const std::string& dir) {
  std::set<std::string> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    out.insert(it->path().string());
  }
  return out;
}

// A damaged copy of text: cut short, bytes replaced, lines repeated or dropped.
std::string Damaged(const std::string& text, std::mt19937& rng) {
  std::string s = text;
  switch (rng() % 5) {
    case 0:
      s.resize(rng() % (s.size() + 1));
      break;
    case 1:
      for (int k = 0; k < 1 + static_cast<int>(rng() % 4) && !s.empty(); ++k) {
        s[rng() % s.size()] = static_cast<char>(rng() % 256);
      }
      break;
    case 2: {
      const std::size_t at = s.find('\n', rng() % (s.size() + 1));
      if (at != std::string::npos) s.insert(at + 1, s.substr(0, at + 1));
      break;
    }
    case 3: {
      const std::size_t a = s.find('\n', rng() % (s.size() + 1));
      const std::size_t b = a == std::string::npos ? a : s.find('\n', a + 1);
      if (b != std::string::npos) s.erase(a + 1, b - a);
      break;
    }
    default:
      for (char& c : s) {
        if (c >= '0' && c <= '9' && rng() % 8 == 0) c = static_cast<char>('0' + rng() % 10);
      }
  }
  return s;
}

struct Scratch {
  std::string dir;
  std::mt19937 rng;

  // An input path: a damaged copy of good, or something that is not a regular file.
  std::string Input(const std::string& good, const std::string& name) {
    const std::string p = dir + "/" + name;
    switch (rng() % 8) {
      case 0:
        ::mkfifo(p.c_str(), 0644);
        break;
      case 1:
        fs::create_directories(p);
        break;
      case 2:
        fs::create_symlink("/dev/zero", p);
        break;
      case 3:
        fs::create_symlink(name, p);  // a link to itself
        break;
      case 4:
        break;  // missing
      default:
        std::ofstream(p, std::ios::binary) << Damaged(Slurp(good), rng);
    }
    return p;
  }

  // An output path: a plain new file, or one that cannot be written.
  std::string Output(const std::string& name) {
    const std::string p = dir + "/" + name;
    switch (rng() % 6) {
      case 0:
        fs::create_directories(p);
        break;
      case 1:
        return dir + "/missing/" + name;
      case 2:
        ::mkfifo(p.c_str(), 0644);
        break;
      case 3:
        fs::create_symlink("/dev/full", p);
        break;
      default:
        break;
    }
    return p;
  }
};

TEST(CommandFiles, EveryCommandEndsCleanlyOnFuzzedFilesAndPaths) {
  const std::string genome = kSource + "/examples/seed7-5x5x5.genome";
  const std::string inject = kSource + "/examples/seed7-5x5x5.inject";
  const std::string controller = kSource + "/examples/controller-seed1.genome";
  const std::string world = kSource + "/worlds/default.world";
  const std::string clamp = kSource + "/tests/fuzz/seeds/clamp/small.clamp";
  // A good run folder whose files the resume cases damage.
  const std::string good_run = TempDir() + "/fuzz-good-run";
  fs::remove_all(good_run);
  ASSERT_EQ(
      codi::test_support::RunProgram(
          CODI_BIN, "evolve --population 4 --generations 2 --max-samples 30 --out " + good_run)
          .status,
      0);
  const std::string params = good_run + "/params.txt";
  std::mt19937 rng(2026);
  int failures = 0, cases = 0;
  for (int round = 0; round < 20; ++round) {
    for (int command = 0; command < 12; ++command, ++cases) {
      Scratch s{TempDir() + "/fuzz-" + std::to_string(cases), std::mt19937(rng())};
      fs::remove_all(s.dir);
      fs::create_directories(s.dir);
      std::string args;
      switch (command) {
        case 0:
          args = "run --genome " + s.Input(genome, "g") + " --inject " + s.Input(inject, "i") +
                 " --clamp " + s.Input(clamp, "c") + " --signal 20 --dump " + s.Output("d");
          break;
        case 1:
          args = "random-genome --size 5 5 5 --seed 3 --out " + s.Output("g");
          break;
        case 2:
          args = "sense --world " + s.Input(world, "w") + " --pose 500 125 0";
          break;
        case 3:
          args = "drive --world " + s.Input(world, "w") + " --speeds 5 4 --steps 30 --svg " +
                 s.Output("p.svg");
          break;
        case 4:
          args = "world --random --seed 4 --out " + s.Output("w.world") + " --svg " +
                 s.Output("w.svg");
          break;
        case 5:
          args = "world --check " + s.Input(world, "w");
          break;
        case 6: {
          const std::string run = s.dir + "/run";
          fs::copy(good_run, run);
          fs::remove(run + "/codi.lock");
          const std::string cp = s.Input(good_run + "/checkpoint", "cp");
          fs::remove(run + "/checkpoint");
          if (fs::exists(fs::symlink_status(cp))) fs::rename(cp, run + "/checkpoint");
          args = "evolve --resume " + run + " --generations 3";
          break;
        }
        case 7:
          args = "replay --genome " + s.Input(controller, "g") + " --params " +
                 s.Input(params, "p") + " --max-samples 60 --out " + s.Output("r");
          break;
        case 8:
          args = "evaluate --genome " + s.Input(controller, "g") + " --world " +
                 s.Input(world, "w") + " --trials 1 --max-samples 60";
          break;
        case 9:
          args = "analyze --genome " + s.Input(controller, "g") + " --robot --out " + s.Output("a");
          break;
        case 10:
          args = "regress --genome " + s.Input(genome, "g") + " --inject " + s.Input(inject, "i") +
                 " --clamp " + s.Input(clamp, "c") + " --steps 12 --out " + s.Output("r");
          break;
        default:
          args = "render --genome " + s.Input(genome, "g") + " --out " + s.Output("c.svg");
      }
      const std::set<std::string> before = Listing(s.dir);
      const Result r = codi::test_support::RunProgram("timeout 30 " + std::string(CODI_BIN), args);
      SCOPED_TRACE(args);
      ASSERT_TRUE(r.status == 0 || r.status == 1 || r.status == 2) << r.status << "\n" << r.err;
      if (r.status == 0) continue;
      // world --check answers a world without a loop with status 1 on standard output.
      if (command == 5 && r.status == 1 && r.err.empty() &&
          r.out.find("no loop") != std::string::npos) {
        continue;
      }
      ++failures;
      // run prints its summary only after success, so a failure is the one error line.
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1)
          << "status " << r.status << ": " << r.err << r.out;
      EXPECT_EQ(r.err.rfind("codi ", 0), 0u) << r.err;
      for (const std::string& p : Listing(s.dir)) {
        const bool own = fs::path(p).filename() == "codi.lock";
        EXPECT_TRUE(before.count(p) || own) << "left " << p << " after: " << r.err;
      }
    }
  }
  // The cases mix failures and successes, so both paths are exercised.
  EXPECT_GT(failures, cases / 3);
  EXPECT_LT(failures, cases);
}

}  // namespace
