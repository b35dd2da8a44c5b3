// regress_test.cc: codi regress's machinery (host/regress/): drawn cases that repeat with their
// seed, engines that agree on every step, a rule change planted in a variant of the reference
// engine (a counter that saturates at -7) found at its first step, explained, shrunk to a few
// cells and steps that still diverge, and written as files that codi run replays.
#include "host/regress/regress.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "format/text_format.h"
#include "host/regress/icarus.h"
#include "sim/lane_loop_engine.h"
#include "sim/reference_engine.h"
#include "tests/run_program.h"

namespace codi {
namespace {

// The reference engine with one change to the rule: a neuron's counter saturates at -7.
class SaturatesAtMinus7 : public ReferenceEngine {
 public:
  using ReferenceEngine::ReferenceEngine;

 protected:
  rule::NeuronNext StepNeuron(int gate, int mask, int acc, const int rx[kDirections], bool injected,
                              bool clamped) const override {
    rule::NeuronNext n = ReferenceEngine::StepNeuron(gate, mask, acc, rx, injected, clamped);
    n.acc = std::max(n.acc, -7);
    return n;
  }
};

RegressEngine Planted() {
  RegressEngine e;
  e.name = "planted";
  e.make = [](const MachineParams& m, int lanes) {
    std::vector<std::unique_ptr<Engine>> each;
    for (int l = 0; l < lanes; ++l) each.push_back(std::make_unique<SaturatesAtMinus7>(m));
    return MakeLaneLoopEngine(std::move(each));
  };
  return e;
}

RegressRanges TwoSizes() {
  RegressRanges r;
  r.sizes = {{5, 5, 5}, {4, 6, 3}};
  return r;
}

TEST(Regress, CasesRepeatWithTheirSeedAndABatchSharesItsMachine) {
  const RegressRanges r = TwoSizes();
  const RegressCase a = DrawCase(r, 7, 70), b = DrawCase(r, 7, 70), c = DrawCase(r, 7, 71);
  EXPECT_EQ(a.genome.genes, b.genome.genes);
  EXPECT_EQ(a.inject, b.inject);
  EXPECT_EQ(a.clamp, b.clamp);
  EXPECT_NE(a.genome.genes, c.genome.genes);
  EXPECT_EQ(a.machine.size, c.machine.size);  // cases 64..127: one batch
  EXPECT_EQ(a.machine.threshold, c.machine.threshold);
  EXPECT_EQ(a.signal_steps(), r.signal_steps);
  int differ = 0;
  for (long k = 0; k < 8 * kRegressBatch; k += kRegressBatch) {
    differ += DrawCase(r, 7, k).machine.threshold != a.machine.threshold;
  }
  EXPECT_GT(differ, 0) << "every batch drew the same threshold";
}

TEST(Regress, CroppingKeepsTheCellsInsideRenumbered) {
  RegressCase c = DrawCase(TwoSizes(), 3, 0);
  c.machine.size = c.genome.size = {5, 5, 5};
  c.genome.genes.assign(125, 0);
  c.genome.genes[static_cast<std::size_t>(Size{5, 5, 5}.index(2, 3, 4))] = 0x45;
  c.inject = {{Size{5, 5, 5}.index(2, 3, 4), 0}};
  c.clamp = {Size{5, 5, 5}.index(1, 1, 1)};
  const RegressCase t = Cropped(c, 1, 2, 3, {3, 2, 2});
  EXPECT_EQ(t.machine.size, (Size{3, 2, 2}));
  EXPECT_EQ(t.genome.genes[static_cast<std::size_t>(Size{3, 2, 2}.index(1, 1, 1))], 0x45);
  const std::vector<int> inside = {Size{3, 2, 2}.index(1, 1, 1)};  // cell 0 is outside
  EXPECT_EQ(t.inject[0], inside);
  EXPECT_TRUE(t.clamp.empty());
}

TEST(Regress, TheEnginesAgreeOnEveryStepOfDrawnCases) {
  const std::vector<RegressEngine> engines = {FactoryEngine("reference"), FactoryEngine("packed")};
  RegressStats stats;
  for (long first = 0; first < 4 * kRegressBatch; first += kRegressBatch) {
    std::vector<RegressCase> batch;
    for (long k = first; k < first + kRegressBatch; ++k)
      batch.push_back(DrawCase(TwoSizes(), 11, k));
    EXPECT_FALSE(RunCases(engines, batch, &stats)) << "batch from case " << first;
  }
  EXPECT_EQ(stats.cases, 4 * kRegressBatch);
  EXPECT_GT(stats.steps, stats.cases * 20);  // load, growth and 24 signaling steps each
}

// The RTL under Icarus Verilog, traced step by step, against the reference and the planted
// change: the same first divergence as the reference finds.
TEST(Regress, TheRtlUnderIcarusAgreesStepByStepAndSeesThePlantedChange) {
  RegressRanges r;
  r.sizes = {{3, 2, 4}};
  r.signal_steps = 10;
  std::vector<RegressCase> batch;
  for (long k = 0; k < 6; ++k) batch.push_back(DrawCase(r, 2, k));
  EXPECT_FALSE(RunCases({FactoryEngine("reference"), IcarusEngine("icarus")}, batch, nullptr));
  std::vector<RegressCase> many;
  for (long k = 0; k < kRegressBatch; ++k) many.push_back(DrawCase(RegressRanges(), 5, k));
  const std::optional<Divergence> want =
      RunCases({FactoryEngine("reference"), Planted()}, many, nullptr);
  ASSERT_TRUE(want);
  const std::optional<Divergence> got = RunCases(
      {Planted(), IcarusEngine("icarus")}, {many[static_cast<std::size_t>(want->lane)]}, nullptr);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->phase, want->phase);
  EXPECT_EQ(got->step, want->step);
  EXPECT_EQ(got->cell, want->cell);
  EXPECT_EQ(CellAccOf(got->values[1]), -8);  // the RTL saturates at -8
  MachineParams odd;
  odd.size = {4, 4, 4};
  EXPECT_THROW(IcarusEngine("icarus-synth").check(odd), std::invalid_argument);
}

// The planted change, found in drawn cases of three seeds: the first divergence is the counter
// the reference saturates at -8, and each case shrinks from 5x5x5 (125 cells, about 19 neuron
// seeds, 24 signaling steps and 150 inject bits) to a few cells and steps that still diverge.
TEST(Regress, APlantedRuleChangeIsFoundExplainedAndShrunk) {
  const std::vector<RegressEngine> engines = {FactoryEngine("reference"), Planted()};
  RegressCase shrunk;
  for (std::uint64_t seed : {5u, 6u, 7u}) {
    std::vector<RegressCase> batch;
    for (long k = 0; k < kRegressBatch; ++k) batch.push_back(DrawCase(RegressRanges(), seed, k));
    std::optional<Divergence> d = RunCases(engines, batch, nullptr);
    ASSERT_TRUE(d) << "seed " << seed;
    EXPECT_EQ(d->phase, "signal");
    ASSERT_EQ(d->values.size(), 2u);
    EXPECT_EQ(CellAccOf(d->values[0]), -8);  // the reference saturates at -8
    EXPECT_EQ(CellAccOf(d->values[1]), -7);
    EXPECT_EQ(CellTypeOf(d->values[0]), kNeuron);
    const RegressCase& failing = batch[static_cast<std::size_t>(d->lane)];
    const std::string text = Explain(*d, failing, engines);
    EXPECT_NE(text.find("counter  -8         -7          <- differs"), std::string::npos) << text;
    EXPECT_NE(text.find("type     neuron     neuron\n"), std::string::npos) << text;
    EXPECT_NE(text.find("signaling step " + std::to_string(d->step)), std::string::npos) << text;

    int tries = 0;
    Divergence small = *d;
    shrunk = Shrink(engines, failing, &small, &tries);
    int genes = 0, injects = 0;
    for (std::uint8_t g : shrunk.genome.genes) genes += g != 0;
    for (const auto& s : shrunk.inject) injects += static_cast<int>(s.size());
    EXPECT_LE(shrunk.machine.size.cells(), 48) << shrunk.machine.size.str();
    EXPECT_LE(genes, 10);
    EXPECT_LE(shrunk.signal_steps(), 16);
    EXPECT_LE(injects, 8);
    EXPECT_TRUE(shrunk.clamp.empty());
    EXPECT_GT(tries, 10);
    std::optional<Divergence> again = RunCases(engines, {shrunk}, nullptr);
    ASSERT_TRUE(again) << "the shrunk case no longer diverges";
    EXPECT_EQ(CellAccOf(again->values[1]), -7);
    std::cerr << "seed " << seed << ": shrunk to " << shrunk.machine.size.str() << ", " << genes
              << " genes, " << shrunk.signal_steps() << " signaling steps, " << injects
              << " injects in " << tries << " runs\n";
  }

  // Its files replay it: codi run on the reference gives the reference's state after the
  // divergence step.
  const std::string dir = test_support::TempDir() + "/shrunk";
  std::filesystem::create_directories(dir);
  const std::string run = WriteCaseFiles(shrunk, dir);
  const test_support::Result r =
      test_support::RunProgram(CODI_BIN, run.substr(std::string("codi ").size()) +
                                             " --engine reference --dump " + dir + "/r.state");
  ASSERT_EQ(r.status, 0) << r.err;
  auto e = FactoryEngine("reference").make(shrunk.machine, 1);
  e->Load(shrunk.genome);
  for (int g = 0; g < shrunk.growth_steps; ++g) e->Grow();
  e->SetClamp(shrunk.clamp);
  for (const auto& s : shrunk.inject) e->Signal(s);
  EXPECT_EQ(ReadStateDumpFile(dir + "/r.state").cells, e->Dump());
  // And its waveform on the Verilator model (a built size: 5x5x5).
  const RegressCase five = DrawCase(RegressRanges(), 5, 0);
  TraceCase(five, dir + "/case.vcd");
  const std::string vcd = test_support::Slurp(dir + "/case.vcd");
  EXPECT_NE(vcd.find("$enddefinitions"), std::string::npos);
  EXPECT_GT(vcd.size(), 10000u);
}

}  // namespace
}  // namespace codi
