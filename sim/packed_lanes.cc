#include "sim/packed_lanes.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>
#include <utility>

namespace codi::packed {

void Transpose64(std::uint64_t m[64]) {
  // Swaps the off-diagonal blocks of each 2j x 2j block, j = 32, 16, .., 1: bits j.. of row k
  // (bit j of k clear) with bits 0.. of row k + j, where mask holds the low j bits of every
  // 2j.
  std::uint64_t mask = 0x00000000FFFFFFFFull;
  for (int j = 32; j != 0; j >>= 1, mask ^= mask << j) {
    for (int k = 0; k < 64; k = ((k | j) + 1) & ~j) {
      const std::uint64_t t = ((m[k] >> j) ^ m[k | j]) & mask;
      m[k] ^= t << j;
      m[k | j] ^= t;
    }
  }
}

namespace {

// The cells-layout word of cell c in record vector k, or in the signal plane (k = kRecord).
std::uint64_t* CellWord(const Block& b, const CellGeometry& cg, int c, int k) {
  if (k == kRecord) return b.plane[kSig] + cg.halo + c;
  return b.record + (static_cast<std::ptrdiff_t>(c >> 3) * kRecord + k) * 8 + (c & 7);
}

// The lanes-form word (in lane 0's storage) of cells c.. c + 63 in record vector k, or in
// signal plane `plane` (k = kRecord).
long LaneWord(const LaneGeometry& lg, int c, int k, int plane) {
  return k == kRecord ? lg.Plane(plane) + lg.Word(c) : lg.Record() + lg.RecordWord(c, k);
}

}  // namespace

void BlockToLanes(const Block& b, const CellGeometry& cg, const LaneGeometry& lg,
                  std::uint64_t* lanes) {
  const long words = lg.Words();
  std::uint64_t m[64];
  for (int c0 = 0; c0 < cg.cells; c0 += 64) {
    const int n = std::min(64, cg.cells - c0);
    for (int k = 0; k <= kRecord; ++k) {
      for (int i = 0; i < 64; ++i) m[i] = i < n ? *CellWord(b, cg, c0 + i, k) : 0;
      Transpose64(m);
      const long w = LaneWord(lg, c0, k, 0);
      for (int j = 0; j < 64; ++j) lanes[j * words + w] = m[j];
    }
  }
}

void BlockFromLanes(Block& b, const CellGeometry& cg, const LaneGeometry& lg,
                    const std::uint64_t* lanes, int plane) {
  const long words = lg.Words();
  std::uint64_t m[64];
  for (int c0 = 0; c0 < cg.cells; c0 += 64) {
    const int n = std::min(64, cg.cells - c0);
    for (int k : {kRecord, kAcc, kAcc + 1, kAcc + 2, kAcc + 3}) {
      const long w = LaneWord(lg, c0, k, plane);
      for (int j = 0; j < 64; ++j) m[j] = lanes[j * words + w];
      Transpose64(m);
      for (int i = 0; i < n; ++i) *CellWord(b, cg, c0 + i, k) = m[i];
    }
  }
}

void LaneCellWords(const LaneGeometry& lg, const std::uint64_t* lanes, int plane, int c,
                   std::uint64_t out[5]) {
  const long words = lg.Words();
  const long w[5] = {lg.Plane(plane) + lg.Word(c), lg.Record() + lg.RecordWord(c, kAcc),
                     lg.Record() + lg.RecordWord(c, kAcc + 1),
                     lg.Record() + lg.RecordWord(c, kAcc + 2),
                     lg.Record() + lg.RecordWord(c, kAcc + 3)};
  for (int k = 0; k < 5; ++k) {
    std::uint64_t x = 0;
    for (int j = 0; j < 64; ++j) x |= ((lanes[j * words + w[k]] >> (c & 63)) & 1) << j;
    out[k] = x;
  }
}

void LaneForm::Free::operator()(std::uint64_t* p) const { std::free(p); }

LaneForm::LaneForm(const CellGeometry& cg, int blocks)
    : cg_(cg),
      lg_(cg.x, cg.y, cg.z),
      live_(static_cast<std::size_t>(blocks), 0),
      plane_(static_cast<std::size_t>(blocks), 0) {
  const std::size_t bytes = static_cast<std::size_t>(lg_.Words()) * 8 * 64 * live_.size();
  store_.reset(static_cast<std::uint64_t*>(std::aligned_alloc(64, bytes)));
  if (!store_) throw std::bad_alloc();
  std::memset(store_.get(), 0, bytes);
}

bool LaneForm::any_live() const { return std::find(live_.begin(), live_.end(), 1) != live_.end(); }

void LaneForm::To(std::size_t bi, const Block& b) {
  if (live_[bi]) return;
  BlockToLanes(b, cg_, lg_, Store(bi));
  plane_[bi] = 0;
  live_[bi] = 1;
}

void LaneForm::From(std::size_t bi, Block& b) {
  if (!live_[bi]) return;
  BlockFromLanes(b, cg_, lg_, Store(bi), plane_[bi]);
  live_[bi] = 0;
}

void LaneForm::Drop() { std::fill(live_.begin(), live_.end(), 0); }

void LaneForm::Steps(std::size_t bi, const Block& b, int j0, int j1, int steps,
                     const KernelTable& kernels, const SignalConfig& config) {
  const std::pair<int, long> kinds[2] = {{kInj, lg_.Inject()}, {kClamp, lg_.Clamp()}};
  std::vector<int> fixed;
  for (int j = j0; j < j1; ++j) {
    std::uint64_t* lane = Store(bi) + static_cast<std::ptrdiff_t>(j) * lg_.Words();
    fixed.clear();
    for (const auto& [k, at] : kinds) {
      for (int p : k == kInj ? b.injected : b.clamped) {
        if (((b.plane[k][p] >> j) & 1) == 0) continue;
        const int c = p - cg_.halo;
        lane[at + lg_.Word(c)] |= std::uint64_t{1} << (c & 63);
        fixed.push_back(c >> 9);
      }
    }
    std::sort(fixed.begin(), fixed.end());
    fixed.erase(std::unique(fixed.begin(), fixed.end()), fixed.end());
    kernels.lane_signal(lane, lg_, config, plane_[bi], steps, fixed.data(),
                        static_cast<int>(fixed.size()));
    for (int v : fixed) {
      std::fill_n(lane + lg_.Inject() + 8 * v, 8, 0);
      std::fill_n(lane + lg_.Clamp() + 8 * v, 8, 0);
    }
  }
}

void LaneForm::CellWords(std::size_t bi, int c, std::uint64_t out[5]) const {
  LaneCellWords(lg_, Store(bi), plane_[bi], c, out);
}

}  // namespace codi::packed
