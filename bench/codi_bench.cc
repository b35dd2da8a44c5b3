// codi-bench: cell updates per second of every engine, growth and signaling, at the robot
// controller's size (5x5x5) and a CBM module's (24x24x24); the packed engine with 64 to 512
// lanes on 1 and 2 threads. items_per_second is cell updates per second (cells x lanes x
// steps). After the runs a summary gives every figure as a ratio to the CAM-Brain Machine and
// to CAM-8, and the packed engine's figures as ratios to the other engines from the same run.
// Before the runs it measures the machine's peak 512-bit logic rate (independent vpternlog chains
// on every thread) and gives every figure as peak bit-operations per cell update: the machine's
// logic spent on one update, comparable across machines.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "bench/bench_machines.h"
#include "common/process_counters.h"
#include "sim/engine.h"
#include "sim/engine_factory.h"
#include "sim/packed_engine.h"

namespace codi {
namespace {

constexpr double kCbm = 130e9;   // CAM-Brain Machine, cell updates/s (de Garis, 1999)
constexpr double kCam8 = 200e6;  // MIT CAM-8

struct Setup {
  std::string engine;
  int lanes = 1;
  int threads = 1;
  Isa isa = Isa::kAuto;
};

std::unique_ptr<Engine> Made(const Setup& s, int n) {
  MachineParams p;
  p.size = Size{n, n, n};
  EngineOptions o;
  o.lanes = s.lanes;
  o.threads = s.threads;
  o.isa = s.isa;
  return MakeEngine(s.engine, p, o);
}

std::unique_ptr<Engine> Grown(const Setup& s, int n) {
  auto e = Made(s, n);
  GrowBenchMachine(*e, n);
  return e;
}

// A grown machine set going (SetGoing, bench_machines.h).
std::unique_ptr<Engine> Active(const Setup& s, int n) {
  auto e = Grown(s, n);
  SetGoing(*e, n);
  return e;
}

// The hardware events counted over a benchmark's timed loop (all the process's threads, the
// engine's workers included, spinning or not), per cell update, as user counters: none where the
// machine does not expose its counters (the summary says why).
const char* const kCountNames[] = {"ins/upd", "cyc/upd", "L1Dmiss/upd", "cachemiss/upd"};

// The benchmark's loop, body() once per iteration of `updates` cell updates, with the
// hardware's counters around it; sets the items processed (cell updates) and the counts.
template <class Body>
void CountedLoop(benchmark::State& state, long updates, const Body& body) {
  ProcessCounters counters(HardwareEvents());
  counters.Start();
  for (auto _ : state) body();
  counters.Stop();
  const auto total = state.iterations() * updates;
  state.SetItemsProcessed(total);
  const auto counts = counters.Read();
  if (!counts || total <= 0) return;
  for (std::size_t i = 0; i < counts->size() && i < std::size(kCountNames); ++i) {
    state.counters[kCountNames[i]] = (*counts)[i] / static_cast<double>(total);
  }
}

// Signaling steps back to back, no inject, on an active machine: its steady state, `steps` per
// call (64; BM_SignalLong 1024, a call's fork and join of the threads and its setup spread over
// 16 times as many steps, so that the figure is the kernels' own rate).
void BM_Signal(benchmark::State& state, const Setup& s, int steps) {
  const int n = static_cast<int>(state.range(0));
  auto e = Active(s, n);
  CountedLoop(state, static_cast<long>(steps) * n * n * n * s.lanes,
              [&e, steps] { e->SignalSteps(steps); });
}

// Growth steps on a grown machine: every cell evaluates the growth rule each step.
void BM_Grow(benchmark::State& state, const Setup& s) {
  const int n = static_cast<int>(state.range(0));
  auto e = Grown(s, n);
  CountedLoop(state, static_cast<long>(n) * n * n * s.lanes,
              [&e] { benchmark::DoNotOptimize(e->Grow()); });
}

// A whole growth phase (GrowUntilStable): from the loaded genomes (not timed) to the step that
// changes nothing, every step of it counted, as a machine grows a module before it signals.
void BM_GrowUp(benchmark::State& state, const Setup& s) {
  const int n = static_cast<int>(state.range(0));
  auto e = Made(s, n);
  const std::vector<Genome> genomes = BenchGenomes(n, s.lanes);
  e->LoadLanes(genomes);
  long steps = 1;
  while (e->Grow()) ++steps;
  const int max_steps = n * n * n + 1;
  for (auto _ : state) {
    state.PauseTiming();
    e->LoadLanes(genomes);
    state.ResumeTiming();
    if (!e->GrowUntilStable(max_steps)) state.SkipWithError("growth did not end");
  }
  state.SetItemsProcessed(state.iterations() * steps * n * n * n * s.lanes);
}

void Register() {
  std::vector<std::pair<std::string, Setup>> setups = {{"reference", {"reference", 1, 1}},
                                                       {"verilator", {"verilator", 1, 1}}};
  for (int threads : {1, 2}) {
    for (int lanes : {64, 128, 256, 512}) {
      setups.push_back(
          {"packed/lanes:" + std::to_string(lanes) + "/threads:" + std::to_string(threads),
           {"packed", lanes, threads}});
    }
  }
  // The other kernels this CPU runs, at 512 lanes on one thread.
  for (const Isa isa : PackedIsas()) {
    if (isa != PackedIsas().front()) {
      setups.push_back({std::string("packed-") + IsaName(isa) + "/lanes:512/threads:1",
                        {"packed", 512, 1, isa}});
    }
  }
  for (const auto& [label, setup] : setups) {
    for (int n : {5, 24}) {
      benchmark::RegisterBenchmark(("BM_Signal/" + label).c_str(), BM_Signal, setup, 64)->Arg(n);
    }
  }
  // The long calls for the packed engine at 512 lanes and 5x5x5 (where a 64-step call lasts
  // tens of microseconds; at 24x24x24 it lasts tens of milliseconds).
  for (const auto& [label, setup] : setups) {
    if (label.rfind("packed/lanes:512/", 0) != 0) continue;
    benchmark::RegisterBenchmark(("BM_SignalLong/" + label).c_str(), BM_Signal, setup, 1024)
        ->Arg(5);
  }
  for (const auto& [label, setup] : setups) {
    for (int n : {5, 24}) {
      benchmark::RegisterBenchmark(("BM_Grow/" + label).c_str(), BM_Grow, setup)->Arg(n);
    }
  }
  for (const auto& [label, setup] : setups) {
    for (int n : {5, 24}) {
      // LoadLanes, untimed, takes 20 times as long as the growth it precedes.
      benchmark::RegisterBenchmark(("BM_GrowUp/" + label).c_str(), BM_GrowUp, setup)
          ->Arg(n)
          ->MinTime(0.1);
    }
  }
}

// The time a cache line takes to go from one core to another and back: two threads hand an
// atomic counter to each other, best of three runs of 20,000 round trips, in ns; 0 with one
// hardware thread. A handoff of work to the engine's second thread and back costs about one
// (a guest's two cores may lie close together or far apart, and move between runs).
double CoreRoundTripNs() {
  if (std::thread::hardware_concurrency() < 2) return 0;
  double best = 0;
  for (int run = 0; run < 3; ++run) {
    constexpr int kTrips = 20000;
    alignas(64) std::atomic<int> ball{0};
    std::thread other([&ball] {
      for (int i = 0; i < kTrips; ++i) {
        while (ball.load(std::memory_order_acquire) != 2 * i + 1) {
        }
        ball.store(2 * i + 2, std::memory_order_release);
      }
    });
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < kTrips; ++i) {
      ball.store(2 * i + 1, std::memory_order_release);
      while (ball.load(std::memory_order_acquire) != 2 * i + 2) {
      }
    }
    const double ns =
        std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
        kTrips;
    other.join();
    best = run == 0 ? ns : std::min(best, ns);
  }
  return best;
}

// The console output, then the summary of ratios.
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  // Colours only on a terminal, so that saved output is plain text.
  // counters_error: why the hardware's counters cannot be read, empty where they can.
  SummaryReporter(std::string cpu, double peak, double round_trip_ns, std::string counters_error)
      : ConsoleReporter(isatty(STDOUT_FILENO) ? OO_Defaults : OO_Tabular),
        cpu_(std::move(cpu)),
        peak_(peak),
        round_trip_ns_(round_trip_ns),
        counters_error_(std::move(counters_error)) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      // With repetitions the median stands for the benchmark; without, the one run.
      const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
      if (!median && r.run_type != Run::RT_Iteration) continue;
      const auto it = r.counters.find("items_per_second");
      if (it == r.counters.end()) continue;
      // The name without the run's options (BM_GrowUp's min_time), so that ratios find it.
      const auto& rn = r.run_name;
      const std::string name = rn.function_name + (rn.args.empty() ? "" : "/" + rn.args);
      if (median || has_median_.count(name) == 0) {
        rate_[name] = it->second.value;
        std::vector<double> counts;
        for (const char* c : kCountNames) {
          const auto found = r.counters.find(c);
          if (found != r.counters.end()) counts.push_back(found->second.value);
        }
        if (counts.size() == std::size(kCountNames)) counts_[name] = counts;
      }
      if (median) has_median_.insert(name);
    }
  }

  void Finalize() override {
    ConsoleReporter::Finalize();
    std::FILE* out = stdout;
    std::fprintf(out, "\nSummary (cell updates/s; ratios from this run)\n");
    std::fprintf(out, "machine: %s, %u hardware threads\n", cpu_.c_str(),
                 std::thread::hardware_concurrency());
    std::fprintf(out, "peak logic: %.3g bit-operations/s (512-bit vpternlog on every thread)\n",
                 peak_);
    std::fprintf(out,
                 "core-to-core round trip: %.0f ns before the runs, %.0f ns after (a cache line; "
                 "a call on two threads pays about one)\n",
                 round_trip_ns_, CoreRoundTripNs());
    std::fprintf(out, "%-46s %10s %8s %8s %10s %10s %9s\n", "benchmark", "G/s", "x CBM", "x CAM-8",
                 "/verilator", "/reference", "peak/upd");
    for (const auto& [name, rate] : rate_) {
      const std::string op = name.substr(0, name.find('/'));
      const std::string size = name.substr(name.rfind('/'));
      std::string vs_v = "", vs_r = "";
      if (name.find("/packed") != std::string::npos) {
        vs_v = Ratio(rate, op + "/verilator" + size);
        vs_r = Ratio(rate, op + "/reference" + size);
      }
      std::string per = "-";
      if (peak_ > 0 && rate > 0) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.0f", peak_ / rate);
        per = buf;
      }
      std::fprintf(out, "%-46s %10.3f %8.4f %8.1f %10s %10s %9s\n", name.c_str(), rate / 1e9,
                   rate / kCbm, rate / kCam8, vs_v.c_str(), vs_r.c_str(), per.c_str());
    }
    if (peak_ > 0) {
      std::fprintf(out, "1.0x the CBM on this machine: %.0f peak bit-operations per update\n",
                   peak_ / kCbm);
    }
    if (counts_.empty()) {
      std::fprintf(out, "hardware counters: none read (%s)\n",
                   counters_error_.empty() ? "no counted benchmark ran" : counters_error_.c_str());
      return;
    }
    std::fprintf(out,
                 "\nPer cell update, the hardware's counters over the timed loops (every thread; "
                 "cache-misses: L2 on AMD Zen, last level on Intel)\n");
    std::fprintf(out, "%-46s %12s %12s %14s %12s\n", "benchmark", "instructions", "cycles",
                 "L1D misses", "cache-misses");
    for (const auto& [name, c] : counts_) {
      std::fprintf(out, "%-46s %12.4g %12.4g %14.4g %12.4g\n", name.c_str(), c[0], c[1], c[2],
                   c[3]);
    }
  }

 private:
  std::string Ratio(double rate, const std::string& other) const {
    const auto it = rate_.find(other);
    if (it == rate_.end() || it->second <= 0) return "-";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", rate / it->second);
    return buf;
  }

  std::string cpu_;
  double peak_;
  double round_trip_ns_;
  std::string counters_error_;
  std::map<std::string, double> rate_;
  std::map<std::string, std::vector<double>> counts_;
  std::set<std::string> has_median_;
};

#if defined(__x86_64__)
// Bit-operations of one thread's independent vpternlog chains over a fixed time: 12 chains, so
// that latency never limits, written as instructions so that the compiler cannot merge them.
__attribute__((target("avx512f"))) double ThreadLogic(double seconds) {
  __m512i x0 = _mm512_set1_epi64(1), x1 = x0, x2 = x0, x3 = x0, x4 = x0, x5 = x0;
  __m512i x6 = x0, x7 = x0, x8 = x0, x9 = x0, x10 = x0, x11 = x0;
  const __m512i a = _mm512_set1_epi64(0x5555), b = _mm512_set1_epi64(0x3333);
  using Clock = std::chrono::steady_clock;
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  double ops = 0;
  while (Clock::now() < end) {
    for (int r = 0; r < 4096; ++r) {
#define CODI_TERN(x) "vpternlogq $0x96, %[a], %[b], %[" #x "]\n\t"
      asm volatile(CODI_TERN(x0) CODI_TERN(x1) CODI_TERN(x2) CODI_TERN(x3) CODI_TERN(x4)
                       CODI_TERN(x5) CODI_TERN(x6) CODI_TERN(x7) CODI_TERN(x8) CODI_TERN(x9)
                           CODI_TERN(x10) CODI_TERN(x11)
                   : [x0] "+v"(x0), [x1] "+v"(x1), [x2] "+v"(x2), [x3] "+v"(x3), [x4] "+v"(x4),
                     [x5] "+v"(x5), [x6] "+v"(x6), [x7] "+v"(x7), [x8] "+v"(x8), [x9] "+v"(x9),
                     [x10] "+v"(x10), [x11] "+v"(x11)
                   : [a] "v"(a), [b] "v"(b));
#undef CODI_TERN
    }
    ops += 4096.0 * 12 * 512;
  }
  const __m512i all = _mm512_xor_si512(_mm512_xor_si512(x0, x1), _mm512_xor_si512(x2, x3));
  const __m512i more = _mm512_xor_si512(_mm512_xor_si512(x4, x5), _mm512_xor_si512(x6, x7));
  const __m512i rest = _mm512_xor_si512(_mm512_xor_si512(x8, x9), _mm512_xor_si512(x10, x11));
  asm volatile("" : : "v"(all), "v"(more), "v"(rest));
  return ops;
}
#endif

// The machine's peak 512-bit logic rate, bit-operations per second on every hardware thread;
// 0 without AVX-512.
double PeakLogic() {
#if defined(__x86_64__)
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("avx512f")) return 0;
  const unsigned n = std::max(1u, std::thread::hardware_concurrency());
  const double seconds = 0.5;
  std::vector<double> ops(n, 0);
  std::vector<std::thread> threads;
  const auto t0 = std::chrono::steady_clock::now();
  for (unsigned i = 0; i < n; ++i)
    threads.emplace_back([&ops, i, seconds] { ops[i] = ThreadLogic(seconds); });
  for (std::thread& t : threads) t.join();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double total = 0;
  for (double o : ops) total += o;
  return total / wall;
#else
  return 0;
#endif
}

// The first CPU's model name, family and model number (/proc/cpuinfo): a guest's model name
// may be only the vendor's product line, and the numbers tell its generations apart.
std::string CpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, name = "unknown", family, model;
  auto value = [&line] { return line.substr(line.find(':') + 2); };
  while (std::getline(in, line) && !line.empty()) {
    if (line.rfind("model name", 0) == 0) name = value();
    if (line.rfind("cpu family", 0) == 0) family = value();
    if (line.rfind("model", 0) == 0 && line.rfind("model name", 0) != 0) model = value();
  }
  if (family.empty() || model.empty()) return name;
  return name + " (family " + family + ", model " + model + ")";
}

}  // namespace
}  // namespace codi

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::string kernels;
  for (const codi::Isa k : codi::PackedIsas())
    kernels += (kernels.empty() ? "" : ",") + std::string(codi::IsaName(k));
  const std::string cpu = codi::CpuModel();
  benchmark::AddCustomContext("cpu_model", cpu);
  benchmark::AddCustomContext("packed_kernels", kernels);
  benchmark::AddCustomContext("cbm_cell_updates_per_second", "130e9");
  benchmark::AddCustomContext("cam8_cell_updates_per_second", "200e6");
  // The best of three: the machine is shared, and the peak is what it can do.
  double peak = 0;
  for (int i = 0; i < 3; ++i) peak = std::max(peak, codi::PeakLogic());
  char peak_text[32];
  std::snprintf(peak_text, sizeof peak_text, "%.4g", peak);
  benchmark::AddCustomContext("peak_logic_bit_operations_per_second", peak_text);
  const double round_trip = codi::CoreRoundTripNs();
  char round_trip_text[32];
  std::snprintf(round_trip_text, sizeof round_trip_text, "%.0f", round_trip);
  benchmark::AddCustomContext("core_round_trip_ns", round_trip_text);
  // Whether the benchmarks can count the hardware's events (this thread alone, to find out).
  const codi::ProcessCounters probe(codi::HardwareEvents());
  benchmark::AddCustomContext("hardware_counters", probe.ok() ? "read" : probe.error());
  codi::Register();
  codi::SummaryReporter reporter(cpu, peak, round_trip, probe.error());
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
