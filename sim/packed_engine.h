// packed_engine.h: the bit-packed engine. Many machines (lanes) with the same size and rule
// parameters step together, one bit lane per machine in every bit plane (packed_layout.h: the
// cells layout by default, the planes layout on request; in the cells layout a large grid
// signals in the lanes form, each lane's grid a bit plane of its own), with kernels for
// AVX-512, AVX2 or the compiler's baseline chosen at run time and lane blocks spread over
// worker threads. Results do not depend on the layout, the records, the kernel, the block size
// or the threads.
#ifndef CODI_SIM_PACKED_ENGINE_H_
#define CODI_SIM_PACKED_ENGINE_H_

#include <memory>
#include <string>
#include <vector>

#include "sim/engine.h"

namespace codi {

// The kernels this machine can run, best first ("avx512", "avx2", "generic").
std::vector<std::string> PackedIsas();

// Throws std::invalid_argument when options.isa, layout, signaling or growth is unknown or this CPU
// cannot run the kernel.
std::unique_ptr<Engine> MakePackedEngine(const MachineParams& params, const EngineOptions& options);

// The kernel a packed engine runs ("avx512", ...); "" for other engines.
std::string PackedIsaOf(const Engine& engine);
// The layout a packed engine's blocks use ("cells" or "planes"); "" for other engines.
std::string PackedLayoutOf(const Engine& engine);
// The signaling logic of a packed engine ("mux", "tree" or "adders"); "" for other engines.
std::string PackedSignalingOf(const Engine& engine);
// The growth form of a packed engine in the cells layout ("sent" or "sources"); "" for the
// planes layout and other engines.
std::string PackedGrowthOf(const Engine& engine);
// The form of a packed engine's signaling records in the cells layout ("lanes" or "cells"); ""
// for the planes layout and other engines.
std::string PackedRecordsOf(const Engine& engine);
// The lanes of one of a packed engine's blocks (64, 128, 256 or 512); 0 for other engines.
int PackedBlockLanes(const Engine& engine);

}  // namespace codi

#endif  // CODI_SIM_PACKED_ENGINE_H_
