// engine_types.h: the values an engine is built from and given: its rule parameters, how it is
// built, and the inject bits of a batch.
#ifndef CODI_SIM_ENGINE_TYPES_H_
#define CODI_SIM_ENGINE_TYPES_H_

#include <cstdint>
#include <string>
#include <vector>

#include "format/cell.h"

namespace codi {

// The machine's parameters (spec section 6).
struct MachineParams {
  Size size;
  int threshold = kDefaultThreshold;  // T, 0..kMaxThreshold
  Dendrite dendrite = Dendrite::kXor;
};

// How an engine is built; none of these change results.
struct EngineOptions {
  int lanes = 1;             // machines in the batch, 1..kMaxLanes
  int threads = 1;           // worker threads (packed engine), 1..kMaxThreads
  std::string isa = "auto";  // packed engine kernel: auto, avx512, avx2 or generic
  // Packed engine storage (packed_layout.h): "cells", 64-lane blocks of cell-major words that
  // stay in the first-level cache at the controller's sizes, or "planes", blocks of up to 512
  // lanes of K-word vectors per cell on the padded grid.
  std::string layout = "cells";
  // Packed engine signaling logic (packed_kernel.h): "mux", each input one multiplexer of its
  // signal between two record bits, then one carry-save adder tree over them and the counter;
  // "tree", the previous kernel, the same tree over the excitatory and complemented inhibitory
  // inputs; or "adders", the one before, input counts, then an adder and a subtractor.
  std::string signaling = "mux";
  // Packed engine growth data in the cells layout (packed_kernel.h): "sources", what each cell
  // can receive from each direction and what its neighbours are; "sent", the previous form, the
  // growth signals each cell sends toward each direction; "auto", sources, whose growth phases
  // are the faster on every grid measured (bench/README.md). The planes layout has one form.
  std::string growth = "auto";
  // Packed engine signaling records in the cells layout (packed_layout.h, LaneGeometry):
  // "lanes", each lane's grid a bit plane of its own for signaling, one bit per cell (a
  // 24x24x24 lane's planes and records stay in the first-level cache through a call's steps);
  // "cells", the block's cell-major records, in waves of several steps where they do not fit a
  // core's second-level cache (the previous form); "auto", lanes where a block's records
  // exceed 256 KB (larger than the controller's 5x5x5), else cells.
  std::string records = "auto";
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
