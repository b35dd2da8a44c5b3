// step-counts: runs a fixed number of signaling or growth steps of one engine, set up as
// codi-bench sets up its benchmarks, with only those steps inside callgrind's instrumentation
// (valgrind's client requests; outside valgrind they do nothing), so that
// `valgrind --tool=callgrind --instr-atstart=no` counts the instructions and simulated cache
// misses of exactly that many cell updates (scripts/counts.sh), after as many steps again that
// fill the simulated caches. Prints the cell updates counted.
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#define CALLGRIND_ZERO_STATS
#endif

#include <cstdio>
#include <exception>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bench/bench_machines.h"
#include "common/input_error.h"
#include "common/tokenizer.h"
#include "sim/engine.h"
#include "sim/engine_factory.h"
#include "sim/packed_engine.h"

namespace codi {
namespace {

constexpr const char* kUsage =
    "usage: step-counts [name=value...]\n"
    "  engine=packed     reference, verilator or packed\n"
    "  op=signal         signal (steps of an active machine) or grow (steps of a grown one)\n"
    "  size=5            the grid is size^3 cells, 1..64\n"
    "  steps=64          steps counted, 1..100000\n"
    "  lanes=64          machines in the batch, 1..4096\n"
    "  threads=1         1..64\n"
    "  isa=auto          packed kernels: auto, avx512, avx2 or generic\n";

struct Args {
  std::map<std::string, std::string> values = {
      {"engine", "packed"}, {"op", "signal"}, {"size", "5"},  {"steps", "64"},
      {"lanes", "64"},      {"threads", "1"}, {"isa", "auto"}};

  int Int(const std::string& name, int lo, int hi) const {
    const std::string& v = values.at(name);
    return static_cast<int>(ToInteger(v, lo, hi, name + "=" + v));
  }
};

Args Parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto eq = arg.find('=');
    if (eq == std::string::npos || a.values.count(arg.substr(0, eq)) == 0) {
      throw InputError("'" + arg + "': expected one of the name=value arguments (--help)");
    }
    a.values[arg.substr(0, eq)] = arg.substr(eq + 1);
  }
  const std::string& op = a.values["op"];
  if (op != "signal" && op != "grow") throw InputError("op=" + op + ": expected signal or grow");
  return a;
}

int Run(const Args& a) {
  const int n = a.Int("size", 1, 64);
  const int steps = a.Int("steps", 1, 100000);
  MachineParams p;
  p.size = Size{n, n, n};
  EngineOptions o;
  o.lanes = a.Int("lanes", 1, 4096);
  o.threads = a.Int("threads", 1, 64);
  const std::string& isa = a.values.at("isa");
  const std::optional<Isa> named = IsaFromName(isa);
  if (!named) throw InputError("isa=" + isa + ": expected auto, avx512, avx2 or generic");
  o.isa = *named;
  auto e = MakeEngine(a.values.at("engine"), p, o);
  // As codi-bench: grown, and for signaling set going (bench_machines.h).
  GrowBenchMachine(*e, n);
  const bool signal = a.values.at("op") == "signal";
  if (signal) SetGoing(*e, n);
  auto run = [&] {
    if (signal) {
      e->SignalSteps(steps);
    } else {
      for (int i = 0; i < steps; ++i) e->Grow();
    }
  };
  // The simulated caches start empty with the instrumentation: the steps run once to fill
  // them as the steps before would have, and are counted the second time.
  CALLGRIND_START_INSTRUMENTATION;
  run();
  CALLGRIND_ZERO_STATS;
  run();
  CALLGRIND_STOP_INSTRUMENTATION;
  std::printf("%lld cell updates\n", static_cast<long long>(steps) * n * n * n * o.lanes);
  return 0;
}

}  // namespace
}  // namespace codi

int main(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--help") {
    std::fputs(codi::kUsage, stdout);
    return 0;
  }
  try {
    return codi::Run(codi::Parse(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "step-counts: %s\n", e.what());
    return 2;
  }
}
