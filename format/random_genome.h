// random_genome.h: seeded random genomes.
#ifndef CODI_FORMAT_RANDOM_GENOME_H_
#define CODI_FORMAT_RANDOM_GENOME_H_

#include <cstdint>

#include "common/random.h"
#include "format/genome.h"

namespace codi {

// Every cell: a uniform random 6-bit mask; with probability neuron_density a neuron seed with
// a uniform random axis (K = 1..3), otherwise K = 0.
Genome RandomGenome(const Size& size, std::uint64_t seed, double neuron_density);

}  // namespace codi

#endif  // CODI_FORMAT_RANDOM_GENOME_H_
