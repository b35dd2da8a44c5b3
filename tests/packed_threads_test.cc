// The packed engine's threads, lane groups, lanes form and growth phases: two threads against
// one, groups stepped alone, the lanes form's state through growth and loading, a whole growth
// phase against growth step by step, and RunTasks.
#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <vector>

#include "format/random_genome.h"
#include "sim/engine.h"
#include "sim/engine_factory.h"
#include "sim/packed_engine.h"
#include "tests/engine_compare.h"

namespace codi {
namespace {

// One thread against two on the same batch: two threads take a block each (5x5x5 x 512 lanes,
// 8x8x8 x 130 lanes, 20x20x20 x 130 lanes) or one thread takes the only block (20x20x20 x 64),
// for growth and for signaling jobs long enough to be spread; odd and even step counts, with
// injects.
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

TEST(PackedEngine, TwoThreadsEqualOne) {
  OneAndTwoThreadsAgree({20, 20, 20}, 64, 5);
  OneAndTwoThreadsAgree({20, 20, 20}, 130, 5);
  OneAndTwoThreadsAgree({5, 5, 5}, 512, 64);
  OneAndTwoThreadsAgree({8, 8, 8}, 130, 40);
}

// A block whose growth steps the two threads share (more than 32,768 words a plane: each
// step's passes split between them, every part done before the next pass), on a grid whose
// cells are not whole vectors, against the reference in every lane.
TEST(PackedEngine, TwoThreadsSharingALargeBlockGrowAsTheReference) {
  MachineParams p;
  p.size = {33, 31, 33};
  ASSERT_NE(p.size.cells() % 8, 0);
  std::vector<Genome> genomes;
  for (int l = 0; l < 64; ++l) {
    genomes.push_back(RandomGenome(p.size, 4100 + static_cast<std::uint64_t>(l), 0.02 + l * 0.004));
  }
  EngineOptions o;
  o.lanes = 64;
  o.threads = 2;
  auto packed = MakeEngine("packed", p, o);
  EngineOptions ro;
  ro.lanes = 64;
  auto ref = MakeEngine("reference", p, ro);
  packed->LoadLanes(genomes);
  ref->LoadLanes(genomes);
  EXPECT_TRUE(GrowInLockstep(*ref, *packed));
}

// The engine keeps each cell's growth data from one growth step to the next and derives it
// again only where a cell grew; loading new genomes must start it afresh. An
// engine that loads a second batch after growing the first (for no, a few or all of its steps)
// grows it as a new engine does, on one thread and with two threads sharing one block.
void ReloadGrowsAsNew(const Size& size, int lanes, int threads) {
  MachineParams p;
  p.size = size;
  EngineOptions o;
  o.lanes = lanes;
  o.threads = threads;
  auto batch = [&](std::uint64_t seed) { return RandomBatch(size, lanes, seed, 0.1); };
  for (int first_steps : {0, 2, 1000}) {
    for (const bool phase : {false, true}) {
      SCOPED_TRACE("first batch grown " + std::to_string(first_steps) + " steps" +
                   (phase ? " in a phase" : ""));
      auto reused = MakeEngine("packed", p, o);
      reused->LoadLanes(batch(100));
      if (phase) {
        reused->GrowUntilStable(first_steps);
      } else {
        for (int step = 0; step < first_steps && reused->Grow(); ++step) {
        }
      }
      auto fresh = MakeEngine(threads == 1 ? "reference" : "packed", p, EngineOptions{lanes, 1});
      const std::vector<Genome> second = batch(5000);
      reused->LoadLanes(second);
      fresh->LoadLanes(second);
      ASSERT_TRUE(GrowInLockstep(*fresh, *reused));
    }
  }
}

// In the lanes form the signals and counters live in the lanes' storage while the machine
// signals and come back to the blocks for growth: signaling between growth steps, growth
// after signaling, a whole phase and a new batch loaded after signaling leave every lane as
// the reference's, on one block and three (two threads: whole blocks, then lanes split).
void LanesKeepTheirStateThroughGrowth(const Size& size, int lanes, int threads) {
  SCOPED_TRACE(size.str() + " " + std::to_string(lanes) + " lanes");
  MachineParams p;
  p.size = size;
  EngineOptions o;
  o.lanes = lanes;
  o.threads = threads;
  auto packed = MakeEngine("packed", p, o);
  auto ref = MakeEngine("reference", p, EngineOptions{lanes, 1});
  ASSERT_EQ(PackedRecordsOf(*packed), "lanes");
  LaneInject inject(static_cast<std::size_t>(lanes));
  for (int l = 0; l < lanes; ++l) {
    inject[static_cast<std::size_t>(l)] = {l % size.cells(), (l * 7 + 3) % size.cells()};
  }
  auto signal = [&](int steps, const std::string& when) {
    ref->SignalLanes(inject, steps);
    packed->SignalLanes(inject, steps);
    return SameLanes(*ref, *packed, when);
  };
  for (const std::uint64_t seed : {7000u, 8000u}) {
    const std::vector<Genome> genomes = RandomBatch(size, lanes, seed, 0.15);
    ref->LoadLanes(genomes);
    packed->LoadLanes(genomes);
    for (int step = 0; step < 3; ++step) {
      EXPECT_EQ(packed->Grow(), ref->Grow());
      ASSERT_TRUE(signal(1 + step, "signaling after growth step " + std::to_string(step)));
    }
    ASSERT_TRUE(GrowInLockstep(*ref, *packed));
    ASSERT_TRUE(signal(5, "signaling after the growth"));
    const int limit = size.cells() + 1;
    ASSERT_TRUE(ref->GrowUntilStable(limit));
    ASSERT_TRUE(packed->GrowUntilStable(limit));
    ASSERT_TRUE(SameLanes(*ref, *packed, "a phase after signaling"));
    ASSERT_TRUE(signal(3, "signaling after the phase"));
  }
}

TEST(PackedEngine, TheLanesFormKeepsItsStateThroughGrowthAndLoading) {
  LanesKeepTheirStateThroughGrowth({13, 13, 13}, 70, 1);
  LanesKeepTheirStateThroughGrowth({13, 13, 13}, 150, 2);
  LanesKeepTheirStateThroughGrowth({13, 13, 13}, 128, 2);
}

TEST(PackedEngine, LoadingAfterGrowthGrowsTheNewBatchAsANewEngine) {
  ReloadGrowsAsNew({7, 3, 5}, 70, 1);
  ReloadGrowsAsNew({20, 20, 20}, 64, 2);
  ReloadGrowsAsNew({5, 5, 5}, 130, 2);
  ReloadGrowsAsNew({33, 31, 33}, 64, 2);  // the threads share the block: passes in parts
}

// GrowUntilStable runs a whole growth phase at once (each block through its own steps, on both
// threads); it must leave every lane as the reference's Grow() leaves it,
// called until it returns false or max_steps times, and answer the same. Growth stopped short
// by max_steps then goes on step by step as the reference's does.
void GrowsUntilStableAsStepByStep(const Size& size, int lanes, int threads, Isa isa = Isa::kAuto) {
  MachineParams p;
  p.size = size;
  EngineOptions o;
  o.lanes = lanes;
  o.threads = threads;
  o.isa = isa;
  const std::vector<Genome> genomes = RandomBatch(size, lanes, 900, 0.1);
  auto stepped = MakeEngine("reference", p, EngineOptions{lanes, 1});
  stepped->LoadLanes(genomes);
  int full = 0;  // the steps of the whole phase, the last one changing nothing
  while (stepped->Grow()) ++full;
  ++full;
  ASSERT_GT(full, 3);
  for (int max_steps : {0, 1, 3, full - 1, full, 1000}) {
    SCOPED_TRACE(std::string(IsaName(isa)) + ", at most " + std::to_string(max_steps) +
                 " steps of " + std::to_string(full));
    auto packed = MakeEngine("packed", p, o);
    auto ref = MakeEngine("reference", p, EngineOptions{lanes, 1});
    packed->LoadLanes(genomes);
    ref->LoadLanes(genomes);
    bool stable = false;
    for (int step = 0; step < max_steps && !stable; ++step) stable = !ref->Grow();
    EXPECT_EQ(packed->GrowUntilStable(max_steps), stable);
    EXPECT_EQ(stable, max_steps >= full);
    ASSERT_TRUE(SameLanes(*ref, *packed, "after the phase"));
    ASSERT_TRUE(GrowInLockstep(*ref, *packed));
  }
  // Growth cut short, by a phase or by steps of Grow(), then grown on by a second phase, ends
  // where the reference's whole growth (stepped, above) ends.
  for (int first : {1, 3, full - 1}) {
    for (const bool by_steps : {false, true}) {
      SCOPED_TRACE(std::string(IsaName(isa)) + ", " + std::to_string(first) +
                   (by_steps ? " steps" : " steps in a phase") + ", then a phase");
      auto packed = MakeEngine("packed", p, o);
      packed->LoadLanes(genomes);
      if (by_steps) {
        for (int step = 0; step < first; ++step) packed->Grow();
      } else {
        EXPECT_FALSE(packed->GrowUntilStable(first));
      }
      EXPECT_TRUE(packed->GrowUntilStable(full));
      ASSERT_TRUE(SameLanes(*stepped, *packed, "after the second phase"));
    }
  }
}

TEST(PackedEngine, GrowingUntilStableEqualsGrowingStepByStep) {
  for (const Isa isa : PackedIsas()) {
    GrowsUntilStableAsStepByStep({5, 5, 5}, 200, 2, isa);  // four blocks
    GrowsUntilStableAsStepByStep({7, 3, 5}, 70, 1, isa);
    GrowsUntilStableAsStepByStep({24, 16, 6}, 128, 2, isa);  // 48 vectors a slice
  }
  GrowsUntilStableAsStepByStep({20, 20, 20}, 64, 2);
}

// A grid of neurons only has no cell that can grow, so its first growth step changes nothing.
// The cells layout's vectors hold eight cells: on these grids the last holds cells past the
// grid's end, whose neighbour across a slice (the -z one) is a neuron of the grid, as are those
// across a row and a slice that the kernels read at the grid's edges. Every kernel, through Grow
// and GrowUntilStable.
TEST(PackedEngine, AGridOfNeuronsGrowsNothing) {
  for (const Size size :
       {Size{1, 1, 1}, Size{3, 1, 1}, Size{1, 1, 3}, Size{5, 5, 5}, Size{3, 2, 2}}) {
    Genome genome(size);
    for (int i = 0; i < size.cells(); ++i) {
      // Seeds 1..3 (the three axon axes) and every mask.
      genome.genes[static_cast<std::size_t>(i)] =
          static_cast<std::uint8_t>((1 + i % 3) << 6 | (i * 37) % 64);
    }
    MachineParams p;
    p.size = size;
    for (const Isa isa : PackedIsas()) {
      for (const bool phase : {false, true}) {
        EngineOptions o;
        o.lanes = 64;
        o.isa = isa;
        auto e = MakeEngine("packed", p, o);
        e->Load(genome);
        const std::vector<CellWord> loaded = e->Dump(0);
        if (phase) {
          EXPECT_TRUE(e->GrowUntilStable(1)) << IsaName(isa) << " " << size.str();
        } else {
          EXPECT_FALSE(e->Grow()) << IsaName(isa) << " " << size.str();
        }
        for (int l = 0; l < 64; l += 21) EXPECT_EQ(e->Dump(l), loaded);
      }
    }
  }
}

// Lane groups: each group of the packed engine's lanes (a block) steps alone with
// SignalGroup, the groups at once on both threads, and every lane ends as it would in a batch
// of its group's lanes alone on the reference engine, stepped the same number of times with
// the same inject bits; the other groups' lanes do not move. Random step counts per group
// and random inject masks.
void GroupsStepAlone(const Size& size, int lanes, int rounds) {
  MachineParams p;
  p.size = size;
  p.threshold = 2;
  EngineOptions o;
  o.lanes = lanes;
  o.threads = 2;
  auto packed = MakeEngine("packed", p, o);
  const int group_lanes = packed->GroupLanes();
  ASSERT_EQ(group_lanes % 64, 0);
  ASSERT_LT(group_lanes, lanes);  // several groups
  const int groups = (lanes + group_lanes - 1) / group_lanes;
  const std::vector<Genome> genomes = RandomBatch(size, lanes, 7000, 0.2);
  packed->LoadLanes(genomes);
  while (packed->Grow()) {
  }
  std::vector<std::unique_ptr<Engine>> refs;
  for (int g = 0; g < groups; ++g) {
    EngineOptions ro;
    ro.lanes = std::min(group_lanes, lanes - g * group_lanes);
    refs.push_back(MakeEngine("reference", p, ro));
    refs.back()->LoadLanes(std::vector<Genome>(genomes.begin() + g * group_lanes,
                                               genomes.begin() + g * group_lanes + ro.lanes));
    while (refs.back()->Grow()) {
    }
  }
  const int n = size.cells();
  const std::size_t words = static_cast<std::size_t>((lanes + 63) / 64);
  SplitMix64 rng(static_cast<std::uint64_t>(lanes) * 31 + static_cast<std::uint64_t>(n));
  int moved = 0;
  for (int round = 0; round < rounds; ++round) {
    CellLanes inject;
    for (int k = 0; k < 6; ++k) {
      inject.cells.push_back(static_cast<int>(rng.below(static_cast<std::uint32_t>(n))));
      for (std::size_t w = 0; w < words; ++w) inject.masks.push_back(rng.next() & rng.next());
    }
    std::vector<int> steps(static_cast<std::size_t>(groups));
    for (int& s : steps) s = static_cast<int>(rng.below(9));
    packed->RunTasks(
        groups, [&](int g) { packed->SignalGroup(g, inject, steps[static_cast<std::size_t>(g)]); });
    for (int g = 0; g < groups; ++g) {
      // The group's lanes alone: its words of the masks.
      Engine& ref = *refs[static_cast<std::size_t>(g)];
      const std::size_t gw = static_cast<std::size_t>((ref.lanes() + 63) / 64);
      CellLanes own;
      own.cells = inject.cells;
      for (std::size_t k = 0; k < inject.cells.size(); ++k) {
        for (std::size_t w = 0; w < gw; ++w) {
          own.masks.push_back(
              inject.masks[k * words + static_cast<std::size_t>(g * group_lanes / 64) + w]);
        }
      }
      ref.SignalMasked(own, steps[static_cast<std::size_t>(g)]);
      moved += steps[static_cast<std::size_t>(g)] > 0 ? 1 : 0;
    }
    for (int l = 0; l < lanes; ++l) {
      const Engine& ref = *refs[static_cast<std::size_t>(l / group_lanes)];
      ASSERT_EQ(packed->Dump(l), ref.Dump(l % group_lanes))
          << size.str() << " lane " << l << " after round " << round;
    }
    // One cell of one group's lanes read at once, the other lanes' words left as they were.
    const int cell = static_cast<int>(rng.below(static_cast<std::uint32_t>(n)));
    const int g = static_cast<int>(rng.below(static_cast<std::uint32_t>(groups)));
    constexpr CellWord kUnread = 0xFFFF;  // no cell word (they have ten bits)
    std::vector<CellWord> words_read(static_cast<std::size_t>(lanes), kUnread);
    packed->CellInGroup(g, cell, &words_read);
    for (int l = 0; l < lanes; ++l) {
      const CellWord want = l / group_lanes == g
                                ? refs[static_cast<std::size_t>(g)]->LaneCell(l % group_lanes, cell)
                                : kUnread;
      ASSERT_EQ(words_read[static_cast<std::size_t>(l)], want) << "group " << g << " lane " << l;
    }
  }
  EXPECT_GT(moved, 0);
  int active = 0;
  for (int l = 0; l < lanes; l += 7) {
    for (CellWord w : packed->Dump(l)) active += CellSigOf(w);
  }
  EXPECT_GT(active, 0);  // signals are moving: the comparison means something
  const CellLanes none;
  EXPECT_THROW(packed->SignalGroup(groups, none, 1), std::invalid_argument);
  EXPECT_THROW(packed->SignalGroup(-1, none, 1), std::invalid_argument);
  std::vector<CellWord> short_out(static_cast<std::size_t>(lanes - 1));
  EXPECT_THROW(packed->CellInGroup(0, 0, &short_out), std::invalid_argument);
  std::vector<CellWord> out(static_cast<std::size_t>(lanes));
  EXPECT_THROW(packed->CellInGroup(groups, 0, &out), std::invalid_argument);
  EXPECT_THROW(packed->CellInGroup(0, n, &out), std::out_of_range);
}

TEST(PackedEngine, EachLaneGroupStepsAloneAsItsLanesWouldAlone) {
  GroupsStepAlone({5, 5, 5}, 130, 12);   // 64-lane blocks: 64, 64 and 2 lanes
  GroupsStepAlone({13, 13, 13}, 72, 4);  // the lanes form
  GroupsStepAlone({5, 5, 5}, 1100, 6);
}

// An engine of one group (the reference): SignalGroup(0) is SignalMasked and CellInGroup(0)
// CellInLanes; no other group.
TEST(PackedEngine, AnEngineOfOneGroupTakesGroupZeroOnly) {
  MachineParams p;
  EngineOptions o;
  o.lanes = 70;
  auto a = MakeEngine("reference", p, o);
  auto b = MakeEngine("reference", p, o);
  EXPECT_EQ(a->GroupLanes(), 70);
  std::vector<Genome> genomes;
  for (int l = 0; l < 70; ++l)
    genomes.push_back(RandomGenome(p.size, 50 + static_cast<std::uint64_t>(l), 0.2));
  a->LoadLanes(genomes);
  b->LoadLanes(genomes);
  ASSERT_TRUE(GrowInLockstep(*a, *b));
  CellLanes inject;
  inject.cells = {0, 62, 124};
  inject.masks = {~std::uint64_t{0}, 5, 0, ~std::uint64_t{0}, 0x0f0f0f0f0f0f0f0fULL, 3};
  a->SignalGroup(0, inject, 3);
  b->SignalMasked(inject, 3);
  EXPECT_TRUE(SameLanes(*a, *b, "after three steps"));
  EXPECT_THROW(a->SignalGroup(1, inject, 1), std::invalid_argument);
  std::vector<CellWord> all(70), want;
  a->CellInGroup(0, 62, &all);
  b->CellInLanes(62, &want);
  EXPECT_EQ(all, want);
  EXPECT_THROW(a->CellInGroup(1, 62, &all), std::invalid_argument);
}

// RunTasks (host work on the engine's threads) runs every task exactly once, however many
// tasks and threads, and tasks run on both threads: one task waits until another has started.
TEST(PackedEngine, RunTasksRunsEveryTaskOnceOnTheEngineThreads) {
  MachineParams m;
  m.size = {5, 5, 5};
  for (int threads : {1, 2}) {
    EngineOptions o;
    o.threads = threads;
    auto e = MakePackedEngine(m, o);
    for (int tasks : {0, 1, 2, 3, 1000}) {
      std::vector<std::atomic<int>> runs(static_cast<std::size_t>(tasks));
      e->RunTasks(tasks, [&](int i) { runs[static_cast<std::size_t>(i)].fetch_add(1); });
      for (int i = 0; i < tasks; ++i) {
        EXPECT_EQ(runs[static_cast<std::size_t>(i)].load(), 1)
            << threads << " threads, " << tasks << " tasks, task " << i;
      }
    }
  }
  EngineOptions o;
  o.threads = 2;
  auto e = MakePackedEngine(m, o);
  std::atomic<bool> started{false};
  std::atomic<int> waited{0};
  e->RunTasks(2, [&](int i) {
    if (i == 1) {
      started = true;
    } else {
      // Task 0 ends only once task 1 has started: on one thread this would never end, so it
      // gives up after a while and the test fails.
      for (long spin = 0; !started && spin < 2000000000L; ++spin) {
      }
      waited = started ? 1 : -1;
    }
  });
  EXPECT_EQ(waited.load(), 1);
}

}  // namespace
}  // namespace codi
