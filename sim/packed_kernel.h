// packed_kernel.h: the packed engine's kernels (packed_growth.h, packed_signal.h) for one
// instruction set, compiled once per instruction set by packed_kernel_<isa>.cc, each of which
// defines CODI_KERNEL_NS and CODI_KERNEL_ISA first.
#if !defined(CODI_KERNEL_NS) || !defined(CODI_KERNEL_ISA)
#error "define CODI_KERNEL_NS and CODI_KERNEL_ISA before including packed_kernel.h"
#endif

#include "sim/packed_growth.h"
#include "sim/packed_layout.h"
#include "sim/packed_signal.h"

namespace codi::packed::CODI_KERNEL_NS {

const KernelTable& Table() {
  static const KernelTable table = {
      CODI_KERNEL_ISA, &CellGrowthSources, &CellGrow,   &CellGrowthSeen, &CellGrowBlock,
      &CellGrowPhase,  &CellBuild,         &CellSignal, &LaneSignal,
  };
  return table;
}

}  // namespace codi::packed::CODI_KERNEL_NS
