// The network read from a grown module: a hand-built genome whose graph is known, and the graph
// checked against the machine: one spike injected into one neuron of an otherwise silent
// module must reach exactly the neurons, faces and steps the links and delays predict, on
// every engine, both dendrite modes.
#include "analysis/network.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "format/random_genome.h"
#include "sim/engine_factory.h"
#include "sim/verilator_engine.h"

namespace codi {
namespace {

std::vector<CellWord> Grown(const std::string& engine, const Genome& g, const MachineParams& p) {
  auto e = MakeEngine(engine, p);
  e->Load(g);
  while (e->Grow()) {
  }
  return e->Dump();
}

// A (cell 0, axon axis x) grows axon cells 1 and 2 along +x; B (cell 4, axis y) grows dendrite
// cell 3 toward -x; axon cell 2 touches dendrite cell 3: one path, delay 2 + 1 + 1.
Genome Line(bool excitatory) {
  Genome g(Size{5, 1, 1});
  g.genes = {0x40, 0x01, 0x00, 0x00, static_cast<std::uint8_t>(excitatory ? 0x82 : 0x80)};
  return g;
}

TEST(Network, AHandBuiltLine) {
  MachineParams p;
  p.size = {5, 1, 1};
  for (bool excitatory : {true, false}) {
    const Network net =
        ExtractNetwork(Grown("reference", Line(excitatory), p), Line(excitatory), Dendrite::kXor);
    ASSERT_EQ(net.neurons.size(), 2u);
    EXPECT_EQ(net.neurons[0].cell, 0);
    EXPECT_EQ(net.neurons[0].axis, 0);
    EXPECT_EQ(net.neurons[0].axon_cells, (std::vector<int>{1, 2}));
    EXPECT_TRUE(net.neurons[0].dendrite_cells.empty());
    EXPECT_EQ(net.neurons[1].axis, 1);
    EXPECT_EQ(net.neurons[1].dendrite_cells, (std::vector<int>{3}));
    EXPECT_EQ(net.owner, (std::vector<int>{1, 1, 1, 2, 2}));
    ASSERT_EQ(net.links.size(), 1u);
    const Link& l = net.links[0];
    EXPECT_EQ(l.from, 1);
    EXPECT_EQ(l.to, 2);
    EXPECT_EQ(l.face, 1);  // -x: B takes the spike from its -x neighbour
    EXPECT_EQ(l.sign, excitatory ? 1 : -1);
    EXPECT_EQ(l.delays, (std::vector<int>{4}));
    EXPECT_EQ(PredictedReceptions(net, 1), (std::vector<Reception>{{4, 1, 1}}));
    EXPECT_TRUE(PredictedReceptions(net, 2).empty());  // B's axon axis leaves the grid
  }
}

// A hand-built state (5x3x1): A (2,0) with axon axis x grows axon cells (1,0) and (3,0), and
// from them (1,1) and (3,1), which touch B (2,1, axis z) on its -x and +x faces and B's
// dendrite tree on its +y face: root (2,2), children (1,2) and (3,2). So A -> B has a direct
// path of delay 3 on each x face, and two paths of delay 2 + 1 + 2 = 5 into the shared tree on
// +y, which XOR cancels and OR merges. E (0,2), axis y, has no neighbour on its axis and its
// only neighbour, a dendrite, sends to its parent alone: E has no link in or out.
TEST(Network, ASharedDendriteTreeWithTwoContactsOfEqualDelay) {
  const Size s{5, 3, 1};
  std::vector<CellWord> st(static_cast<std::size_t>(s.cells()), PackCell(kBlank, 0, 0, 0));
  auto at = [&](int x, int y) -> CellWord& {
    return st[static_cast<std::size_t>(s.index(x, y, 0))];
  };
  at(2, 0) = PackCell(kNeuron, 0, 0, 0);    // A, axis x
  at(1, 0) = PackCell(kAxon, 0, 0, 0);      // parent +x: A
  at(3, 0) = PackCell(kAxon, 1, 0, 0);      // parent -x: A
  at(1, 1) = PackCell(kAxon, 3, 0, 0);      // parent -y: (1,0)
  at(3, 1) = PackCell(kAxon, 3, 0, 0);      // parent -y: (3,0)
  at(2, 1) = PackCell(kNeuron, 4, 0, 0);    // B, axis z
  at(2, 2) = PackCell(kDendrite, 3, 0, 0);  // parent -y: B
  at(1, 2) = PackCell(kDendrite, 0, 0, 0);  // parent +x: (2,2)
  at(3, 2) = PackCell(kDendrite, 1, 0, 0);  // parent -x: (2,2)
  at(0, 2) = PackCell(kNeuron, 2, 0, 0);    // E, axis y: it sends nowhere
  Genome g(s);
  g.genes[static_cast<std::size_t>(s.index(2, 1, 0))] = (1 << 1) | (1 << 2);  // -x, +y excitatory
  for (Dendrite mode : {Dendrite::kXor, Dendrite::kOr}) {
    const Network net = ExtractNetwork(st, g, mode);
    ASSERT_EQ(net.neurons.size(), 3u);  // A = 1 (cell 2), B = 2 (cell 7), E = 3 (cell 10)
    EXPECT_EQ(net.neurons[0].axon_cells, (std::vector<int>{1, 3, 6, 8}));
    EXPECT_EQ(net.neurons[1].dendrite_cells, (std::vector<int>{11, 12, 13}));
    ASSERT_EQ(net.links.size(), 3u);
    // (from, to, face): +x (0) inhibitory, -x (1) excitatory, +y (2) excitatory.
    EXPECT_EQ(net.links[0].face, 0);
    EXPECT_EQ(net.links[0].sign, -1);
    EXPECT_EQ(net.links[0].delays, (std::vector<int>{3}));
    EXPECT_EQ(net.links[1].face, 1);
    EXPECT_EQ(net.links[1].sign, 1);
    EXPECT_EQ(net.links[2].face, 2);
    EXPECT_EQ(net.links[2].delays, (std::vector<int>{5, 5}));
    const int arrives = mode == Dendrite::kXor ? 0 : 1;
    EXPECT_EQ(net.links[2].net, (std::vector<std::pair<int, int>>{{5, arrives}}));
    std::vector<Reception> want{{3, 1, 0}, {3, 1, 1}};
    if (arrives) want.push_back({5, 1, 2});
    EXPECT_EQ(PredictedReceptions(net, 1), want);
    EXPECT_TRUE(PredictedReceptions(net, 3).empty());
    // On a path from A to B: A and B, not E. Only links that carry count.
    EXPECT_EQ(OnPaths(net, {1}, {2}), (std::vector<bool>{true, true, false}));
    EXPECT_EQ(OnPaths(net, {3}, {2}), (std::vector<bool>{false, false, false}));
  }
}

// A neuron whose own axon touches its own dendrite (3x3x1): N (1,1), axis x, axon cells (2,1)
// and (2,2); its dendrite (1,2) on its +y face touches the axon cell (2,2): a self-link of delay
// 2 + 1 + 1 on +y, inhibitory (N's +y sign bit is 0).
TEST(Network, ASelfLink) {
  const Size s{3, 3, 1};
  std::vector<CellWord> st(static_cast<std::size_t>(s.cells()), PackCell(kBlank, 0, 0, 0));
  auto at = [&](int x, int y) -> CellWord& {
    return st[static_cast<std::size_t>(s.index(x, y, 0))];
  };
  at(1, 1) = PackCell(kNeuron, 0, 0, 0);
  at(2, 1) = PackCell(kAxon, 1, 0, 0);      // parent -x: N
  at(2, 2) = PackCell(kAxon, 3, 0, 0);      // parent -y: (2,1)
  at(1, 2) = PackCell(kDendrite, 3, 0, 0);  // parent -y: N
  const Network net = ExtractNetwork(st, Genome(s), Dendrite::kXor);
  ASSERT_EQ(net.links.size(), 1u);
  EXPECT_EQ(net.links[0].from, 1);
  EXPECT_EQ(net.links[0].to, 1);
  EXPECT_EQ(net.links[0].face, 2);
  EXPECT_EQ(net.links[0].sign, -1);
  EXPECT_EQ(net.links[0].delays, (std::vector<int>{4}));
  EXPECT_EQ(net.owner, (std::vector<int>{0, 0, 0, 0, 1, 1, 0, 1, 1}));
}

// The receptions a spike of neuron k (index) gives in the machine, lane by lane, compared with
// the prediction, up to the step before any neuron fires again. Returns how many were seen.
int CheckImpulses(const std::string& engine, const Genome& g, const MachineParams& p,
                  const Network& net, const std::vector<int>& sources) {
  EngineOptions o;
  o.lanes = static_cast<int>(sources.size());
  auto e = MakeEngine(engine, p, o);
  e->Load(g);
  while (e->Grow()) {
  }
  LaneInject inject(sources.size());
  for (std::size_t l = 0; l < sources.size(); ++l) {
    inject[l] = {net.neurons[static_cast<std::size_t>(sources[l])].cell};
  }
  e->SignalLanes(inject, 1);
  std::vector<std::vector<Reception>> seen(sources.size());
  std::vector<int> last(sources.size(), -1);  // the last step compared, per lane
  const int limit = 3 * p.size.cells() + 8;
  for (int step = 1; step <= limit; ++step) {
    bool all_done = true;
    for (std::size_t l = 0; l < sources.size(); ++l) {
      if (last[l] >= 0) continue;
      const std::vector<CellWord> state = e->Dump(static_cast<int>(l));
      bool fired = false, any = false;
      for (CellWord w : state) {
        any = any || CellSigOf(w);
        if (CellTypeOf(w) == kNeuron) fired = fired || (step > 1 && CellSigOf(w));
      }
      if (fired || !any) {  // a second spike, or nothing left moving
        last[l] = step - 1;
        continue;
      }
      all_done = false;
      const std::vector<int> rx = NeuronReceptions(state, p.size);
      for (std::size_t b = 0; b < rx.size(); ++b) {
        for (int f = 0; f < kDirections; ++f) {
          if ((rx[b] >> f) & 1) seen[l].push_back({step, static_cast<int>(b), f});
        }
      }
    }
    if (all_done) break;
    e->SignalSteps(1);
  }
  int count = 0;
  for (std::size_t l = 0; l < sources.size(); ++l) {
    if (last[l] < 0) last[l] = limit;
    std::vector<Reception> want;
    for (const Reception& r : PredictedReceptions(net, sources[l] + 1)) {
      if (r.step <= last[l]) want.push_back(r);
    }
    EXPECT_EQ(seen[l], want) << engine << " " << p.size.str() << " neuron " << sources[l] + 1
                             << " (cell " << net.neurons[static_cast<std::size_t>(sources[l])].cell
                             << "), compared up to step " << last[l];
    count += static_cast<int>(seen[l].size());
  }
  return count;
}

TEST(Network, ASpikeReachesWhatTheLinksPredictOnEveryEngine) {
  std::vector<Size> sizes{{5, 5, 5}, {7, 3, 5}, {8, 8, 8}};
  int receptions = 0, cancelled = 0, merged = 0, self = 0, links = 0;
  std::uint64_t seed = 1;
  for (const Size& size : sizes) {
    for (Dendrite d : {Dendrite::kXor, Dendrite::kOr}) {
      for (int rep = 0; rep < 3; ++rep, ++seed) {
        MachineParams p;
        p.size = size;
        p.dendrite = d;
        p.threshold = 6;  // few neurons fire on their own: long impulse responses
        const Genome g = RandomGenome(size, seed, 0.06 + 0.04 * rep);
        const Network net = ExtractNetwork(Grown("reference", g, p), g, d);
        std::vector<int> sources;
        for (std::size_t k = 0; k < net.neurons.size() && sources.size() < 24; ++k) {
          sources.push_back(static_cast<int>(k));
        }
        if (sources.empty()) continue;
        for (const Link& l : net.links) {
          ++links;
          self += l.from == l.to;
          for (std::size_t k = 1; k < l.delays.size(); ++k) {
            if (l.delays[k] == l.delays[k - 1]) (d == Dendrite::kXor ? cancelled : merged)++;
          }
        }
        for (const std::string& engine : EngineNames()) {
          const bool built = engine != "verilator" || [&] {
            for (const Size& s : VerilatorSizes()) {
              if (s == size) return true;
            }
            return false;
          }();
          if (built) receptions += CheckImpulses(engine, g, p, net, sources);
        }
      }
    }
  }
  // The cases exercise what they are meant to: spikes that arrive, equal-delay paths that
  // cancel (XOR) or merge (OR), and neurons that reach themselves.
  EXPECT_GT(receptions, 100);
  EXPECT_GT(links, 50);
  EXPECT_GT(cancelled, 0);
  EXPECT_GT(merged, 0);
  EXPECT_GT(self, 0);
}

}  // namespace
}  // namespace codi
