// genome.h: the chromosome, one gene byte per cell in index order (spec section 2).
#ifndef CODI_FORMAT_GENOME_H_
#define CODI_FORMAT_GENOME_H_

#include <cstdint>
#include <vector>

#include "format/cell.h"

namespace codi {

struct Genome {
  Size size;
  std::vector<std::uint8_t> genes;  // size.cells() bytes

  Genome() = default;
  explicit Genome(const Size& s) : size(s), genes(static_cast<std::size_t>(s.cells()), 0) {}
  std::uint8_t& at(int x, int y, int z) {
    return genes[static_cast<std::size_t>(size.index(x, y, z))];
  }
};

}  // namespace codi

#endif  // CODI_FORMAT_GENOME_H_
