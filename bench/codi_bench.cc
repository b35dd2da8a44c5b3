// codi-bench: cell updates per second of each engine, growth and signaling, at the robot
// controller's size (5x5x5) and a CBM module's (24x24x24). items_per_second is cell updates
// per second.
#include <benchmark/benchmark.h>

#include <string>

#include "host/random_genome.h"
#include "sim/engine.h"

namespace codi {
namespace {

std::unique_ptr<Engine> Grown(const std::string& engine, int n) {
  MachineParams p;
  p.size = Size{n, n, n};
  auto e = MakeEngine(engine, p);
  e->Load(RandomGenome(p.size, 1, 0.05));
  while (e->Grow()) {
  }
  return e;
}

// Signaling steps back to back, no inject: the machine's steady state.
void BM_Signal(benchmark::State& state, const std::string& engine) {
  const int n = static_cast<int>(state.range(0));
  auto e = Grown(engine, n);
  const int steps = 64;
  for (auto _ : state) e->SignalSteps(steps);
  state.SetItemsProcessed(state.iterations() * steps * n * n * n);
}

// Growth steps on a grown machine: every cell evaluates the growth rule each step.
void BM_Grow(benchmark::State& state, const std::string& engine) {
  const int n = static_cast<int>(state.range(0));
  auto e = Grown(engine, n);
  for (auto _ : state) benchmark::DoNotOptimize(e->Grow());
  state.SetItemsProcessed(state.iterations() * n * n * n);
}

BENCHMARK_CAPTURE(BM_Signal, reference, std::string("reference"))->Arg(5)->Arg(24);
BENCHMARK_CAPTURE(BM_Signal, verilator, std::string("verilator"))->Arg(5)->Arg(24);
BENCHMARK_CAPTURE(BM_Grow, reference, std::string("reference"))->Arg(5)->Arg(24);
BENCHMARK_CAPTURE(BM_Grow, verilator, std::string("verilator"))->Arg(5)->Arg(24);

}  // namespace
}  // namespace codi

BENCHMARK_MAIN();
