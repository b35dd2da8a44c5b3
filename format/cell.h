// cell.h: the CoDi-1Bit grid size, directions and the canonical 10-bit cell word (spec 1-3).
#ifndef CODI_FORMAT_CELL_H_
#define CODI_FORMAT_CELL_H_

#include <cstdint>
#include <string>

namespace codi {

// Grid size; every dimension is 1..64 (spec section 1).
struct Size {
  int x = 5;
  int y = 5;
  int z = 5;

  int cells() const { return x * y * z; }
  int index(int cx, int cy, int cz) const { return cx + x * (cy + y * cz); }
  bool operator==(const Size& o) const { return x == o.x && y == o.y && z == o.z; }
  bool operator!=(const Size& o) const { return !(*this == o); }
  std::string str() const;  // "XxYxZ"
};

inline constexpr int kMaxDim = 64;
bool SizeIsValid(const Size& s);

// How a dendrite cell combines what its children send (spec section 6): XOR (CoDi-1Bit) or OR.
enum class Dendrite { kXor, kOr };

// The neuron threshold T (spec section 6): 0..kMaxThreshold, kDefaultThreshold unless given.
inline constexpr int kMaxThreshold = 6;
inline constexpr int kDefaultThreshold = 2;

// A machine's parameters (spec section 6): its grid, threshold and dendrite mode.
struct MachineParams {
  Size size;
  int threshold = kDefaultThreshold;  // T, 0..kMaxThreshold
  Dendrite dendrite = Dendrite::kXor;
};

// Directions d: 0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z.
inline constexpr int kDirections = 6;
constexpr int Opp(int d) { return d ^ 1; }
constexpr int Axis(int d) { return d >> 1; }
// The index of cell i's neighbour in direction d, or -1 outside the grid (no wrap-around).
int NeighbourOf(const Size& s, int i, int d);

enum CellType : std::uint8_t { kBlank = 0, kNeuron = 1, kAxon = 2, kDendrite = 3 };

// The canonical cell word: type bits 1..0, gate 4..2, sig 5, acc 9..6 (two's complement).
using CellWord = std::uint16_t;

constexpr CellWord PackCell(int type, int gate, int sig, int acc) {
  return static_cast<CellWord>((type & 3) | ((gate & 7) << 2) | ((sig & 1) << 5) |
                               ((acc & 15) << 6));
}
constexpr int CellTypeOf(CellWord w) { return w & 3; }
constexpr int CellGateOf(CellWord w) { return (w >> 2) & 7; }
constexpr int CellSigOf(CellWord w) { return (w >> 5) & 1; }
constexpr int CellAccOf(CellWord w) {
  return static_cast<int>((w >> 6) & 15) - (((w >> 9) & 1) ? 16 : 0);
}

// Gene byte fields (spec section 2).
constexpr int GeneMask(std::uint8_t g) { return g & 63; }
constexpr int GeneSeed(std::uint8_t g) { return g >> 6; }

const char* CellTypeName(int type);
// "+x", "-x", "+y", "-y", "+z", "-z" for direction d.
const char* DirectionName(int d);
// "xor" or "or", as the command lines and files spell the dendrite mode.
const char* DendriteName(Dendrite mode);

}  // namespace codi

#endif  // CODI_FORMAT_CELL_H_
