// engine_types.h: the values an engine is built from and given besides its rule parameters
// (MachineParams, format/cell.h): how it is built, and the inject bits of a batch.
#ifndef CODI_SIM_ENGINE_TYPES_H_
#define CODI_SIM_ENGINE_TYPES_H_

#include <cstdint>
#include <string>
#include <vector>

#include "format/cell.h"

namespace codi {

// The engines' names, as MakeEngine (engine_factory.h) takes them.
inline std::vector<std::string> EngineNames() { return {"reference", "verilator", "packed"}; }

// The packed engine's kernel: the best this CPU runs, or one instruction set.
enum class Isa { kAuto, kAvx512, kAvx2, kGeneric };

// How an engine is built; none of these change results.
struct EngineOptions {
  int lanes = 1;         // machines in the batch, 1..kMaxLanes
  int threads = 1;       // worker threads (packed engine), 1..kMaxThreads
  Isa isa = Isa::kAuto;  // packed engine kernel
  // Verilator engine: 0, the registers power up zero; otherwise the model built with
  // --x-initial unique (CODI_VERILATOR_XINIT_SIZES), every register powering up random from
  // this seed before the reset, as real hardware's would.
  std::uint32_t power_up_seed = 0;
};
inline constexpr int kMaxLanes = 65536;
inline constexpr int kMaxThreads = 64;

// Cells to inject in each lane: inject[lane] lists cell indices (any order, repeats allowed).
using LaneInject = std::vector<std::vector<int>>;

// Cells to inject as lane masks: cells[k] is injected in lane l when bit l % 64 of
// masks[k * words + l / 64] is set, words = (lanes + 63) / 64.
struct CellLanes {
  std::vector<int> cells;
  std::vector<std::uint64_t> masks;
};

}  // namespace codi

#endif  // CODI_SIM_ENGINE_TYPES_H_
