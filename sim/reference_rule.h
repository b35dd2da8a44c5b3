// reference_rule.h: the rule of spec sections 5-7 for one cell, as the reference engine applies
// it cell by cell; the analysis (analysis/) and the packed kernels' tests read the rule from here.
#ifndef CODI_SIM_REFERENCE_RULE_H_
#define CODI_SIM_REFERENCE_RULE_H_

#include "format/cell.h"

namespace codi::rule {

// Spec 5: does a cell of this type, gate and gene mask send an axon (dendrite) growth signal
// toward its neighbour in direction e?
bool SendsAxonGrowth(int type, int gate, int mask, int e);
bool SendsDendriteGrowth(int type, int gate, int mask, int e);

// Spec 6: does a cell of this type and gate pass its signal to its neighbour in direction d? An
// AXON to every neighbour, a DENDRITE to its parent (its gate), a NEURON along its axon axis.
bool PassesSignal(int type, int gate, int d);

// Spec 6: the next signal of an AXON with this gate, or of a DENDRITE, from what it receives
// from each direction (rx[d], 0 or 1).
int AxonSignal(int gate, const int rx[kDirections]);
int DendriteSignal(int gate, const int rx[kDirections], Dendrite mode);

// Spec 6 and 7: a NEURON's next signal and counter. mask bit d: the input from d is excitatory
// (else inhibitory); the faces on its axon axis are not inputs. An injected neuron fires and
// resets; a clamped one is silent and resets, injected or not.
struct NeuronNext {
  int sig = 0;
  int acc = 0;
};
NeuronNext NeuronStep(int gate, int mask, int acc, const int rx[kDirections], int threshold,
                      bool injected, bool clamped);

}  // namespace codi::rule

#endif  // CODI_SIM_REFERENCE_RULE_H_
