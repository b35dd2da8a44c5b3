// Lock-step: the reference and verilator engines on random genomes, the whole state compared
// after every step; a failure names the first differing cell.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "host/random_genome.h"
#include "sim/engine.h"
#include "sim/verilator_engine.h"

namespace codi {
namespace {

std::string Describe(CellWord w) {
  std::ostringstream s;
  s << CellTypeName(CellTypeOf(w)) << " gate " << CellGateOf(w) << " sig " << CellSigOf(w)
    << " acc " << CellAccOf(w);
  return s.str();
}

::testing::AssertionResult SameState(const Engine& a, const Engine& b, const std::string& when) {
  const std::vector<CellWord> da = a.Dump(), db = b.Dump();
  const Size& s = a.params().size;
  for (std::size_t i = 0; i < da.size(); ++i) {
    if (da[i] != db[i]) {
      const int c = static_cast<int>(i);
      return ::testing::AssertionFailure()
             << when << ": first difference at cell " << c << " (" << c % s.x << ","
             << (c / s.x) % s.y << "," << c / (s.x * s.y) << "): " << a.name() << " "
             << Describe(da[i]) << ", " << b.name() << " " << Describe(db[i]);
    }
  }
  return ::testing::AssertionSuccess();
}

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
  ASSERT_TRUE(SameState(*ref, *rtl, "after load"));
  int steps = 0;
  bool changed = true;
  while (changed) {
    changed = ref->Grow();
    ASSERT_EQ(rtl->Grow(), changed) << "growth step " << steps;
    ASSERT_TRUE(SameState(*ref, *rtl, "after growth step " + std::to_string(steps)));
    ASSERT_LE(++steps, c.size.cells() + 1);
  }
  const int n = c.size.cells();
  for (int step = 0; step < c.signal_steps; ++step) {
    std::vector<int> inject;
    const int count = static_cast<int>(rng.below(4)) == 0 ? 0 : static_cast<int>(rng.below(6));
    for (int k = 0; k < count; ++k)
      inject.push_back(static_cast<int>(rng.below(static_cast<std::uint32_t>(n))));
    ref->Signal(inject);
    rtl->Signal(inject);
    ASSERT_TRUE(SameState(*ref, *rtl, "after signaling step " + std::to_string(step)));
  }
}

std::vector<Case> Cases() {
  std::vector<Case> out;
  const Size small[] = {{1, 1, 1}, {5, 5, 5}, {7, 3, 5}, {8, 8, 8}};
  std::uint64_t seed = 1;
  for (const Size& s : small) {
    for (Dendrite d : {Dendrite::kXor, Dendrite::kOr}) {
      for (int t : {0, 2, 6}) {
        for (int rep = 0; rep < 2; ++rep) out.push_back({s, d, t, seed++, 60});
      }
    }
  }
  out.push_back({{24, 24, 24}, Dendrite::kXor, 2, seed++, 12});
  out.push_back({{24, 24, 24}, Dendrite::kOr, 0, seed++, 12});
  return out;
}

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  const Case& c = info.param;
  return std::to_string(c.size.x) + "x" + std::to_string(c.size.y) + "x" +
         std::to_string(c.size.z) + (c.dendrite == Dendrite::kXor ? "Xor" : "Or") + "T" +
         std::to_string(c.threshold) + "Seed" + std::to_string(c.seed);
}

INSTANTIATE_TEST_SUITE_P(RandomGenomes, LockstepTest, ::testing::ValuesIn(Cases()), CaseName);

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

}  // namespace
}  // namespace codi
