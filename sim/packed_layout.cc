#include "sim/packed_layout.h"

#include <algorithm>

namespace codi::packed {

CellGeometry::CellGeometry(int gx, int gy, int gz) : x(gx), y(gy), z(gz) {
  cells = x * y * z;
  vectors = (cells + 7) / 8;
  halo = (x * y + 7) / 8 * 8;
  stride = 2 * halo + 8 * vectors;
  const int off[6] = {1, -1, x, -x, x * y, -(x * y)};
  std::copy(off, off + 6, offset);
  inside.assign(static_cast<std::size_t>(6 * span()), 0);
  for (int c = 0; c < cells; ++c) {
    const int cx = c % x, cy = (c / x) % y, cz = c / (x * y);
    const bool has[6] = {cx + 1 < x, cx > 0, cy + 1 < y, cy > 0, cz + 1 < z, cz > 0};
    for (int d = 0; d < 6; ++d) {
      inside[static_cast<std::size_t>(d * span() + c)] = has[d] ? ~std::uint64_t{0} : 0;
    }
  }
  inside_bits.assign(static_cast<std::size_t>(8 * vectors), 0);
  for (int c = 0; c < cells; ++c) {
    for (int d = 0; d < 6; ++d) {
      if (inside[static_cast<std::size_t>(d * span() + c)] != 0) {
        inside_bits[static_cast<std::size_t>(8 * (c / 8) + d)] |=
            static_cast<std::uint8_t>(1 << (c % 8));
      }
    }
  }
}

LaneGeometry::LaneGeometry(int gx, int gy, int gz) : x(gx), y(gy), z(gz) {
  cells = x * y * z;
  vectors = (cells + 511) / 512;
  // The farthest read of a neighbour: x * y bits before or after, and one byte beyond.
  halo = (x * y / 8 + 2 + 63) / 64;
  const int off[6] = {1, -1, x, -x, x * y, -(x * y)};
  std::copy(off, off + 6, offset);
}

CellWord WordOfLane(const std::uint64_t words[10], int j) {
  int v = 0;
  for (int k = 0; k < 10; ++k) v |= static_cast<int>((words[k] >> j) & 1) << k;
  return static_cast<CellWord>(v);
}
// Eight lanes at a time: a byte of each plane (eight lanes' bits) spread to bit 0 of eight bytes,
// shifted to the plane's bit of the word, gives eight lanes' words at once (bits 0-7 in lo, 8-9 in
// hi).
void WordsOfLanes(const std::uint64_t words[10], int n, CellWord* out) {
  constexpr std::uint64_t kOnes = 0x0101010101010101, kDiagonal = 0x8040201008040201,
                          kLow7 = 0x7F7F7F7F7F7F7F7F;
  for (int j0 = 0; j0 < n; j0 += 8) {
    std::uint64_t lo = 0, hi = 0;
    for (int k = 0; k < 10; ++k) {
      // Byte i of the product holds the byte; the mask keeps its bit i there; adding 0x7F
      // carries a set bit to bit 7 of its byte (never beyond), which the shift takes to bit 0.
      const std::uint64_t byte = (words[k] >> j0) & 0xFF;
      const std::uint64_t spread = ((((byte * kOnes) & kDiagonal) + kLow7) >> 7) & kOnes;
      if (k < 8) {
        lo |= spread << k;
      } else {
        hi |= spread << (k - 8);
      }
    }
    const int m = std::min(8, n - j0);
    for (int i = 0; i < m; ++i) {
      out[j0 + i] = static_cast<CellWord>(((lo >> (8 * i)) & 0xFF) | ((hi >> (8 * i)) & 3) << 8);
    }
  }
}

}  // namespace codi::packed
