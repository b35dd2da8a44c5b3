// Lock-step: the reference and verilator engines on random genomes, the whole state compared
// after every step; a failure names the first differing cell.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "format/random_genome.h"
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
    ref->Signal(inject);
    rtl->Signal(inject);
    ASSERT_TRUE(SameLanes(*ref, *rtl, "after signaling step " + std::to_string(step)));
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
