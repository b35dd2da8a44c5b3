// packed_lanes.h: moving a cells-layout block's signaling state to the lanes form
// (packed_layout.h, LaneGeometry) and back, and reading a cell of it. Plain 64-bit code: each
// 64 cells x 64 lanes of a plane is one bit-matrix transpose, once per growth phase.
#ifndef CODI_SIM_PACKED_LANES_H_
#define CODI_SIM_PACKED_LANES_H_

#include <cstdint>

#include "sim/packed_layout.h"

namespace codi::packed {

// Transposes the 64 x 64 bit matrix m in place: bit j of m[i] becomes bit i of m[j].
void Transpose64(std::uint64_t m[64]);

// Writes the records (CellBuild's) and the current signal plane of block b's 64 lanes into
// their lanes-form storage, lane j at lanes + j * lg.Words(), its signal in plane 0.
void BlockToLanes(const Block& b, const CellGeometry& cg, const LaneGeometry& lg,
                  std::uint64_t* lanes);

// Writes the signal plane `plane` and the counters of the block's lanes back into b.
void BlockFromLanes(Block& b, const CellGeometry& cg, const LaneGeometry& lg,
                    const std::uint64_t* lanes, int plane);

// Cell c's signal (in plane `plane`) and counter bits in the block's 64 lanes, as the cells
// layout holds them: out[0] the signal, out[1 + k] counter bit k, bit j for lane j.
void LaneCellWords(const LaneGeometry& lg, const std::uint64_t* lanes, int plane, int c,
                   std::uint64_t out[5]);

}  // namespace codi::packed

#endif  // CODI_SIM_PACKED_LANES_H_
