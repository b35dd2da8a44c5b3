// growth-ab: the packed engine's growth, timed through the Engine interface only, so that the
// same source builds against this tree and against an earlier one (scripts/bench-against.sh)
// and the two run one after the other. 512 lanes of random genomes (neuron density 0.05) at
// 5x5x5 and 24x24x24 on 1 and 2 threads, in the engine's default layout: BM_Grow steps a grown
// machine, BM_Phase grows freshly loaded genomes (the loading untimed) until a step changes
// nothing, every step counted. items_per_second is cell updates per second. A tree whose
// Engine has GrowUntilStable (CODI_HAVE_GROW_UNTIL_STABLE) grows a phase through it, as its
// commands do; an earlier one steps Grow until it returns false.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "format/random_genome.h"
#include "sim/engine.h"
#include "sim/packed_engine.h"

namespace codi {
namespace {

constexpr int kLanes = 512;

std::unique_ptr<Engine> Made(int n, int threads) {
  MachineParams p;
  p.size = Size{n, n, n};
  EngineOptions o;
  o.lanes = kLanes;
  o.threads = threads;
  return MakePackedEngine(p, o);
}

std::vector<Genome> Genomes(int n) {
  std::vector<Genome> genomes;
  for (int l = 0; l < kLanes; ++l) {
    genomes.push_back(RandomGenome(Size{n, n, n}, 1 + static_cast<std::uint64_t>(l), 0.05));
  }
  return genomes;
}

void BM_Grow(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  auto e = Made(n, static_cast<int>(state.range(1)));
  e->LoadLanes(Genomes(n));
  while (e->Grow()) {
  }
  for (auto _ : state) benchmark::DoNotOptimize(e->Grow());
  state.SetItemsProcessed(state.iterations() * n * n * n * kLanes);
}

void BM_Phase(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  auto e = Made(n, static_cast<int>(state.range(1)));
  const std::vector<Genome> genomes = Genomes(n);
  e->LoadLanes(genomes);
  long steps = 1;
  while (e->Grow()) ++steps;
  for (auto _ : state) {
    state.PauseTiming();
    e->LoadLanes(genomes);
    state.ResumeTiming();
#if defined(CODI_HAVE_GROW_UNTIL_STABLE)
    if (!e->GrowUntilStable(n * n * n + 1)) state.SkipWithError("growth did not end");
#else
    while (e->Grow()) {
    }
#endif
  }
  state.SetItemsProcessed(state.iterations() * steps * n * n * n * kLanes);
}

BENCHMARK(BM_Grow)->ArgsProduct({{5, 24}, {1, 2}});
// The loading, untimed, takes far longer than the phase it precedes.
BENCHMARK(BM_Phase)->ArgsProduct({{5, 24}, {1, 2}})->MinTime(0.1);

}  // namespace
}  // namespace codi

BENCHMARK_MAIN();
