// The packed engine in lock-step with the reference (and the verilator) engine: a different
// random genome in every lane of one batch, random inject schedules per lane, the state of every
// lane compared after every growth and signaling step, for each kernel this CPU runs.
#include <gtest/gtest.h>

#include <atomic>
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
  Isa isa;
  int lanes;
  int threads;
  Size size;
  Dendrite dendrite;
  int threshold;
  std::uint64_t seed;
  int signal_steps;
  int max_repeat = 3;  // signaling steps per call: 1..max_repeat
  bool phase = false;  // grown by GrowUntilStable (a whole phase at once), not step by step
};

// The signaling records a packed engine of this size has: the lanes form where a block's cell
// records (18 vectors of 64 bytes per 8 cells) exceed 256 KB.
std::string RecordsOf(const Size& size) {
  return (size.cells() + 7) / 8 * 18 * 64 > 256 * 1024 ? "lanes" : "cells";
}

// Random cells for each of `lanes` lanes of a grid of n cells: none in one lane of `none`,
// else up to below - 1 cells.
LaneInject RandomCells(SplitMix64* rng, int lanes, int n, std::uint32_t none, std::uint32_t below) {
  LaneInject out(static_cast<std::size_t>(lanes));
  for (std::vector<int>& cells : out) {
    const int count = rng->below(none) == 0 ? 0 : static_cast<int>(rng->below(below));
    for (int k = 0; k < count; ++k) {
      cells.push_back(static_cast<int>(rng->below(static_cast<std::uint32_t>(n))));
    }
  }
  return out;
}

// The same inject bits as lane masks per cell.
CellLanes AsMasks(const LaneInject& inject, int lanes, int n) {
  const std::size_t words = static_cast<std::size_t>((lanes + 63) / 64);
  CellLanes masked;
  for (int cell = 0; cell < n; ++cell) {
    std::vector<std::uint64_t> m(words, 0);
    bool any = false;
    for (int l = 0; l < lanes; ++l) {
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
  return masked;
}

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
  ASSERT_EQ(PackedIsaOf(*packed), IsaName(c.isa));
  ASSERT_EQ(PackedRecordsOf(*packed), RecordsOf(c.size));
  SplitMix64 rng(c.seed * 104729 + 3);
  std::vector<Genome> genomes;
  for (int l = 0; l < c.lanes; ++l) {
    const double density = 0.02 + 0.3 * rng.uniform();
    genomes.push_back(RandomGenome(c.size, c.seed * 1000 + static_cast<std::uint64_t>(l), density));
  }
  packed->LoadLanes(genomes);
  ref->LoadLanes(genomes);
  ASSERT_TRUE(SameLanes(*ref, *packed, "after load"));
  if (c.phase) {
    const int limit = c.size.cells() + 1;
    ASSERT_TRUE(ref->GrowUntilStable(limit));
    ASSERT_TRUE(packed->GrowUntilStable(limit));
    ASSERT_TRUE(SameLanes(*ref, *packed, "after the growth phase"));
  } else {
    ASSERT_TRUE(GrowInLockstep(*ref, *packed));
  }
  const int n = c.size.cells();
  for (int step = 0; step < c.signal_steps;) {
    const LaneInject inject = RandomCells(&rng, c.lanes, n, 3, 5);
    if (rng.below(6) == 0) {  // new clamp bits: a few cells per lane, or none
      const LaneInject clamp = RandomCells(&rng, c.lanes, n, 2, 8);
      ref->SetClampLanes(clamp);
      packed->SetClampLanes(clamp);
    }
    // The host's settle steps, or longer runs.
    const int repeat = 1 + static_cast<int>(rng.below(static_cast<std::uint32_t>(c.max_repeat)));
    ref->SignalLanes(inject, repeat);
    if (rng.below(2) == 0) {
      packed->SignalLanes(inject, repeat);
    } else {  // the same bits as lane masks per cell
      const CellLanes masked = AsMasks(inject, c.lanes, n);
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
  // SameLanes reads a packed engine cell by cell across the lanes; its dumps, lane by lane,
  // hold the same words.
  for (int l = 0; l < c.lanes; l += 1 + c.lanes / 7) {
    ASSERT_EQ(packed->Dump(l), ref->Dump(l)) << "lane " << l;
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
  for (const Isa isa : PackedIsas()) {
    int combo = 0;
    for (int lanes : lane_counts) {
      const Dendrite d = combo % 2 ? Dendrite::kOr : Dendrite::kXor;
      const int t = (combo / 2) % 3 == 0 ? 0 : ((combo / 2) % 3 == 1 ? 2 : 6);
      ++combo;
      const int steps = lanes >= 500 ? 24 : 48;
      out.push_back({isa, lanes, 2, {5, 5, 5}, d, t, seed++, steps});
    }
    // The threshold is compiled into the AVX-512 kernel: every one.
    for (Dendrite d : {Dendrite::kXor, Dendrite::kOr}) {
      for (int t : {0, 2, 6}) out.push_back({isa, 70, 1, {7, 3, 5}, d, t, seed++, 40});
    }
    for (int t : {1, 3, 4, 5}) {
      const Dendrite d = t % 2 == 0 ? Dendrite::kOr : Dendrite::kXor;
      out.push_back({isa, 70, 1, {7, 3, 5}, d, t, seed++, 40});
    }
    // Grids whose rows, slices or cells are not whole vectors of eight cells, and a row of
    // one vector exactly.
    out.push_back({isa, 3, 1, {1, 1, 1}, Dendrite::kXor, 2, seed++, 10});
    out.push_back({isa, 66, 1, {3, 2, 1}, Dendrite::kOr, 1, seed++, 10});
    out.push_back({isa, 65, 1, {8, 1, 3}, Dendrite::kXor, 0, seed++, 20});
    out.push_back({isa, 130, 2, {8, 8, 8}, Dendrite::kXor, 2, seed++, 20});
    // A whole growth phase at once, on the controller's geometry (compiled into the AVX-512
    // kernel), grids whose cells, rows or slices are not whole vectors, and slices of many
    // vectors.
    for (const Size& size : {Size{5, 5, 5}, Size{7, 3, 5}, Size{8, 8, 8}, Size{3, 2, 1},
                             Size{8, 1, 3}, Size{24, 16, 6}}) {
      const bool two = size.x == 5 || size.x == 24;
      Case c{isa, two ? 130 : 70, two ? 2 : 1, size, Dendrite::kXor, 2, seed++, 12};
      c.phase = true;
      out.push_back(c);
    }
    // The lanes form of the signaling records: rows of whole bytes (24x16x6), a CBM module's
    // slice (24x24x4, compiled into the AVX-512 kernel), rows and cells that are not whole
    // bytes or vectors (13x13x13); one and two threads, 64-lane blocks full and not.
    for (const Size& size : {Size{24, 16, 6}, Size{24, 24, 4}, Size{13, 13, 13}}) {
      for (Dendrite d : {Dendrite::kXor, Dendrite::kOr}) {
        const bool two = d == Dendrite::kXor;
        Case c{isa, two ? 130 : 70, two ? 2 : 1, size, d, 2, seed++, 24};
        c.max_repeat = 5;
        out.push_back(c);
      }
    }
  }
  return out;
}

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  const Case& c = info.param;
  return std::string(IsaName(c.isa)) + "Lanes" + std::to_string(c.lanes) + "Threads" +
         std::to_string(c.threads) + "_" + std::to_string(c.size.x) + "x" +
         std::to_string(c.size.y) + "x" + std::to_string(c.size.z) +
         (c.dendrite == Dendrite::kXor ? "Xor" : "Or") + "T" + std::to_string(c.threshold) +
         (c.phase ? "_Phase" : "");
}

INSTANTIATE_TEST_SUITE_P(RandomBatches, PackedLockstep, ::testing::ValuesIn(Cases()), CaseName);

// A block whose records do not fit a core's second-level cache (13x13x13: 299 KB) signals in
// the lanes form: against the reference in every lane, with runs of up to 40 steps per call,
// whole blocks per thread (two blocks, two threads; two blocks on one thread) and each block's
// lanes split between the threads (three blocks, two threads), on slices of whole vectors
// (16x8x16) and rows across vectors (12x10x16). A block of 20x20x20 against the reference too.
TEST(PackedEngine, LargeBlocksSignalInTheLanesFormAsTheReferenceDoes) {
  const Isa isa = PackedIsas().front();
  const std::vector<Case> cases = {{isa, 128, 2, {13, 13, 13}, Dendrite::kXor, 2, 900, 90},
                                   {isa, 128, 1, {13, 13, 13}, Dendrite::kOr, 0, 901, 70},
                                   {isa, 150, 2, {13, 13, 13}, Dendrite::kXor, 6, 902, 50},
                                   {isa, 128, 2, {16, 8, 16}, Dendrite::kXor, 2, 903, 70},
                                   {isa, 64, 1, {12, 10, 16}, Dendrite::kOr, 1, 904, 70}};
  for (Case c : cases) {
    c.max_repeat = 40;
    RunLockstep(c, "reference");
  }
  RunLockstep({isa, 64, 2, {20, 20, 20}, Dendrite::kXor, 2, 905, 4}, "reference");
  MachineParams p;
  EXPECT_EQ(PackedRecordsOf(*MakeEngine("packed", p, EngineOptions{})), "cells");  // 18 KB
  p.size = {13, 13, 13};
  EXPECT_EQ(PackedRecordsOf(*MakeEngine("packed", p, EngineOptions{})), "lanes");
  EXPECT_EQ(PackedRecordsOf(*MakeEngine("reference", p)), "");
}

TEST(PackedEngine, AgreesWithVerilatorAtEverySizeBuilt) {
  const Isa isa = PackedIsas().front();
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
  for (const Isa isa : PackedIsas()) {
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
      EXPECT_EQ(dumps, first) << IsaName(isa);
    }
  }
}

TEST(PackedEngine, RejectsBadOptionsAndIndices) {
  MachineParams p;
  EngineOptions o;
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
