// Hand-built cases for every clause of spec sections 4-7, run on every engine.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "sim/engine.h"
#include "sim/engine_factory.h"

namespace codi {
namespace {

constexpr Size k5{5, 5, 5};

std::uint8_t Neuron(int axis, int sign_mask = 0) {
  return static_cast<std::uint8_t>(((axis + 1) << 6) | sign_mask);
}

class RuleTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Engine> Make(int threshold = 2, Dendrite mode = Dendrite::kXor) {
    MachineParams p;
    p.size = k5;
    p.threshold = threshold;
    p.dendrite = mode;
    return MakeEngine(GetParam(), p);
  }
  static CellWord At(const Engine& e, int x, int y, int z) { return e.Cell(k5.index(x, y, z)); }
  static int GrowAll(Engine& e) {
    int steps = 0;
    while (e.Grow()) ++steps;
    return steps;
  }
  static std::vector<int> Counts(const Engine& e) {
    std::vector<int> c(4, 0);
    for (CellWord w : e.Dump()) ++c[static_cast<std::size_t>(CellTypeOf(w))];
    return c;
  }
};

TEST_P(RuleTest, LoadMakesNeuronsFromSeedsOnly) {
  Genome g(k5);
  g.at(1, 1, 1) = Neuron(0, 63);
  g.at(2, 2, 2) = Neuron(1);
  g.at(3, 3, 3) = Neuron(2);
  g.at(4, 4, 4) = 63;  // a mask without a seed stays BLANK
  auto e = Make();
  e->Load(g);
  EXPECT_EQ(At(*e, 1, 1, 1), PackCell(kNeuron, 0, 0, 0));
  EXPECT_EQ(At(*e, 2, 2, 2), PackCell(kNeuron, 2, 0, 0));
  EXPECT_EQ(At(*e, 3, 3, 3), PackCell(kNeuron, 4, 0, 0));
  EXPECT_EQ(At(*e, 4, 4, 4), PackCell(kBlank, 0, 0, 0));
  EXPECT_EQ(Counts(*e), (std::vector<int>{122, 3, 0, 0}));
}

TEST_P(RuleTest, LoneNeuronGrowsAxonsAlongItsAxisAndDendritesOnTheOtherFaces) {
  Genome g(k5);
  g.at(2, 2, 2) = Neuron(1);  // axis y
  auto e = Make();
  e->Load(g);
  EXPECT_TRUE(e->Grow());
  EXPECT_EQ(At(*e, 2, 3, 2), PackCell(kAxon, 3, 0, 0));  // parent at -y
  EXPECT_EQ(At(*e, 2, 1, 2), PackCell(kAxon, 2, 0, 0));
  EXPECT_EQ(At(*e, 3, 2, 2), PackCell(kDendrite, 1, 0, 0));
  EXPECT_EQ(At(*e, 1, 2, 2), PackCell(kDendrite, 0, 0, 0));
  EXPECT_EQ(At(*e, 2, 2, 3), PackCell(kDendrite, 5, 0, 0));
  EXPECT_EQ(At(*e, 2, 2, 1), PackCell(kDendrite, 4, 0, 0));
  EXPECT_EQ(Counts(*e), (std::vector<int>{118, 1, 2, 4}));
  EXPECT_FALSE(e->Grow());  // masks are 0: nothing more grows
  EXPECT_EQ(Counts(*e), (std::vector<int>{118, 1, 2, 4}));
}

TEST_P(RuleTest, GrowthMaskSteersBranching) {
  Genome g(k5);
  g.at(1, 2, 2) = Neuron(0);     // axis x: axon into (2,2,2)
  g.at(2, 2, 2) = (1 << 2) | 1;  // the axon passes growth on toward +y and +x
  g.at(3, 2, 2) = 0;             // ... and (3,2,2) stops it
  auto e = Make();
  e->Load(g);
  e->Grow();
  ASSERT_EQ(At(*e, 2, 2, 2), PackCell(kAxon, 1, 0, 0));
  EXPECT_TRUE(e->Grow());
  EXPECT_EQ(At(*e, 3, 2, 2), PackCell(kAxon, 1, 0, 0));
  EXPECT_EQ(At(*e, 2, 3, 2), PackCell(kAxon, 3, 0, 0));
  EXPECT_EQ(At(*e, 2, 1, 2), PackCell(kBlank, 0, 0, 0));  // mask bit 3 is 0
  EXPECT_EQ(At(*e, 2, 2, 3), PackCell(kBlank, 0, 0, 0));
  EXPECT_FALSE(e->Grow());
}

TEST_P(RuleTest, TwoAxonSignalsAnnihilate) {
  Genome g(k5);
  g.at(1, 2, 2) = Neuron(0);
  g.at(3, 2, 2) = Neuron(0);
  auto e = Make();
  e->Load(g);
  GrowAll(*e);
  EXPECT_EQ(At(*e, 2, 2, 2), PackCell(kBlank, 0, 0, 0));
  EXPECT_EQ(At(*e, 0, 2, 2), PackCell(kAxon, 0, 0, 0));
  EXPECT_EQ(At(*e, 4, 2, 2), PackCell(kAxon, 1, 0, 0));
}

TEST_P(RuleTest, TwoDendriteSignalsAnnihilate) {
  Genome g(k5);
  g.at(2, 1, 2) = Neuron(0);  // dendrites toward +-y, +-z
  g.at(2, 3, 2) = Neuron(0);
  auto e = Make();
  e->Load(g);
  GrowAll(*e);
  EXPECT_EQ(At(*e, 2, 2, 2), PackCell(kBlank, 0, 0, 0));
  EXPECT_EQ(At(*e, 2, 0, 2), PackCell(kDendrite, 2, 0, 0));
}

TEST_P(RuleTest, AxonSignalBeatsDendriteSignal) {
  Genome g(k5);
  g.at(1, 2, 2) = Neuron(0);  // axon growth into (2,2,2) from -x
  g.at(2, 3, 2) = Neuron(0);  // dendrite growth into (2,2,2) from +y
  auto e = Make();
  e->Load(g);
  e->Grow();
  EXPECT_EQ(At(*e, 2, 2, 2), PackCell(kAxon, 1, 0, 0));
}

TEST_P(RuleTest, GrowthStopsAtTheGridEdgeWithoutWrapping) {
  Genome g(k5);
  for (auto& gene : g.genes) gene = 1;  // every cell passes growth on toward +x
  g.at(0, 0, 0) = Neuron(0);
  auto e = Make();
  e->Load(g);
  const int steps = GrowAll(*e);
  EXPECT_EQ(steps, 5);  // the dendrite rows start a step after the axon
  // the axon runs along x to the edge; dendrites start on +y and +z and run along x too
  for (int x = 1; x < 5; ++x) {
    EXPECT_EQ(At(*e, x, 0, 0), PackCell(kAxon, 1, 0, 0)) << x;
    EXPECT_EQ(At(*e, x, 1, 0), PackCell(kDendrite, 1, 0, 0)) << x;
  }
  EXPECT_EQ(At(*e, 0, 1, 0), PackCell(kDendrite, 3, 0, 0));
  // nothing wrapped from x = 4 into the next row or slice
  EXPECT_EQ(At(*e, 0, 2, 0), PackCell(kBlank, 0, 0, 0));
  EXPECT_EQ(At(*e, 0, 1, 1), PackCell(kBlank, 0, 0, 0));
  EXPECT_EQ(Counts(*e), (std::vector<int>{125 - 1 - 4 - 10, 1, 4, 10}));
}

// The signaling layout: T (2,2,2) has axis z, its dendrite D = (3,2,2) takes input from the
// axon (4,2,2) grown from S1 (4,4,2) and from the axon (3,2,3) grown from S2 (3,2,4); D' =
// (3,3,2) is a dendrite beside D whose parent is T's dendrite (2,3,2).
Genome SignalLayout(int t_sign_mask) {
  Genome g(k5);
  g.at(2, 2, 2) = Neuron(2, t_sign_mask);
  g.at(4, 4, 2) = Neuron(1);
  g.at(4, 3, 2) = 1 << 3;  // S1's axon turns toward -y into (4,2,2)
  g.at(3, 2, 4) = Neuron(2);
  g.at(2, 3, 2) = 1 << 0;  // T's dendrite at +y grows D' toward +x
  return g;
}
const int kS1 = k5.index(4, 4, 2);
const int kS2 = k5.index(3, 2, 4);
const int kT = k5.index(2, 2, 2);

TEST_P(RuleTest, SignalLayoutGrowsAsDesigned) {
  auto e = Make();
  e->Load(SignalLayout(0));
  EXPECT_EQ(GrowAll(*e), 2);
  EXPECT_EQ(At(*e, 3, 2, 2), PackCell(kDendrite, 1, 0, 0));
  EXPECT_EQ(At(*e, 4, 3, 2), PackCell(kAxon, 2, 0, 0));
  EXPECT_EQ(At(*e, 4, 2, 2), PackCell(kAxon, 2, 0, 0));
  EXPECT_EQ(At(*e, 3, 2, 3), PackCell(kAxon, 4, 0, 0));
  EXPECT_EQ(At(*e, 3, 3, 2), PackCell(kDendrite, 1, 0, 0));
}

TEST_P(RuleTest, AxonCopiesItsParentAndDendritePassesItsInput) {
  auto e = Make();
  e->Load(SignalLayout(0));
  GrowAll(*e);
  e->Signal({kS1});
  EXPECT_EQ(CellSigOf(e->Cell(kS1)), 1);
  e->Signal({});
  EXPECT_EQ(CellSigOf(e->Cell(kS1)), 0);
  EXPECT_EQ(CellSigOf(At(*e, 4, 3, 2)), 1);
  e->Signal({});
  EXPECT_EQ(CellSigOf(At(*e, 4, 3, 2)), 0);
  EXPECT_EQ(CellSigOf(At(*e, 4, 2, 2)), 1);
  EXPECT_EQ(CellSigOf(At(*e, 3, 3, 2)), 1);  // D' took the axon (4,3,2)'s signal
  e->Signal({});
  EXPECT_EQ(CellSigOf(At(*e, 3, 2, 2)), 1);  // D took the axon (4,2,2)'s signal
  EXPECT_EQ(CellSigOf(At(*e, 4, 2, 2)), 0);
}

void TwoInputsAtD(Engine& e) {
  e.Load(SignalLayout(0));
  while (e.Grow()) {
  }
  e.Signal({kS1});
  e.Signal({kS2});  // both axons beside D carry a 1 after the next step
  e.Signal({});
  ASSERT_EQ(CellSigOf(e.Cell(k5.index(4, 2, 2))), 1);
  ASSERT_EQ(CellSigOf(e.Cell(k5.index(3, 2, 3))), 1);
  ASSERT_EQ(CellSigOf(e.Cell(k5.index(3, 3, 2))), 1);  // D' sends only to its own parent
  e.Signal({});
}

TEST_P(RuleTest, DendriteXorsItsInputsAndDendritesSendOnlyToTheirParent) {
  auto e = Make(2, Dendrite::kXor);
  TwoInputsAtD(*e);
  // 1 ^ 1 from the two axons; a 1 from D' would have made it 1
  EXPECT_EQ(CellSigOf(e->Cell(k5.index(3, 2, 2))), 0);
}

TEST_P(RuleTest, DendriteOrsItsInputsInOrMode) {
  auto e = Make(2, Dendrite::kOr);
  TwoInputsAtD(*e);
  EXPECT_EQ(CellSigOf(e->Cell(k5.index(3, 2, 2))), 1);
}

// With S1 injected on every step, T receives a 1 from D (+x) and from its dendrite (2,3,2)
// (+y) on every step from step 4 on.
std::vector<CellWord> DriveT(Engine& e, int t_sign_mask, int steps) {
  e.Load(SignalLayout(t_sign_mask));
  while (e.Grow()) {
  }
  std::vector<CellWord> t;
  for (int i = 0; i < steps; ++i) {
    e.Signal({kS1});
    t.push_back(e.Cell(kT));
  }
  return t;
}

TEST_P(RuleTest, ExcitatoryInputsAddAndFiringAboveThresholdResets) {
  auto e = Make(2);
  auto t = DriveT(*e, (1 << 0) | (1 << 2), 8);  // +x and +y excitatory
  EXPECT_EQ(t[3], PackCell(kNeuron, 4, 0, 0));  // no input has arrived yet
  EXPECT_EQ(t[4], PackCell(kNeuron, 4, 0, 2));  // s = 2, not above T = 2
  EXPECT_EQ(t[5], PackCell(kNeuron, 4, 1, 0));  // s = 4 > 2: fire, reset
  EXPECT_EQ(t[6], PackCell(kNeuron, 4, 0, 2));
  // now its axons echo the spike back on its own axis faces, whose sign bits are
  // inhibitory: ignored, so s = 4 again
  EXPECT_EQ(t[7], PackCell(kNeuron, 4, 1, 0));
}

TEST_P(RuleTest, ThresholdZeroFiresOnAnyPositiveSum) {
  auto e = Make(0);
  auto t = DriveT(*e, (1 << 0), 6);  // +x excitatory, +y inhibitory: sum 0 each step
  EXPECT_EQ(t[4], PackCell(kNeuron, 4, 0, 0));
  EXPECT_EQ(t[5], PackCell(kNeuron, 4, 0, 0));
  auto e2 = Make(0);
  auto t2 = DriveT(*e2, (1 << 0) | (1 << 2), 6);
  EXPECT_EQ(t2[4], PackCell(kNeuron, 4, 1, 0));
}

TEST_P(RuleTest, InhibitoryInputsSubtractAndSaturateAtMinusEight) {
  auto e = Make(2);
  auto t = DriveT(*e, 0, 10);
  EXPECT_EQ(CellAccOf(t[4]), -2);
  EXPECT_EQ(CellAccOf(t[5]), -4);
  EXPECT_EQ(CellAccOf(t[7]), -8);
  EXPECT_EQ(t[8], PackCell(kNeuron, 4, 0, -8));  // s = -10 saturates
  EXPECT_EQ(t[9], PackCell(kNeuron, 4, 0, -8));
}

TEST_P(RuleTest, InjectFiresANeuronAndResetsItsCounter) {
  auto e = Make(2);
  auto t = DriveT(*e, 0, 6);
  ASSERT_EQ(CellAccOf(t[5]), -4);
  e->Signal({kT});
  EXPECT_EQ(e->Cell(kT), PackCell(kNeuron, 4, 1, 0));
}

TEST_P(RuleTest, InjectIsIgnoredOnNonNeuronCells) {
  auto e = Make();
  e->Load(SignalLayout(0));
  GrowAll(*e);
  const std::vector<CellWord> before = e->Dump();
  e->Signal({k5.index(4, 2, 2), k5.index(3, 2, 2), k5.index(0, 0, 0), k5.index(0, 0, 0)});
  EXPECT_EQ(e->Dump(), before);
}

TEST_P(RuleTest, ClampSilencesAndResetsANeuronAndWinsOverInject) {
  auto e = Make(2);
  auto t = DriveT(*e, 0, 6);
  ASSERT_EQ(CellAccOf(t[5]), -4);
  e->SetClamp({kT});
  e->Signal({kS1, kT});  // T injected and clamped: clamp wins
  EXPECT_EQ(e->Cell(kT), PackCell(kNeuron, 4, 0, 0));
  for (int i = 0; i < 3; ++i) {
    e->Signal({kS1});  // the clamp holds on later steps, with the inhibitory inputs arriving
    EXPECT_EQ(e->Cell(kT), PackCell(kNeuron, 4, 0, 0)) << i;
  }
  e->SetClamp({});  // released: the inputs count again
  e->Signal({kS1});
  EXPECT_EQ(e->Cell(kT), PackCell(kNeuron, 4, 0, -2));
}

TEST_P(RuleTest, ClampIsIgnoredOnNonNeuronCellsAndClearedByLoad) {
  auto e = Make();
  e->Load(SignalLayout(0));
  GrowAll(*e);
  // Clamping the axons and the dendrite changes nothing: S1's spike still travels.
  auto f = Make();
  f->Load(SignalLayout(0));
  GrowAll(*f);
  e->SetClamp({k5.index(4, 3, 2), k5.index(4, 2, 2), k5.index(3, 2, 2), k5.index(0, 0, 0)});
  e->Signal({kS1});
  f->Signal({kS1});
  for (int k = 0; k < 4; ++k) {
    e->SignalSteps(1);
    f->SignalSteps(1);
    EXPECT_EQ(e->Dump(), f->Dump()) << "step " << k;
  }
  // A clamp of S1 set before Load is gone after it: the injected S1 fires.
  e->SetClamp({kS1});
  e->Load(SignalLayout(0));
  GrowAll(*e);
  e->Signal({kS1});
  EXPECT_EQ(CellSigOf(e->Cell(kS1)), 1);
  EXPECT_THROW(e->SetClamp({125}), std::out_of_range);
}

INSTANTIATE_TEST_SUITE_P(Engines, RuleTest, ::testing::Values("reference", "verilator", "packed"),
                         [](const auto& p) { return p.param; });

}  // namespace
}  // namespace codi
