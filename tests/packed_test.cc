// The packed engine in lock-step with the reference (and the verilator) engine: a different
// random genome in every lane of one batch, random inject schedules per lane, the state of every
// lane compared after every growth and signaling step, for each kernel this CPU runs.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "format/random_genome.h"
#include "sim/engine.h"
#include "sim/engine_factory.h"
#include "sim/packed_engine.h"
#include "sim/verilator_engine.h"
#include "tests/engine_compare.h"

namespace codi {
namespace {

struct Case {
  std::string isa;
  int lanes;
  int threads;
  Size size;
  Dendrite dendrite;
  int threshold;
  std::uint64_t seed;
  int signal_steps;
};

// Runs both engines from the same genomes and injects, comparing after every step.
void RunLockstep(const Case& c, const std::string& oracle) {
  MachineParams p;
  p.size = c.size;
  p.threshold = c.threshold;
  p.dendrite = c.dendrite;
  EngineOptions po;
  po.lanes = c.lanes;
  po.threads = c.threads;
  po.isa = c.isa;
  EngineOptions ro;
  ro.lanes = c.lanes;
  auto packed = MakeEngine("packed", p, po);
  auto ref = MakeEngine(oracle, p, ro);
  ASSERT_EQ(PackedIsaOf(*packed), c.isa);
  SplitMix64 rng(c.seed * 104729 + 3);
  std::vector<Genome> genomes;
  for (int l = 0; l < c.lanes; ++l) {
    const double density = 0.02 + 0.3 * rng.uniform();
    genomes.push_back(RandomGenome(c.size, c.seed * 1000 + static_cast<std::uint64_t>(l), density));
  }
  packed->LoadLanes(genomes);
  ref->LoadLanes(genomes);
  ASSERT_TRUE(SameLanes(*ref, *packed, "after load"));
  ASSERT_TRUE(GrowInLockstep(*ref, *packed));
  const int n = c.size.cells();
  for (int step = 0; step < c.signal_steps;) {
    LaneInject inject(static_cast<std::size_t>(c.lanes));
    for (std::vector<int>& cells : inject) {
      const int count = rng.below(3) == 0 ? 0 : static_cast<int>(rng.below(5));
      for (int k = 0; k < count; ++k) {
        cells.push_back(static_cast<int>(rng.below(static_cast<std::uint32_t>(n))));
      }
    }
    if (rng.below(6) == 0) {  // new clamp bits: a few cells per lane, or none
      LaneInject clamp(static_cast<std::size_t>(c.lanes));
      for (std::vector<int>& cells : clamp) {
        const int count = rng.below(2) == 0 ? 0 : static_cast<int>(rng.below(8));
        for (int k = 0; k < count; ++k) {
          cells.push_back(static_cast<int>(rng.below(static_cast<std::uint32_t>(n))));
        }
      }
      ref->SetClampLanes(clamp);
      packed->SetClampLanes(clamp);
    }
    const int repeat = 1 + static_cast<int>(rng.below(3));  // the host's settle steps
    ref->SignalLanes(inject, repeat);
    if (rng.below(2) == 0) {
      packed->SignalLanes(inject, repeat);
    } else {  // the same bits as lane masks per cell
      const std::size_t words = static_cast<std::size_t>((c.lanes + 63) / 64);
      CellLanes masked;
      for (int cell = 0; cell < n; ++cell) {
        std::vector<std::uint64_t> m(words, 0);
        bool any = false;
        for (int l = 0; l < c.lanes; ++l) {
          for (int i : inject[static_cast<std::size_t>(l)]) {
            if (i == cell) {
              m[static_cast<std::size_t>(l / 64)] |= std::uint64_t{1} << (l % 64);
              any = true;
            }
          }
        }
        if (any) {
          masked.cells.push_back(cell);
          masked.masks.insert(masked.masks.end(), m.begin(), m.end());
        }
      }
      packed->SignalMasked(masked, repeat);
    }
    {
      const int cell = static_cast<int>(rng.below(static_cast<std::uint32_t>(n)));
      std::vector<CellWord> all;
      packed->CellInLanes(cell, &all);
      for (int l = 0; l < c.lanes; ++l) {
        ASSERT_EQ(all[static_cast<std::size_t>(l)], ref->LaneCell(l, cell)) << "lane " << l;
      }
    }
    step += repeat;
    ASSERT_TRUE(SameLanes(*ref, *packed, "after signaling step " + std::to_string(step)));
    if (rng.below(4) == 0) {
      ref->SignalSteps(1);
      packed->SignalSteps(1);
      ++step;
      ASSERT_TRUE(SameLanes(*ref, *packed, "after signaling step " + std::to_string(step)));
    }
  }
}

class PackedLockstep : public ::testing::TestWithParam<Case> {};

TEST_P(PackedLockstep, AgreesWithReferenceInEveryLaneOnEveryStep) {
  RunLockstep(GetParam(), "reference");
}

std::vector<Case> Cases() {
  std::vector<Case> out;
  std::uint64_t seed = 1;
  const int lane_counts[] = {1, 63, 64, 65, 500, 512};
  for (const std::string& isa : PackedIsas()) {
    int combo = 0;
    for (int lanes : lane_counts) {
      const Dendrite d = combo % 2 ? Dendrite::kOr : Dendrite::kXor;
      const int t = (combo / 2) % 3 == 0 ? 0 : ((combo / 2) % 3 == 1 ? 2 : 6);
      ++combo;
      const int steps = lanes >= 500 ? 24 : 48;
      out.push_back({isa, lanes, 2, {5, 5, 5}, d, t, seed++, steps});
    }
    for (Dendrite d : {Dendrite::kXor, Dendrite::kOr}) {
      for (int t : {0, 2, 6}) out.push_back({isa, 70, 1, {7, 3, 5}, d, t, seed++, 40});
    }
    out.push_back({isa, 3, 1, {1, 1, 1}, Dendrite::kXor, 2, seed++, 10});
    out.push_back({isa, 130, 2, {8, 8, 8}, Dendrite::kXor, 2, seed++, 20});
  }
  return out;
}

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  const Case& c = info.param;
  return c.isa + "Lanes" + std::to_string(c.lanes) + "Threads" + std::to_string(c.threads) + "_" +
         std::to_string(c.size.x) + "x" + std::to_string(c.size.y) + "x" +
         std::to_string(c.size.z) + (c.dendrite == Dendrite::kXor ? "Xor" : "Or") + "T" +
         std::to_string(c.threshold);
}

INSTANTIATE_TEST_SUITE_P(RandomBatches, PackedLockstep, ::testing::ValuesIn(Cases()), CaseName);

// The 512-lane block is the only one whose kernel uses 512-bit vectors: against the reference
// in every lane, on one thread, and with two threads sharing its rows, both dendrite modes.
TEST(PackedEngine, The512LaneBlockAgreesWithReferenceInEveryLane) {
  MachineParams p;
  p.size = {5, 5, 5};
  EngineOptions o;
  o.lanes = 512;
  o.threads = 1;
  EXPECT_EQ(PackedBlockLanes(*MakeEngine("packed", p, o)), 512);
  p.size = {11, 11, 11};  // the smallest cube whose step is long enough to share its rows
  o.threads = 2;
  EXPECT_EQ(PackedBlockLanes(*MakeEngine("packed", p, o)), 512);
  EXPECT_EQ(PackedBlockLanes(*MakeEngine("reference", p)), 0);
  std::uint64_t seed = 600;
  for (const std::string& isa : PackedIsas()) {
    for (Dendrite d : {Dendrite::kXor, Dendrite::kOr}) {
      RunLockstep({isa, 512, 1, {5, 5, 5}, d, d == Dendrite::kXor ? 2 : 1, seed++, 24},
                  "reference");
      if (isa == PackedIsas().front()) {
        RunLockstep({isa, 512, 2, {11, 11, 11}, d, 2, seed++, 6}, "reference");
      }
    }
  }
}

TEST(PackedEngine, AgreesWithVerilatorAtEverySizeBuilt) {
  const std::string isa = PackedIsas().front();
  std::uint64_t seed = 77;
  for (const Size& s : VerilatorSizes()) {
    const bool large = s.cells() > 4096;
    RunLockstep({isa, large ? 2 : 4, large ? 1 : 2, s, seed % 2 ? Dendrite::kOr : Dendrite::kXor,
                 static_cast<int>(seed % 3) * 2, seed, large ? 10 : 40},
                "verilator");
    ++seed;
  }
}

TEST(PackedEngine, EveryKernelGivesTheSameBits) {
  // One batch, run on each kernel; the dumps of all lanes must be equal.
  MachineParams p;
  p.size = {6, 5, 4};
  std::vector<Genome> genomes;
  for (int l = 0; l < 200; ++l)
    genomes.push_back(RandomGenome(p.size, 500 + static_cast<std::uint64_t>(l), 0.1));
  std::vector<std::vector<CellWord>> first;
  for (const std::string& isa : PackedIsas()) {
    EngineOptions o;
    o.lanes = 200;
    o.isa = isa;
    auto e = MakeEngine("packed", p, o);
    e->LoadLanes(genomes);
    while (e->Grow()) {
    }
    LaneInject inject(200);
    for (int l = 0; l < 200; ++l) inject[static_cast<std::size_t>(l)] = {l % 120, (l * 7) % 120};
    e->SignalLanes(inject, 5);
    e->SignalSteps(20);
    std::vector<std::vector<CellWord>> dumps;
    for (int l = 0; l < 200; ++l) dumps.push_back(e->Dump(l));
    if (first.empty()) {
      first = dumps;
    } else {
      EXPECT_EQ(dumps, first) << isa;
    }
  }
}

TEST(PackedEngine, RejectsBadOptionsAndIndices) {
  MachineParams p;
  EngineOptions o;
  o.isa = "sse9";
  EXPECT_THROW(MakeEngine("packed", p, o), std::invalid_argument);
  o.isa = "auto";
  o.lanes = 0;
  EXPECT_THROW(MakeEngine("packed", p, o), std::invalid_argument);
  o.lanes = 10;
  o.threads = 0;
  EXPECT_THROW(MakeEngine("packed", p, o), std::invalid_argument);
  o.threads = 1;
  auto e = MakeEngine("packed", p, o);
  EXPECT_EQ(e->lanes(), 10);
  EXPECT_THROW(e->LaneCell(10, 0), std::out_of_range);
  EXPECT_THROW(e->LaneCell(0, 125), std::out_of_range);
  EXPECT_THROW(e->Signal({125}), std::out_of_range);
  EXPECT_THROW(e->LoadLanes(std::vector<Genome>(3, RandomGenome(p.size, 1, 0.1))),
               std::invalid_argument);
  Genome wrong = RandomGenome(Size{4, 5, 5}, 1, 0.1);
  EXPECT_THROW(e->Load(wrong), std::invalid_argument);
}

}  // namespace
}  // namespace codi

namespace codi {
namespace {

// One thread against two on the same batch: two threads split one block's rows (20x20x20 x
// 256 lanes: each step is long enough) or take a block each (5x5x5 x 512 lanes, 8x8x8 x 130
// lanes), for growth and for signaling jobs long enough to be spread; odd and even step counts,
// with injects.
void OneAndTwoThreadsAgree(const Size& size, int lanes, int steps) {
  MachineParams p;
  p.size = size;
  p.threshold = 1;
  const int cells = size.cells();
  std::vector<Genome> genomes;
  for (int l = 0; l < lanes; ++l) {
    genomes.push_back(RandomGenome(p.size, 900 + static_cast<std::uint64_t>(l), 0.15));
  }
  EngineOptions one, two;
  one.lanes = two.lanes = lanes;
  one.threads = 1;
  two.threads = 2;
  auto a = MakeEngine("packed", p, one);
  auto b = MakeEngine("packed", p, two);
  a->LoadLanes(genomes);
  b->LoadLanes(genomes);
  ASSERT_TRUE(GrowInLockstep(*a, *b));
  LaneInject inject(static_cast<std::size_t>(lanes));
  for (int l = 0; l < lanes; ++l) {
    inject[static_cast<std::size_t>(l)] = {(l * 37) % cells, (l * 101) % cells,
                                           cells - 1 - l % cells};
  }
  a->SignalLanes(inject, steps + 1);
  b->SignalLanes(inject, steps + 1);
  ASSERT_TRUE(SameLanes(*a, *b, "after signaling with inject"));
  a->SignalSteps(steps);
  b->SignalSteps(steps);
  ASSERT_TRUE(SameLanes(*a, *b, "after more signaling"));
  int active = 0;
  for (int l = 0; l < lanes; l += 15) {
    for (CellWord w : a->Dump(l)) active += CellSigOf(w);
  }
  EXPECT_GT(active, 0);  // signals are moving: the comparison means something
}

TEST(PackedEngine, TwoThreadsSharingOneBlockEqualOne) {
  OneAndTwoThreadsAgree({20, 20, 20}, 256, 4);
}

TEST(PackedEngine, TwoThreadsOnTwoBlocksEqualOne) {
  OneAndTwoThreadsAgree({5, 5, 5}, 512, 64);
  OneAndTwoThreadsAgree({8, 8, 8}, 130, 40);
}

}  // namespace
}  // namespace codi
