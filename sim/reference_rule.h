// reference_rule.h: the rule of spec sections 5-7 for one cell, as the reference engine applies
// it cell by cell; the analysis (analysis/) and the packed kernels' tests read the rule from here.
// Inline, so that the reference engine's loops over the cells inline it.
#ifndef CODI_SIM_REFERENCE_RULE_H_
#define CODI_SIM_REFERENCE_RULE_H_

#include "format/cell.h"

namespace codi::rule {

// Spec 5: does a cell (its type, gate and gene mask M) send an axon (dendrite) growth signal
// toward its neighbour in direction e? Cell: any type with members type, gate and mask.
template <class Cell>
inline bool SendsAxonGrowth(const Cell& c, int e) {
  if (c.type == kAxon) return (c.mask >> e) & 1;
  if (c.type == kNeuron) return Axis(e) == Axis(c.gate);
  return false;
}

template <class Cell>
inline bool SendsDendriteGrowth(const Cell& c, int e) {
  if (c.type == kDendrite) return (c.mask >> e) & 1;
  if (c.type == kNeuron) return Axis(e) != Axis(c.gate);
  return false;
}

// Spec 6: does a cell of this type and gate pass its signal to its neighbour in direction d? An
// AXON to every neighbour, a DENDRITE to its parent (its gate), a NEURON along its axon axis.
inline bool PassesSignal(int type, int gate, int d) {
  switch (type) {
    case kAxon:
      return true;
    case kDendrite:
      return gate == d;
    case kNeuron:
      return Axis(d) == Axis(gate);
    default:
      return false;
  }
}

// Spec 6: the next signal of an AXON with this gate, or of a DENDRITE, from what it receives
// from each direction (rx[d], 0 or 1).
inline int AxonSignal(int gate, const int rx[kDirections]) { return rx[gate]; }

inline int DendriteSignal(int gate, const int rx[kDirections], Dendrite mode) {
  int v = 0;
  for (int d = 0; d < kDirections; ++d) {
    if (d == gate) continue;
    v = mode == Dendrite::kXor ? (v ^ rx[d]) : (v | rx[d]);
  }
  return v;
}

// Spec 6 and 7: a NEURON's next signal and counter. mask bit d: the input from d is excitatory
// (else inhibitory); the faces on its axon axis are not inputs. An injected neuron fires and
// resets; a clamped one is silent and resets, injected or not.
struct NeuronNext {
  int sig = 0;
  int acc = 0;
};
inline NeuronNext NeuronStep(int gate, int mask, int acc, const int rx[kDirections], int threshold,
                             bool injected, bool clamped) {
  if (clamped) return {0, 0};  // clamp wins over inject
  if (injected) return {1, 0};
  int s = acc;
  for (int d = 0; d < kDirections; ++d) {
    if (Axis(d) == Axis(gate)) continue;  // its own axon faces are not inputs
    s += ((mask >> d) & 1) ? rx[d] : -rx[d];
  }
  if (s > threshold) return {1, 0};
  if (s < -8) return {0, -8};
  return {0, s};
}

}  // namespace codi::rule

#endif  // CODI_SIM_REFERENCE_RULE_H_
