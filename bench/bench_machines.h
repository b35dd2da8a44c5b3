// bench_machines.h: the machines the benchmarks time, set up one way for codi-bench and
// step-counts alike.
#ifndef CODI_BENCH_BENCH_MACHINES_H_
#define CODI_BENCH_BENCH_MACHINES_H_

#include <vector>

#include "format/genome.h"
#include "sim/engine.h"

namespace codi {

// Random genomes of neuron density 0.05 for an n x n x n grid, one per lane (seeds 1..lanes).
std::vector<Genome> BenchGenomes(int n, int lanes);

// Loads e's lanes with BenchGenomes, grows them until nothing grows, then runs one signaling
// step (the packed engine derives its signaling planes there).
void GrowBenchMachine(Engine& e, int n);

// Sets a grown machine going: a machine without inject stays silent (no counter ever passes
// the threshold), so every neuron is injected in one step, and the loops of axons, dendrites
// and neurons keep signals going from then on: 400 steps later 6% of the cells' signals are
// set at 24x24x24 and 3.5% at 5x5x5 (the first 64 lanes). The engines' rates on a silent
// machine were the same (bench/README.md): none of them skips cells whose signals are clear.
void SetGoing(Engine& e, int n);

}  // namespace codi

#endif  // CODI_BENCH_BENCH_MACHINES_H_
