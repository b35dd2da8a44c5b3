#include "format/cell.h"

namespace codi {

std::string Size::str() const {
  return std::to_string(x) + "x" + std::to_string(y) + "x" + std::to_string(z);
}

bool SizeIsValid(const Size& s) {
  return s.x >= 1 && s.x <= kMaxDim && s.y >= 1 && s.y <= kMaxDim && s.z >= 1 && s.z <= kMaxDim;
}

int NeighbourOf(const Size& s, int i, int d) {
  int x = i % s.x;
  int y = (i / s.x) % s.y;
  int z = i / (s.x * s.y);
  switch (d) {
    case 0:
      ++x;
      break;
    case 1:
      --x;
      break;
    case 2:
      ++y;
      break;
    case 3:
      --y;
      break;
    case 4:
      ++z;
      break;
    default:
      --z;
      break;
  }
  if (x < 0 || x >= s.x || y < 0 || y >= s.y || z < 0 || z >= s.z) return -1;
  return s.index(x, y, z);
}

const char* DirectionName(int d) {
  static const char* const kNames[kDirections] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  return kNames[d];
}

const char* DendriteName(Dendrite mode) { return mode == Dendrite::kOr ? "or" : "xor"; }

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
