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

}  // namespace codi::packed
