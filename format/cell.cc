#include "format/cell.h"

namespace codi {

std::string Size::str() const {
  return std::to_string(x) + "x" + std::to_string(y) + "x" + std::to_string(z);
}

bool SizeIsValid(const Size& s) {
  return s.x >= 1 && s.x <= kMaxDim && s.y >= 1 && s.y <= kMaxDim && s.z >= 1 && s.z <= kMaxDim;
}

const char* CellTypeName(int type) {
  switch (type & 3) {
    case kBlank:
      return "blank";
    case kNeuron:
      return "neuron";
    case kAxon:
      return "axon";
    default:
      return "dendrite";
  }
}

}  // namespace codi
