// The packed kernels' three signaling logics (sim/packed_kernel.h) on every one-cell input a
// grown machine can give them, against the rule written as plain arithmetic (spec 6 and 7): the
// mux (one multiplexer per input, then one carry-save adder over them and the counter), the tree
// (one carry-save adder over the counter and the masked inputs) and the adders (counts, then an
// adder and a subtractor), for every threshold and both dendrite modes, on the records the
// engine builds (with a neuron's constant inputs and bias, BalanceInputs). 64 inputs per word, one
// per bit; the generic build of the kernel header, whose logic is the same bitwise formulas the
// other instruction sets compute with wider registers.
#define CODI_KERNEL_NS signal_logic_test
#define CODI_KERNEL_ISA "test"
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "sim/packed_kernel.h"

namespace codi::packed::signal_logic_test {
namespace {

using W = VecOf<1>::type;

// One cell's signaling input: neighbour signals, the record's links and its counter.
struct Input {
  int sig = 0;      // bit d: the neighbour in direction d fires
  int pass = 0;     // bit d: taken from d (as excitatory in a neuron)
  int inhibit = 0;  // bit d: a neuron's inhibitory input from d
  bool neuron = false;
  int acc = 0;  // -8..7
};

// Every record a grown cell can have: a neuron takes its inputs from the four directions off
// its axon axis, each excitatory, inhibitory or not linked; any other cell takes plain inputs
// from any directions (an AXON one, a DENDRITE up to five; all six masks cover both) and keeps
// its counter at zero.
std::vector<Input> AllInputs() {
  std::vector<Input> out;
  for (int sig = 0; sig < 64; ++sig) {
    for (int pass = 0; pass < 64; ++pass) out.push_back({sig, pass, 0, false, 0});
    for (int axis = 0; axis < 3; ++axis) {
      int off[4], n = 0;
      for (int d = 0; d < 6; ++d) {
        if (d / 2 != axis) off[n++] = d;
      }
      for (int links = 0; links < 81; ++links) {
        int pass = 0, inhibit = 0, l = links;
        for (int k = 0; k < 4; ++k, l /= 3) {
          if (l % 3 == 1) pass |= 1 << off[k];
          if (l % 3 == 2) inhibit |= 1 << off[k];
        }
        for (int acc = -8; acc < 8; ++acc) out.push_back({sig, pass, inhibit, true, acc});
      }
    }
  }
  return out;
}

// The rule as arithmetic: the next signal and counter.
void Rule(const Input& in, int threshold, bool dendrite_or, int* sig, int* acc) {
  const int e = __builtin_popcount(static_cast<unsigned>(in.sig & in.pass));
  const int i = __builtin_popcount(static_cast<unsigned>(in.sig & in.inhibit));
  if (!in.neuron) {
    *sig = dendrite_or ? (e > 0) : (e & 1);
    *acc = 0;
    return;
  }
  const int s = in.acc + e - i;
  *sig = s > threshold;
  *acc = s > threshold ? 0 : (s < -8 ? -8 : s);
}

// Inputs [base, base + 64) as one word per record vector (one input per bit), the links
// balanced as the engine's records are (BalanceInputs) when `balanced`.
struct Words {
  W s[6] = {}, rec[kRecord] = {}, acc[4] = {};
};
Words Pack(const std::vector<Input>& inputs, std::size_t base, bool balanced) {
  Words w;
  const std::size_t n = std::min<std::size_t>(64, inputs.size() - base);
  for (std::size_t j = 0; j < n; ++j) {
    const Input& in = inputs[base + j];
    const std::uint64_t bit = std::uint64_t{1} << j;
    for (int d = 0; d < 6; ++d) {
      if ((in.sig >> d) & 1) w.s[d][0] |= bit;
      if ((in.pass >> d) & 1) w.rec[kPass + d][0] |= bit;
      if ((in.inhibit >> d) & 1) w.rec[kInhibit + d][0] |= bit;
    }
    if (in.neuron) w.rec[kNeuron][0] |= bit;
    for (int k = 0; k < 4; ++k) {
      if ((in.acc >> k) & 1) w.acc[k][0] |= bit;
    }
  }
  if (balanced) w.rec[kBias] = BalanceInputs(w.rec[kNeuron], w.rec + kPass, w.rec + kInhibit);
  return w;
}

template <class Logic>
void Check(const Logic& logic, const std::vector<Input>& inputs, int threshold, bool dendrite_or,
           const char* name, bool balanced = true) {
  int wrong = 0;
  for (std::size_t base = 0; base < inputs.size(); base += 64) {
    Words w = Pack(inputs, base, balanced);
    W* s = w.s;
    W* rec = w.rec;
    W* acc = w.acc;
    const std::size_t n = std::min<std::size_t>(64, inputs.size() - base);
    const W out = logic(
        s, [&rec](int k) { return rec[k]; }, acc);
    for (std::size_t j = 0; j < n && wrong < 5; ++j) {
      int want_sig, want_acc;
      Rule(inputs[base + j], threshold, dendrite_or, &want_sig, &want_acc);
      const int got_sig = static_cast<int>((out[0] >> j) & 1);
      int got_acc = 0;
      for (int k = 0; k < 4; ++k) got_acc |= static_cast<int>((acc[k][0] >> j) & 1) << k;
      if (got_acc >= 8) got_acc -= 16;
      if (got_sig != want_sig || got_acc != want_acc) {
        const Input& in = inputs[base + j];
        ADD_FAILURE() << name << " T=" << threshold << (dendrite_or ? " or" : " xor") << ": sig "
                      << in.sig << " pass " << in.pass << " inhibit " << in.inhibit << " neuron "
                      << in.neuron << " acc " << in.acc << ": got " << got_sig << "/" << got_acc
                      << ", want " << want_sig << "/" << want_acc;
        ++wrong;
      }
    }
  }
}

// A neuron's constant inputs lie in directions it takes nothing from, every link stays, and
// inhibitory plus constant inputs plus twice the bias make 4; other cells are unchanged.
TEST(SignalLogic, BalancingAddsConstantInputsUntilTheInhibitoryCountIsFour) {
  const std::vector<Input> inputs = AllInputs();
  int wrong = 0;
  for (std::size_t base = 0; base < inputs.size() && wrong < 5; base += 64) {
    const Words w = Pack(inputs, base, true);
    const std::size_t n = std::min<std::size_t>(64, inputs.size() - base);
    for (std::size_t j = 0; j < n; ++j) {
      const Input& in = inputs[base + j];
      auto bit = [&](int k) { return static_cast<int>((w.rec[k][0] >> j) & 1); };
      int pass = 0, inhibit = 0;
      for (int d = 0; d < 6; ++d) {
        pass |= bit(kPass + d) << d;
        inhibit |= bit(kInhibit + d) << d;
      }
      const int constant = pass & inhibit;
      const int sum = __builtin_popcount(static_cast<unsigned>(in.inhibit)) +
                      __builtin_popcount(static_cast<unsigned>(constant)) + 2 * bit(kBias);
      const bool ok =
          in.neuron ? ((constant & (in.pass | in.inhibit)) == 0 && (pass & ~constant) == in.pass &&
                       (inhibit & ~constant) == in.inhibit && sum == 4)
                    : (pass == in.pass && inhibit == 0 && bit(kBias) == 0);
      if (!ok) {
        ADD_FAILURE() << "neuron " << in.neuron << " pass " << in.pass << " inhibit " << in.inhibit
                      << ": balanced to pass " << pass << " inhibit " << inhibit << " bias "
                      << bit(kBias);
        ++wrong;
      }
    }
  }
}

TEST(SignalLogic, EveryLogicFollowsTheRuleOnEveryInput) {
  const std::vector<Input> inputs = AllInputs();
  ASSERT_EQ(inputs.size(), 64u * (64 + 3 * 81 * 16));
  for (int t = 0; t <= 6; ++t) {
    Check(Adders<false, W>(t), inputs, t, false, "adders");
    Check(Adders<true, W>(t), inputs, t, true, "adders");
    Check(Adders<false, W>(t), inputs, t, false, "adders (unbalanced)", false);
    Check(Tree<false, W, VecThreshold<W, 14>>(t), inputs, t, false, "tree (threshold at run time)");
    Check(Tree<true, W, VecThreshold<W, 14>>(t), inputs, t, true, "tree (threshold at run time)");
    Check(Tree<false, W, VecThreshold<W, 14>>(t), inputs, t, false, "tree (unbalanced)", false);
    Check(MuxTree<false, W, VecThreshold<W, 12>>(t), inputs, t, false,
          "mux (threshold at run time)");
    Check(MuxTree<true, W, VecThreshold<W, 12>>(t), inputs, t, true, "mux (threshold at run time)");
  }
}

template <int kT>
void CheckCompiled(const std::vector<Input>& inputs) {
  Check(Tree<false, W, ConstThreshold<kT, 14>>(kT), inputs, kT, false, "tree");
  Check(Tree<true, W, ConstThreshold<kT, 14>>(kT), inputs, kT, true, "tree");
  Check(MuxTree<false, W, ConstThreshold<kT, 12>>(kT), inputs, kT, false, "mux");
  Check(MuxTree<true, W, ConstThreshold<kT, 12>>(kT), inputs, kT, true, "mux");
}

TEST(SignalLogic, TheTreeAndMuxWithEachCompiledThresholdFollowTheRule) {
  const std::vector<Input> inputs = AllInputs();
  CheckCompiled<0>(inputs);
  CheckCompiled<1>(inputs);
  CheckCompiled<2>(inputs);
  CheckCompiled<3>(inputs);
  CheckCompiled<4>(inputs);
  CheckCompiled<5>(inputs);
  CheckCompiled<6>(inputs);
}

}  // namespace
}  // namespace codi::packed::signal_logic_test
