// Lock-step: the reference and verilator engines on random genomes, the whole state compared
// after every step; a failure names the first differing cell.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "format/random_genome.h"
#include "format/rtl_host_interface.h"
#include "sim/engine.h"
#include "sim/engine_factory.h"
#include "sim/verilator_engine.h"
#include "tests/engine_compare.h"

namespace codi {
namespace {

struct Case {
  Size size;
  Dendrite dendrite;
  int threshold;
  std::uint64_t seed;
  int signal_steps;
};

class LockstepTest : public ::testing::TestWithParam<Case> {};

TEST_P(LockstepTest, ReferenceAndVerilatorAgreeOnEveryStep) {
  const Case& c = GetParam();
  MachineParams p;
  p.size = c.size;
  p.threshold = c.threshold;
  p.dendrite = c.dendrite;
  auto ref = MakeEngine("reference", p);
  auto rtl = MakeEngine("verilator", p);
  SplitMix64 rng(c.seed * 7919 + 1);
  const double density = 0.02 + 0.3 * rng.uniform();
  const Genome g = RandomGenome(c.size, c.seed, density);
  ref->Load(g);
  rtl->Load(g);
  ASSERT_TRUE(SameLanes(*ref, *rtl, "after load"));
  ASSERT_TRUE(GrowInLockstep(*ref, *rtl));
  const int n = c.size.cells();
  for (int step = 0; step < c.signal_steps; ++step) {
    std::vector<int> inject;
    const int count = static_cast<int>(rng.below(4)) == 0 ? 0 : static_cast<int>(rng.below(6));
    for (int k = 0; k < count; ++k)
      inject.push_back(static_cast<int>(rng.below(static_cast<std::uint32_t>(n))));
    if (rng.below(8) == 0) {  // new clamp bits, or none
      std::vector<int> clamp;
      const int clamped = rng.below(2) == 0 ? 0 : static_cast<int>(rng.below(10));
      for (int k = 0; k < clamped; ++k)
        clamp.push_back(static_cast<int>(rng.below(static_cast<std::uint32_t>(n))));
      ref->SetClamp(clamp);
      rtl->SetClamp(clamp);
    }
    ref->Signal(inject);
    rtl->Signal(inject);
    ASSERT_TRUE(SameLanes(*ref, *rtl, "after signaling step " + std::to_string(step)));
  }
}

// Every size the build made a model of (CODI_VERILATOR_SIZES): small ones with every dendrite
// mode and several thresholds, large ones (over 4096 cells) with two cases of fewer steps.
std::vector<Case> Cases() {
  std::vector<Case> out;
  std::uint64_t seed = 1;
  for (const Size& s : VerilatorSizes()) {
    if (s.cells() > 4096) {
      out.push_back({s, Dendrite::kXor, 2, seed++, 12});
      out.push_back({s, Dendrite::kOr, 0, seed++, 12});
      continue;
    }
    for (Dendrite d : {Dendrite::kXor, Dendrite::kOr}) {
      for (int t : {0, 2, 6}) {
        for (int rep = 0; rep < 2; ++rep) out.push_back({s, d, t, seed++, 60});
      }
    }
  }
  return out;
}

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  const Case& c = info.param;
  return std::to_string(c.size.x) + "x" + std::to_string(c.size.y) + "x" +
         std::to_string(c.size.z) + (c.dendrite == Dendrite::kXor ? "Xor" : "Or") + "T" +
         std::to_string(c.threshold) + "Seed" + std::to_string(c.seed);
}

INSTANTIATE_TEST_SUITE_P(RandomGenomes, LockstepTest, ::testing::ValuesIn(Cases()), CaseName);

// The RTL with every register random at power-up (Verilator --x-initial unique, seeded), after
// its reset and the host's gene writes, against the reference: nothing may depend on a
// register the host neither resets nor writes (the genes of the cells past the grid's end in
// the last word once made phantom neurons that grew into the grid).
struct PowerUpCase {
  Size size;
  Dendrite dendrite;
  std::uint32_t seed;
};

class PowerUpTest : public ::testing::TestWithParam<PowerUpCase> {};

TEST_P(PowerUpTest, RandomPowerUpAgreesWithReferenceOnEveryStep) {
  const PowerUpCase& c = GetParam();
  MachineParams p;
  p.size = c.size;
  p.dendrite = c.dendrite;
  p.threshold = static_cast<int>(c.seed % 7);
  EngineOptions o;
  o.power_up_seed = c.seed;
  auto ref = MakeEngine("reference", p);
  auto rtl = MakeEngine("verilator", p, o);
  SplitMix64 rng(c.seed * 31 + 7);
  const Genome g = RandomGenome(c.size, c.seed, 0.05 + 0.2 * rng.uniform());
  ref->Load(g);
  rtl->Load(g);
  ASSERT_TRUE(SameLanes(*ref, *rtl, "after load"));
  ASSERT_TRUE(GrowInLockstep(*ref, *rtl));
  const int n = c.size.cells();
  for (int step = 0; step < 40; ++step) {
    std::vector<int> inject;
    for (int k = static_cast<int>(rng.below(5)); k > 0; --k) {
      inject.push_back(static_cast<int>(rng.below(static_cast<std::uint32_t>(n))));
    }
    if (step == 20) {
      const std::vector<int> clamp = {static_cast<int>(rng.below(static_cast<std::uint32_t>(n)))};
      ref->SetClamp(clamp);
      rtl->SetClamp(clamp);
    }
    ref->Signal(inject);
    rtl->Signal(inject);
    ASSERT_TRUE(SameLanes(*ref, *rtl, "after signaling step " + std::to_string(step)));
  }
}

std::vector<PowerUpCase> PowerUpCases() {
  std::vector<PowerUpCase> out;
  std::uint32_t seed = 1;
  for (const Size& s : VerilatorPowerUpSizes()) {
    for (Dendrite d : {Dendrite::kXor, Dendrite::kOr}) {
      for (int rep = 0; rep < 4; ++rep) out.push_back({s, d, seed++});
    }
  }
  return out;
}

std::string PowerUpName(const ::testing::TestParamInfo<PowerUpCase>& param) {
  const PowerUpCase& c = param.param;
  return std::to_string(c.size.x) + "x" + std::to_string(c.size.y) + "x" +
         std::to_string(c.size.z) + (c.dendrite == Dendrite::kXor ? "Xor" : "Or") + "Seed" +
         std::to_string(c.seed);
}

INSTANTIATE_TEST_SUITE_P(Seeds, PowerUpTest, ::testing::ValuesIn(PowerUpCases()), PowerUpName);

TEST(VerilatorEngine, UnbuiltSizeIsRejectedWithTheSizesBuilt) {
  MachineParams p;
  p.size = Size{6, 6, 6};
  try {
    MakeEngine("verilator", p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("no model of size 6x6x6"), std::string::npos) << msg;
    for (const Size& s : VerilatorSizes()) EXPECT_NE(msg.find(s.str()), std::string::npos) << msg;
  }
}

// Threads of this process, from /proc.
int ThreadCount() {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator("/proc/self/task"))
    n += !e.path().empty();
  return n;
}

TEST(VerilatorEngine, ABatchStartsNoThreads) {
  // A model's context left at its default starts (cores - 1) idle worker threads: 64 lanes on
  // a 2-core machine made 64 threads, 4096 x 8 lanes exhausted the process table.
  MachineParams p;
  p.size = VerilatorSizes().front();
  EngineOptions o;
  o.lanes = 64;
  const int before = ThreadCount();
  auto e = MakeEngine("verilator", p, o);
  e->Load(RandomGenome(p.size, 3, 0.2));
  e->Grow();
  EXPECT_EQ(ThreadCount(), before);
}

TEST(SingleMachineEngine, PerLaneCallsTakeExactlyOneLane) {
  MachineParams p;
  p.size = {3, 3, 3};
  for (const char* name : {"reference", "verilator"}) {
    if (std::string(name) == "verilator") p.size = VerilatorSizes().front();
    auto e = MakeEngine(name, p);
    EXPECT_EQ(e->lanes(), 1);
    const Genome g = RandomGenome(p.size, 1, 0.2);
    EXPECT_THROW(e->LoadLanes({g, g}), std::invalid_argument) << name;
    EXPECT_THROW(e->SignalLanes(LaneInject(2), 1), std::invalid_argument) << name;
    EXPECT_THROW(e->LaneCell(1, 0), std::out_of_range) << name;
    e->LoadLanes({g});
    EXPECT_EQ(e->LaneCell(0, 0), e->Cell(0));
  }
}

}  // namespace
}  // namespace codi

// The host interface's C++ constants are the RTL's own: every localparam OP_* of
// rtl/codi_defs.vh, by name and value, and no other.
TEST(RtlHostInterface, OpcodesAreTheRtlsOwn) {
  std::ifstream in(std::string(CODI_SOURCE_DIR) + "/rtl/codi_defs.vh");
  std::stringstream text;
  text << in.rdbuf();
  const std::regex op(R"(localparam \[2:0\] OP_([A-Z]+) = 3'd([0-9]+);)");
  const std::map<std::string, int> cpp = {
      {"NOP", codi::rtl::kOpNop},       {"GENE", codi::rtl::kOpGene},
      {"INJECT", codi::rtl::kOpInject}, {"CONFIG", codi::rtl::kOpConfig},
      {"LOAD", codi::rtl::kOpLoad},     {"GROW", codi::rtl::kOpGrow},
      {"SIGNAL", codi::rtl::kOpSignal}, {"CLAMP", codi::rtl::kOpClamp},
  };
  std::map<std::string, int> rtl;
  const std::string s = text.str();
  for (auto it = std::sregex_iterator(s.begin(), s.end(), op); it != std::sregex_iterator(); ++it) {
    rtl[(*it)[1].str()] = std::stoi((*it)[2].str());
  }
  EXPECT_EQ(rtl, cpp);
}
