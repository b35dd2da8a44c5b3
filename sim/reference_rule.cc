#include "sim/reference_rule.h"

namespace codi::rule {

bool SendsAxonGrowth(int type, int gate, int mask, int e) {
  if (type == kAxon) return (mask >> e) & 1;
  if (type == kNeuron) return Axis(e) == Axis(gate);
  return false;
}

bool SendsDendriteGrowth(int type, int gate, int mask, int e) {
  if (type == kDendrite) return (mask >> e) & 1;
  if (type == kNeuron) return Axis(e) != Axis(gate);
  return false;
}

bool PassesSignal(int type, int gate, int d) {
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

int AxonSignal(int gate, const int rx[kDirections]) { return rx[gate]; }

int DendriteSignal(int gate, const int rx[kDirections], Dendrite mode) {
  int v = 0;
  for (int d = 0; d < kDirections; ++d) {
    if (d == gate) continue;
    v = mode == Dendrite::kXor ? (v ^ rx[d]) : (v | rx[d]);
  }
  return v;
}

NeuronNext NeuronStep(int gate, int mask, int acc, const int rx[kDirections], int threshold,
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
