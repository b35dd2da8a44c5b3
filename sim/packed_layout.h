// packed_layout.h: the storage the packed engine's kernels work on, independent of the
// instruction set they are compiled for.
//
// Every field of the cell state is a bit plane: bit j of a cell's word is lane j of a block of
// 64 lanes, one word per cell (CellGeometry, below), and the kernels step eight neighbouring
// cells per vector. A large grid signals in the lanes form instead (LaneGeometry, below).
#ifndef CODI_SIM_PACKED_LAYOUT_H_
#define CODI_SIM_PACKED_LAYOUT_H_

#include <cstdint>
#include <vector>

#include "format/cell.h"
#include "sim/engine_types.h"

namespace codi::packed {

// The cells layout: blocks of 64 lanes, one word per cell in every plane, the cells in index
// order (x fastest, no padding), so that one 512-bit vector holds eight neighbouring cells and
// a 5x5x5 block's planes and records (about 20 KB) stay in the first-level cache while it runs
// all the steps of a call. A plane holds `halo` words, the cells rounded up to whole vectors,
// and `halo` words again; the neighbour of cell c in direction d is at c + offset[d], which for
// a cell on the grid's edge is another cell (or the halo): the kernels mask what comes from
// outside with `inside`, and the derived records already hold no link to outside.
struct CellGeometry {
  int x = 0, y = 0, z = 0;
  int cells = 0;    // x * y * z
  int vectors = 0;  // eight cells each: (cells + 7) / 8
  int halo = 0;     // x * y rounded up to a multiple of 8
  int stride = 0;   // words of a plane: 2 * halo + 8 * vectors
  int offset[6] = {};
  // inside[d * span() + c]: all ones when cell c has a neighbour in direction d, else zero
  // (and zero for the cells past the grid's end).
  std::vector<std::uint64_t> inside;
  // inside_bits[8 * v + d], bit i: inside[d * span() + 8 * v + i] is not zero.
  std::vector<std::uint8_t> inside_bits;

  explicit CellGeometry(int gx = 1, int gy = 1, int gz = 1);
  int span() const { return 8 * vectors; }  // words of a record plane
};

// The planes of a block, each `stride` words. Growth updates the type and gate planes in place;
// a signaling step reads kSig and writes kSigNext, and the kernels swap the pointers, not the
// data.
enum Plane : int {
  kT0,
  kT1,
  kG0,
  kG1,
  kG2,  // type and gate (spec 3)
  kM0,
  kM1,
  kM2,
  kM3,
  kM4,
  kM5,  // gene mask M, bit d in plane kM0 + d (0 where d leaves the grid)
  kSig,
  kSigNext,  // signal, current and next
  kInj,      // inject bits of the coming steps
  kClamp,    // clamp bits, kept until set again (spec 7)
  // The growth data (packed_growth.h): kFrom, six planes' memory holding what each cell can
  // receive from each direction (six vectors a group of eight cells; after a whole growth phase
  // the first three of a lane that grew in it hold its gate); kToward + e, scratch while it is
  // derived; kSendsAxon and kSendsDendrite, the lanes in which the cell is an AXON or a NEURON,
  // and a DENDRITE or a NEURON, as its neighbours read them.
  kFrom,
  kToward = kFrom + 6,
  kSendsAxon = kToward + 6,
  kSendsDendrite,
  kPlanes
};

// The cell record (kRecord vectors of eight cells per group of eight): what
// the signaling step reads and writes of a cell besides the signals, kept together so that one
// pointer reaches all of it. The first 14 vectors are derived from the grown structure (spec 6)
// before signaling: kPass + d, the lanes in which the cell takes the signal from direction d
// and, for a neuron, as excitatory; kInhibit + d, the neuron lanes with an inhibitory input from
// d (a neighbour that sends to it); kNeuron, the lanes in which the cell is a NEURON. A neuron
// lane also has both kPass + d and kInhibit + d set in some directions it takes nothing from
// (its constant inputs), and kBias set or not, so that its number of inhibitory inputs plus its
// constant inputs plus 2 kBias is 4 (BalanceInputs in packed_signal.h): the signaling step adds
// each input as one bit and needs no other correction. kAcc + k: bit k of the activation
// counter (two's complement).
inline constexpr int kPass = 0;
inline constexpr int kInhibit = 6;
inline constexpr int kNeuron = 12;
inline constexpr int kBias = 13;
inline constexpr int kAcc = 14;
inline constexpr int kRecord = 18;

// A cache line or more each, so that the lists one thread changes every step are never in a line
// another thread's block reads.
struct alignas(64) Block {
  std::uint64_t* plane[kPlanes] = {};  // 64-byte aligned, `stride` words apart
  std::uint64_t* record = nullptr;     // span() * kRecord words
  // The words (halo + cell index) of the cells whose kInj or kClamp word may be non-zero.
  std::vector<int> injected;
  std::vector<int> clamped;
  // The vectors of eight cells that hold an injected or clamped cell, ascending (set before each
  // signaling job from the two lists above).
  std::vector<int> fixed;
  bool fixed_ready = false;  // the lists above are already sorted and `fixed` is set from them
};

// The lanes form of the signaling records: each lane of a has a grid of its own for signaling, one
// bit per cell in cell index order, so that a 512-bit vector holds 512 cells of one lane and the
// neighbour in direction d is the plane read offset[d] bits further (a 24x24x24 lane's planes and
// records, 36 KB, stay in the first-level cache while it runs all the steps of a call; the block's
// cell-major records, 2.0 MB, do not fit the second level). A lane's storage, in 64-byte vectors:
// two signal planes of `halo`, `vectors` and `halo` vectors each (the halo covers the farthest
// neighbour), the kRecord record vectors of each vector of cells together, then the inject and
// clamp planes. The records are the block's cell records (CellBuild), one lane's bits each; a link
// to outside the grid is zero in them, so what a read finds across a row's or slice's end, in the
// halo or past the cells, never counts.
struct LaneGeometry {
  int x = 0, y = 0, z = 0;
  int cells = 0;       // x * y * z
  int vectors = 0;     // of 512 cells: (cells + 511) / 512
  int halo = 0;        // vectors before and after a signal plane's cells
  int offset[6] = {};  // in cells (bits): 1, -1, x, -x, x * y, -x * y

  explicit LaneGeometry(int gx = 1, int gy = 1, int gz = 1);
  // Words from a lane's storage to each part of it.
  long Plane(int k) const { return 8L * (halo + k * (2L * halo + vectors)); }  // k = 0, 1
  long Record() const { return 16L * (2L * halo + vectors); }
  long Inject() const { return Record() + 8L * kRecord * vectors; }
  long Clamp() const { return Inject() + 8L * vectors; }
  long Words() const { return Clamp() + 8L * vectors; }
  // The word that holds cell c's bit (bit c & 63) in a plane, and in record vector k.
  long Word(int c) const { return c >> 6; }
  long RecordWord(int c, int k) const { return 8L * (kRecord * (c >> 9) + k) + ((c >> 6) & 7); }
};

// A block whose records are at most this many bytes (the controller's 5x5x5 block's are 18 KB)
// signals in place, each step over the whole block; a larger one signals in the lanes form,
// whose lane's planes and records stay in the first-level cache through a call's steps.
inline constexpr long kCachedRecordBytes = 256 * 1024;
inline constexpr long kRecordVectorBytes = 64L * kRecord;  // a vector of eight cells' records
inline bool RecordsCached(const CellGeometry& g) {
  return g.vectors * kRecordVectorBytes <= kCachedRecordBytes;
}

struct SignalConfig {
  int threshold = kDefaultThreshold;
  bool dendrite_or = false;
};

// One instruction set's kernels, over vectors [v0, v1) of eight cells where they take a range
// (which lets threads share one block). growth_sources derives the growth data from the loaded
// cells; a growth step is grow on every vector, which updates the type and gate planes in place
// and sets grew[v] for the vectors in which a lane grew (*changed: some lane grew), then
// growth_seen, which writes those vectors' part of the growth data again. grow_block does both
// for a whole block in one pass.
struct KernelTable {
  const char* isa;
  void (*growth_sources)(Block& b, const CellGeometry& g, int v0, int v1);
  void (*grow)(Block& b, const CellGeometry& g, int v0, int v1, std::uint8_t* grew, bool* changed);
  void (*growth_seen)(Block& b, const CellGeometry& g, int v0, int v1, const std::uint8_t* grew);
  void (*grow_block)(Block& b, const CellGeometry& g, std::uint8_t* grew, bool* changed);
  // A whole growth phase of a block, its growth data derived: steps until one grows nothing or
  // max_steps have run; returns whether the last step grew nothing.
  bool (*grow_phase)(Block& b, const CellGeometry& g, int max_steps, std::uint8_t* grew);
  // Derives the signaling records of vectors [v0, v1) from the grown cells.
  void (*build)(Block& b, const CellGeometry& g, int v0, int v1);
  // steps signaling steps of a whole block whose records are RecordsCached.
  void (*signal)(Block& b, const CellGeometry& g, const SignalConfig& c, int steps);
  // steps signaling steps of one lane in the lanes form (LaneGeometry), from its signal plane
  // `plane` (0 or 1; the other then holds the result if steps is odd); fixed lists, ascending,
  // the vectors whose inject or clamp bits are not all zero.
  void (*lane_signal)(std::uint64_t* lane, const LaneGeometry& g, const SignalConfig& c, int plane,
                      int steps, const int* fixed, int nfixed);
};

const KernelTable& GenericKernels();
// Whether this CPU runs the kernels of an instruction set (not kAuto), and those kernels.
bool CpuRuns(Isa isa);
const KernelTable& KernelsOf(Isa isa);

// The canonical cell word of lane j, and of lanes 0..n-1 (out[0..n-1]), from a cell's ten
// planes in the order of the word's bits: t0 t1 g0 g1 g2 sig a0 a1 a2 a3, bit j for lane j.
CellWord WordOfLane(const std::uint64_t words[10], int j);
void WordsOfLanes(const std::uint64_t words[10], int n, CellWord* out);
#if defined(__x86_64__)
const KernelTable& Avx2Kernels();
const KernelTable& Avx512Kernels();
#endif

}  // namespace codi::packed

#endif  // CODI_SIM_PACKED_LAYOUT_H_
