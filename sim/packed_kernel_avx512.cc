// The packed engine's kernels compiled for the avx512 instruction set (flags in
// sim/CMakeLists.txt).
#define CODI_KERNEL_NS avx512
#define CODI_KERNEL_ISA "avx512"
#include "sim/packed_kernel.h"

namespace codi::packed {
const KernelTable& Avx512Kernels() { return avx512::Table(); }
}  // namespace codi::packed
