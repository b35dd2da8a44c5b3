// random.h: the project's seeded generator. Every random choice (genomes, sensor and motor
// noise, the GA) draws from a SplitMix64 with an explicit seed, so results are the same on
// every platform and engine.
#ifndef CODI_COMMON_RANDOM_H_
#define CODI_COMMON_RANDOM_H_

#include <cstdint>

namespace codi {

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

// A seed for stream `index` of `seed`: independent streams (one per generation, individual,
// trial, ...) derived without drawing from a shared generator.
inline std::uint64_t DeriveSeed(std::uint64_t seed, std::uint64_t index) {
  SplitMix64 g(seed ^ (0xd1b54a32d192ed03ULL * (index + 1)));
  g.next();
  return g.next();
}

}  // namespace codi

#endif  // CODI_COMMON_RANDOM_H_
