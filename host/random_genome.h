// random_genome.h: seeded random genomes.
#ifndef CODI_HOST_RANDOM_GENOME_H_
#define CODI_HOST_RANDOM_GENOME_H_

#include <cstdint>

#include "sim/genome.h"

namespace codi {

// SplitMix64: a small generator whose output is fixed by its seed on every platform.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform in [0, n) for n > 0.
  std::uint32_t below(std::uint32_t n) {
    return static_cast<std::uint32_t>((next() >> 32) * n >> 32);
  }

 private:
  std::uint64_t state_;
};

// Every cell: a uniform random 6-bit mask; with probability neuron_density a neuron seed with
// a uniform random axis (K = 1..3), otherwise K = 0.
Genome RandomGenome(const Size& size, std::uint64_t seed, double neuron_density);

}  // namespace codi

#endif  // CODI_HOST_RANDOM_GENOME_H_
