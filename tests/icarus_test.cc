// The RTL under a second simulator: Icarus Verilog runs rtl/sim/codi_tb.v (the machine driven
// through its host interface only) on random genomes, inject and clamp schedules, and its state
// dump must equal the reference engine's, byte for byte. Verilator-specific behaviour (its X
// handling, its ordering of always @* blocks) then cannot hide a bug. Built with
// CODI_GATE_LEVEL, the same cases run the gate-level netlists of Yosys' generic synth and of
// synth_ice40 (iCE40 cells, Yosys' own simulation models), compiled by the ctest fixture
// rtl.gates.* into CODI_GATES_DIR: synthesis changes nothing, the simulation-only array padding
// included.
#include "host/regress/icarus.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "common/files.h"
#include "format/cell.h"
#include "format/random_genome.h"
#include "format/text_format.h"
#include "sim/engine.h"
#include "sim/engine_factory.h"

namespace codi {
namespace {

const std::string kDir = testing::TempDir() + "codi-icarus-" + std::to_string(::getpid());

#ifndef CODI_GATE_LEVEL
// The testbench compiled for a size and tiling (once each).
std::string Testbench(const Size& s, int tile_words) {
  static std::map<std::string, std::string> built;
  const std::string key = s.str() + "_t" + std::to_string(tile_words);
  auto it = built.find(key);
  if (it != built.end()) return it->second;
  std::filesystem::create_directories(kDir);
  const std::string out = kDir + "/tb_" + key + ".vvp";
  EXPECT_NO_THROW(CompileRtlTestbench(s, tile_words, out)) << key;
  built[key] = out;
  return out;
}
#endif

struct Case {
  std::string flow;  // "rtl", or the netlist's: "synth", "synth_ice40"
  Size size;
  Dendrite dendrite;
  int threshold;
  std::uint64_t seed;
  int steps;
  int tile_words = 0;  // the RTL's TileWords (the netlists are built of one-word tiles)
};

class IcarusTest : public ::testing::TestWithParam<Case> {};

TEST_P(IcarusTest, StateDumpEqualsTheReferenceEngines) {
  const Case& c = GetParam();
#ifdef CODI_GATE_LEVEL
  const std::string vvp = std::string(CODI_GATES_DIR) + "/" + c.flow + "_" + c.size.str() + ".vvp";
#else
  const std::string vvp = Testbench(c.size, c.tile_words);
#endif
  SplitMix64 rng(c.seed * 977 + 5);
  const Genome g = RandomGenome(c.size, c.seed, 0.05 + 0.25 * rng.uniform());
  const int n = c.size.cells();
  std::map<int, std::vector<int>> schedule;
  std::string pairs;
  for (int step = 0; step < c.steps; ++step) {
    for (int k = static_cast<int>(rng.below(4)); k > 0; --k) {
      const int cell = static_cast<int>(rng.below(static_cast<std::uint32_t>(n)));
      schedule[step].push_back(cell);
      pairs += std::to_string(step) + " " + std::to_string(cell) + "\n";
    }
  }
  MachineParams p;
  p.size = c.size;
  p.threshold = c.threshold;
  p.dendrite = c.dendrite;
  auto ref = MakeEngine("reference", p);
  ref->Load(g);
  while (ref->Grow()) {
  }
  // Clamps: at a few steps the clamp set becomes some of the grown neurons (or none).
  std::vector<int> neurons;
  for (int i = 0; i < n; ++i) {
    if (CellTypeOf(ref->Cell(i)) == kNeuron) neurons.push_back(i);
  }
  std::map<int, std::vector<int>> clamps;
  std::string clamp_lines;
  for (int step = 0; step < c.steps && !neurons.empty(); ++step) {
    if (rng.below(6) != 0) continue;
    std::vector<int>& set = clamps[step];
    for (int k = static_cast<int>(rng.below(4)); k > 0; --k) {
      set.push_back(neurons[rng.below(static_cast<std::uint32_t>(neurons.size()))]);
      clamp_lines += std::to_string(step) + " " + std::to_string(set.back()) + "\n";
    }
    if (set.empty()) clamp_lines += std::to_string(step) + " -1\n";
  }
  for (int step = 0; step < c.steps; ++step) {
    auto it = clamps.find(step);
    if (it != clamps.end()) ref->SetClamp(it->second);
    ref->Signal(schedule[step]);
  }
  const std::string want = FormatStateDump({c.size, ref->Dump()});

  std::filesystem::create_directories(kDir);
  const std::string base =
      kDir + "/case" + std::to_string(c.seed) + "_" + c.flow + "_" + c.size.str();
  WriteFileAtomic(base + ".genome", FormatGenome(g));
  WriteFileAtomic(base + ".pairs", pairs);
  WriteFileAtomic(base + ".clamps", clamp_lines);
  const std::string cmd = std::string("'") + CODI_VVP + "' -n '" + vvp + "' +genome=" + base +
                          ".genome +inject=" + base + ".pairs +clamp=" + base +
                          ".clamps +signal=" + std::to_string(c.steps) +
                          " +threshold=" + std::to_string(c.threshold) +
                          " +dendrite=" + (c.dendrite == Dendrite::kOr ? "1" : "0") +
                          " +dump=" + base + ".state >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  EXPECT_EQ(ReadTextFile(base + ".state"), want) << cmd;
}

std::vector<Case> Cases() {
  std::vector<Case> out;
  std::uint64_t seed = 1;
#ifdef CODI_GATE_LEVEL
  // The netlists' size: the ctest fixtures', 5x5x5; or CODI_GATE_SIZE (scripts/gates.sh).
  // Every case of both flows, with the same seeds at every size.
  Size size{5, 5, 5};
  if (const char* env = std::getenv("CODI_GATE_SIZE")) {
    std::istringstream in(env);
    char x1 = 0, x2 = 0;
    in >> size.x >> x1 >> size.y >> x2 >> size.z;
  }
  for (const char* flow : {"synth", "synth_ice40"}) {
    for (Dendrite d : {Dendrite::kXor, Dendrite::kOr}) {
      for (int t : {0, 2, 6}) out.push_back({flow, size, d, t, seed++, 24});
    }
  }
#else
  for (const Size& s : {Size{1, 1, 1}, Size{5, 5, 5}, Size{7, 3, 5}, Size{8, 8, 8}}) {
    for (Dendrite d : {Dendrite::kXor, Dendrite::kOr}) {
      // threshold 2 runs the machine as one-word tiles (where it has more than one word), the
      // others as one tile
      for (int t : {0, 2, 6}) {
        const int tile_words = t == 2 && s.cells() > 64 ? 1 : 0;
        out.push_back({"rtl", s, d, t, seed++, s.cells() > 200 ? 24 : 40, tile_words});
      }
    }
  }
#endif
  return out;
}

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  const Case& c = info.param;
  return (c.flow == "rtl"     ? std::string()
          : c.flow == "synth" ? std::string("Gates")
                              : std::string("Ice40")) +
         std::to_string(c.size.x) + "x" + std::to_string(c.size.y) + "x" +
         std::to_string(c.size.z) + (c.dendrite == Dendrite::kXor ? "Xor" : "Or") + "T" +
         std::to_string(c.threshold) + (c.tile_words != 0 ? "Tiles" : "");
}

INSTANTIATE_TEST_SUITE_P(RandomCases, IcarusTest, ::testing::ValuesIn(Cases()), CaseName);

}  // namespace
}  // namespace codi
