// The packed kernels' signaling step (sim/packed_signal.h: one multiplexer per input, then one
// carry-save adder over them and the counter) on every one-cell input a grown machine can give
// it, against the reference engine's rule for one cell (sim/reference_rule.h), for every
// threshold and both dendrite modes, on the records the engine builds (with a neuron's constant
// inputs and bias, BalanceInputs). 64 inputs per word, one per bit; the generic build of the
// kernel headers, whose logic is the same bitwise formulas the other instruction sets compute
// with wider registers.
#define CODI_KERNEL_NS signal_logic_test
#define CODI_KERNEL_ISA "test"
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "sim/packed_kernel.h"
#include "sim/reference_rule.h"

namespace codi::packed::signal_logic_test {
namespace {

using W = VectorOf<8>::type;

// One cell's signaling input: neighbour signals, the record's links and its counter.
struct Input {
  int sig = 0;      // bit d: the neighbour in direction d fires
  int pass = 0;     // bit d: taken from d (as excitatory in a neuron)
  int inhibit = 0;  // bit d: a neuron's inhibitory input from d
  bool neuron = false;
  int acc = 0;   // -8..7
  int axis = 0;  // a neuron's axon axis
};

// Every record a grown cell can have: a neuron takes its inputs from the four directions off
// its axon axis, each excitatory, inhibitory or not linked; any other cell takes plain inputs
// from any directions but one (an AXON one, a DENDRITE up to five) and keeps its counter at zero.
std::vector<Input> AllInputs() {
  std::vector<Input> out;
  for (int sig = 0; sig < 64; ++sig) {
    for (int pass = 0; pass < 63; ++pass) out.push_back({sig, pass, 0, false, 0, 0});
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
        for (int acc = -8; acc < 8; ++acc) out.push_back({sig, pass, inhibit, true, acc, axis});
      }
    }
  }
  return out;
}

// The reference rule's next signal and counter for the cell an input stands for: a neuron
// excited from its pass directions and inhibited from the others it is linked to (what an
// unlinked neighbour sends never arrives); any other cell a DENDRITE whose parent is the first
// direction it takes nothing from (with one input it is also the AXON of that input).
void Rule(const Input& in, int threshold, bool dendrite_or, int* sig, int* acc) {
  int rx[kDirections];
  for (int d = 0; d < kDirections; ++d) {
    const bool linked = ((in.pass | in.inhibit) >> d) & 1;
    rx[d] = linked || (in.neuron && d / 2 == in.axis) ? (in.sig >> d) & 1 : 0;
  }
  if (in.neuron) {
    const rule::NeuronNext n =
        rule::NeuronStep(2 * in.axis, in.pass, in.acc, rx, threshold, false, false);
    *sig = n.sig;
    *acc = n.acc;
    return;
  }
  int gate = 0;
  while ((in.pass >> gate) & 1) ++gate;
  *sig = rule::DendriteSignal(gate, rx, dendrite_or ? Dendrite::kOr : Dendrite::kXor);
  if (__builtin_popcount(static_cast<unsigned>(in.pass)) == 1) {
    const int from = __builtin_ctz(static_cast<unsigned>(in.pass));
    EXPECT_EQ(*sig, rule::AxonSignal(from, rx));
  }
  *acc = 0;
}

// Inputs [base, base + 64) as one word per record vector (one input per bit), the links
// balanced as the engine's records are (BalanceInputs).
struct Words {
  W s[6] = {}, rec[kRecord] = {}, acc[4] = {};
};
Words Pack(const std::vector<Input>& inputs, std::size_t base) {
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
  w.rec[kBias] = BalanceInputs(w.rec[kNeuron], w.rec + kPass, w.rec + kInhibit);
  return w;
}

template <class Logic>
void Check(const Logic& logic, const std::vector<Input>& inputs, int threshold, bool dendrite_or,
           const char* name) {
  int wrong = 0;
  for (std::size_t base = 0; base < inputs.size(); base += 64) {
    Words w = Pack(inputs, base);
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
    const Words w = Pack(inputs, base);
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

TEST(SignalLogic, TheStepWithTheThresholdAtRunTimeFollowsTheRuleOnEveryInput) {
  const std::vector<Input> inputs = AllInputs();
  ASSERT_EQ(inputs.size(), 64u * (63 + 3 * 81 * 16));
  for (int t = 0; t <= 6; ++t) {
    Check(MuxLogic<false, W, VecThreshold<W, kMuxBase>>(t), inputs, t, false, "xor");
    Check(MuxLogic<true, W, VecThreshold<W, kMuxBase>>(t), inputs, t, true, "or");
  }
}

template <int kT>
void CheckCompiled(const std::vector<Input>& inputs) {
  Check(MuxLogic<false, W, ConstThreshold<kT, kMuxBase>>(kT), inputs, kT, false, "xor, compiled");
  Check(MuxLogic<true, W, ConstThreshold<kT, kMuxBase>>(kT), inputs, kT, true, "or, compiled");
}

TEST(SignalLogic, TheStepWithEachCompiledThresholdFollowsTheRule) {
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
