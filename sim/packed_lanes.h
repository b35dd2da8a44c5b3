// packed_lanes.h: moving a cells-layout block's signaling state to the lanes form
// (packed_layout.h, LaneGeometry) and back, and reading a cell of it. Plain 64-bit code: each
// 64 cells x 64 lanes of a plane is one bit-matrix transpose, once per growth phase.
#ifndef CODI_SIM_PACKED_LANES_H_
#define CODI_SIM_PACKED_LANES_H_

#include <cstdint>
#include <memory>
#include <vector>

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

// The lanes form of a batch's blocks: each block's 64 lanes' storage, whether it holds the
// block's signals and counters (else the block's planes do), and its current signal plane.
class LaneForm {
 public:
  // cg: the blocks' geometry, which must outlive the form.
  LaneForm(const CellGeometry& cg, int blocks);

  // Whether block bi's signaling state is in its lanes.
  bool live(std::size_t bi) const { return live_[bi] != 0; }
  bool any_live() const;
  // The block's state moved to its lanes (once it is built), or back to its planes (growth
  // reads and keeps it there); a new load drops every lane's state.
  void To(std::size_t bi, const Block& b);
  void From(std::size_t bi, Block& b);
  void Drop();
  // steps signaling steps of lanes [j0, j1) of block bi (whose inject and clamp lists are
  // sorted): each lane's inject and clamp bits set from the block's planes, its steps, its
  // bits cleared. Flip(bi) after all of the block's lanes have stepped an odd number of steps.
  void Steps(std::size_t bi, const Block& b, int j0, int j1, int steps, const KernelTable& kernels,
             const SignalConfig& config);
  void Flip(std::size_t bi, int steps) { plane_[bi] ^= steps & 1; }
  // Cell c's signal and counter bits in block bi's lanes (LaneCellWords).
  void CellWords(std::size_t bi, int c, std::uint64_t out[5]) const;

 private:
  struct Free {
    void operator()(std::uint64_t* p) const;
  };
  std::uint64_t* Store(std::size_t bi) const {
    return store_.get() + static_cast<std::ptrdiff_t>(bi) * 64 * lg_.Words();
  }

  const CellGeometry& cg_;
  LaneGeometry lg_;
  std::unique_ptr<std::uint64_t, Free> store_;
  std::vector<char> live_;
  std::vector<int> plane_;
};

}  // namespace codi::packed

#endif  // CODI_SIM_PACKED_LANES_H_
