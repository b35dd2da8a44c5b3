// packed_engine.h: the bit-packed engine. Many machines (lanes) with the same size and rule
// parameters step together, one bit lane per machine in every bit plane (packed_layout.h; a
// large grid signals in the lanes form, each lane's grid a bit plane of its own), with kernels
// for AVX-512, AVX2 or the compiler's baseline chosen at run time and lane blocks spread over
// worker threads. Results do not depend on the records' form, the kernel or the threads.
#ifndef CODI_SIM_PACKED_ENGINE_H_
#define CODI_SIM_PACKED_ENGINE_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/engine.h"

namespace codi {

// The kernels this machine can run, best first.
std::vector<Isa> PackedIsas();
// An instruction set's name: "auto", "avx512", "avx2" or "generic"; and the set of a name.
const char* IsaName(Isa isa);
std::optional<Isa> IsaFromName(const std::string& name);

// Throws std::invalid_argument when this CPU cannot run the kernel.
std::unique_ptr<Engine> MakePackedEngine(const MachineParams& params, const EngineOptions& options);

// The kernel a packed engine runs ("avx512", ...); "" for other engines.
std::string PackedIsaOf(const Engine& engine);
// The form of a packed engine's signaling records: "lanes" (each lane's grid a bit plane of its
// own) or "cells" (the block's cell-major records, where they fit a core's second-level cache);
// "" for other engines.
std::string PackedRecordsOf(const Engine& engine);

}  // namespace codi

#endif  // CODI_SIM_PACKED_ENGINE_H_
