// codi-bench: cell updates per second of every engine, growth and signaling, at the robot
// controller's size (5x5x5) and a CBM module's (24x24x24); the packed engine with 64 to 512
// lanes on 1 and 2 threads. items_per_second is cell updates per second (cells x lanes x
// steps). After the runs a summary gives every figure as a ratio to the CAM-Brain Machine and
// to CAM-8, and the packed engine's figures as ratios to the other engines from the same run.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "format/random_genome.h"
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
  std::string isa = "auto";
};

std::unique_ptr<Engine> Grown(const Setup& s, int n) {
  MachineParams p;
  p.size = Size{n, n, n};
  EngineOptions o;
  o.lanes = s.lanes;
  o.threads = s.threads;
  o.isa = s.isa;
  auto e = MakeEngine(s.engine, p, o);
  std::vector<Genome> genomes;
  for (int l = 0; l < s.lanes; ++l) {
    genomes.push_back(RandomGenome(p.size, 1 + static_cast<std::uint64_t>(l), 0.05));
  }
  e->LoadLanes(genomes);
  while (e->Grow()) {
  }
  e->SignalSteps(1);  // the packed engine derives its signaling planes here
  return e;
}

// Signaling steps back to back, no inject: the machine's steady state.
void BM_Signal(benchmark::State& state, const Setup& s) {
  const int n = static_cast<int>(state.range(0));
  auto e = Grown(s, n);
  const int steps = 64;
  for (auto _ : state) e->SignalSteps(steps);
  state.SetItemsProcessed(state.iterations() * steps * n * n * n * s.lanes);
}

// Growth steps on a grown machine: every cell evaluates the growth rule each step.
void BM_Grow(benchmark::State& state, const Setup& s) {
  const int n = static_cast<int>(state.range(0));
  auto e = Grown(s, n);
  for (auto _ : state) benchmark::DoNotOptimize(e->Grow());
  state.SetItemsProcessed(state.iterations() * n * n * n * s.lanes);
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
  for (const std::string& isa : PackedIsas()) {
    if (isa != PackedIsas().front()) {
      setups.push_back({"packed-" + isa + "/lanes:512/threads:1", {"packed", 512, 1, isa}});
    }
  }
  for (const auto& [label, setup] : setups) {
    for (int n : {5, 24}) {
      benchmark::RegisterBenchmark(("BM_Signal/" + label).c_str(), BM_Signal, setup)->Arg(n);
    }
  }
  for (const auto& [label, setup] : setups) {
    for (int n : {5, 24}) {
      benchmark::RegisterBenchmark(("BM_Grow/" + label).c_str(), BM_Grow, setup)->Arg(n);
    }
  }
}

// The console output, then the summary of ratios.
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      // With repetitions the median stands for the benchmark; without, the one run.
      const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
      if (!median && r.run_type != Run::RT_Iteration) continue;
      const auto it = r.counters.find("items_per_second");
      if (it == r.counters.end()) continue;
      const std::string name = r.run_name.str();
      if (median || has_median_.count(name) == 0) rate_[name] = it->second.value;
      if (median) has_median_.insert(name);
    }
  }

  void Finalize() override {
    ConsoleReporter::Finalize();
    std::FILE* out = stdout;
    std::fprintf(out, "\nSummary (cell updates/s; ratios from this run)\n");
    std::fprintf(out, "%-46s %12s %10s %10s %10s %10s\n", "benchmark", "G/s", "x CBM", "x CAM-8",
                 "/verilator", "/reference");
    for (const auto& [name, rate] : rate_) {
      const std::string op = name.substr(0, name.find('/'));
      const std::string size = name.substr(name.rfind('/'));
      std::string vs_v = "", vs_r = "";
      if (name.find("/packed") != std::string::npos) {
        vs_v = Ratio(rate, op + "/verilator" + size);
        vs_r = Ratio(rate, op + "/reference" + size);
      }
      std::fprintf(out, "%-46s %12.3f %10.4f %10.1f %10s %10s\n", name.c_str(), rate / 1e9,
                   rate / kCbm, rate / kCam8, vs_v.c_str(), vs_r.c_str());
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

  std::map<std::string, double> rate_;
  std::set<std::string> has_median_;
};

std::string CpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown";
}

}  // namespace
}  // namespace codi

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::string kernels;
  for (const std::string& k : codi::PackedIsas()) kernels += (kernels.empty() ? "" : ",") + k;
  benchmark::AddCustomContext("cpu_model", codi::CpuModel());
  benchmark::AddCustomContext("packed_kernels", kernels);
  benchmark::AddCustomContext("cbm_cell_updates_per_second", "130e9");
  benchmark::AddCustomContext("cam8_cell_updates_per_second", "200e6");
  codi::Register();
  codi::SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
