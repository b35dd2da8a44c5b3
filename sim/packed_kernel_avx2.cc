// The packed engine's kernels compiled for the avx2 instruction set (flags in sim/CMakeLists.txt).
#define CODI_KERNEL_NS avx2
#define CODI_KERNEL_ISA "avx2"
#include "sim/packed_kernel.h"

namespace codi::packed {
const KernelTable& Avx2Kernels() { return avx2::Table(); }
}  // namespace codi::packed
