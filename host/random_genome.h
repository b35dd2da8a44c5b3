// random_genome.h: seeded random genomes.
#ifndef CODI_HOST_RANDOM_GENOME_H_
#define CODI_HOST_RANDOM_GENOME_H_

#include <cstdint>

#include "robot/random.h"
#include "sim/genome.h"

namespace codi {

// Every cell: a uniform random 6-bit mask; with probability neuron_density a neuron seed with
// a uniform random axis (K = 1..3), otherwise K = 0.
Genome RandomGenome(const Size& size, std::uint64_t seed, double neuron_density);

}  // namespace codi

#endif  // CODI_HOST_RANDOM_GENOME_H_
