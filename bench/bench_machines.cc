#include "bench/bench_machines.h"

#include <cstdint>

#include "format/random_genome.h"

namespace codi {

std::vector<Genome> BenchGenomes(int n, int lanes) {
  std::vector<Genome> genomes;
  for (int l = 0; l < lanes; ++l) {
    genomes.push_back(RandomGenome(Size{n, n, n}, 1 + static_cast<std::uint64_t>(l), 0.05));
  }
  return genomes;
}

void GrowBenchMachine(Engine& e, int n) {
  e.LoadLanes(BenchGenomes(n, e.lanes()));
  while (e.Grow()) {
  }
  e.SignalSteps(1);
}

void SetGoing(Engine& e, int n) {
  std::vector<int> every;
  for (int c = 0; c < n * n * n; ++c) every.push_back(c);
  e.Signal(every);
  e.SignalSteps(256);
}

}  // namespace codi
