// The packed engine's kernels compiled for the generic instruction set (flags in
// sim/CMakeLists.txt).
#define CODI_KERNEL_NS generic
#define CODI_KERNEL_ISA "generic"
#include "sim/packed_kernel.h"

namespace codi::packed {
const KernelTable& GenericKernels() { return generic::Table(); }
}  // namespace codi::packed
