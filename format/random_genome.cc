#include "format/random_genome.h"

namespace codi {

Genome RandomGenome(const Size& size, std::uint64_t seed, double neuron_density) {
  Genome g(size);
  SplitMix64 rng(seed);
  for (std::uint8_t& gene : g.genes) {
    const auto mask = static_cast<std::uint8_t>(rng.next() & 63);
    std::uint8_t k = 0;
    if (rng.uniform() < neuron_density) k = static_cast<std::uint8_t>(1 + rng.below(3));
    gene = static_cast<std::uint8_t>(mask | (k << 6));
  }
  return g;
}

}  // namespace codi
