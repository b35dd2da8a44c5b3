// packed_growth.h: the packed kernels' growth (spec 5) on the cells layout, for the instruction
// set of the including file (packed_kernel.h).
#ifndef CODI_SIM_PACKED_GROWTH_H_
#define CODI_SIM_PACKED_GROWTH_H_

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "sim/packed_layout.h"
#include "sim/packed_ops.h"

namespace codi::packed::CODI_KERNEL_NS {
namespace {

// The lanes in which exactly one of six signals is set (*one), and those with any (*any): two
// full adders count each half, so that the count is s1 + s2 + 2 (c1 + c2).
template <class V>
inline void OneOfSix(const V x[6], V* any, V* one) {
  const V s1 = Xor3(x[0], x[1], x[2]), c1 = Maj3(x[0], x[1], x[2]);
  const V s2 = Xor3(x[3], x[4], x[5]), c2 = Maj3(x[3], x[4], x[5]);
  const V two = c1 | c2;
  *one = XorAndNot(s1, s2, two);
  *any = Or3(s1, s2, two);
}

// The gate of the lanes that grew (new_a: into an AXON, from the one direction a[d] set; new_d:
// into a DENDRITE, from the one dd[d] set) ORed into the gate (G0, G1, G2), which is zero in
// those lanes: bit 0 set for the odd directions, bit 1 for the y axis (2, 3), bit 2 for z (4, 5).
template <class V>
inline void GrownGate(const V a[6], const V dd[6], V new_a, V new_d, V G0, V G1, V G2, V* ng0,
                      V* ng1, V* ng2) {
  *ng0 = OrAnd(OrAnd(G0, new_a, Or3(a[1], a[3], a[5])), new_d, Or3(dd[1], dd[3], dd[5]));
  *ng1 = OrAnd(OrAnd(G1, new_a, a[2] | a[3]), new_d, dd[2] | dd[3]);
  *ng2 = OrAnd(OrAnd(G2, new_a, a[4] | a[5]), new_d, dd[4] | dd[5]);
}

// Spec 5 for one vector of cells: a BLANK lane that receives exactly one axon growth signal
// becomes AXON, else with no axon signal and exactly one dendrite signal DENDRITE; its gate is
// the signal's direction. Received(d, &a, &dd) gives the axon and dendrite growth signals that
// come from direction d (none from outside the grid). Writes the next type and gate (every
// lane, with no branch), returns the lanes that grew. The outputs may be the inputs' own
// planes: each input is read before its own output is written (taken by reference, so that a
// gate is loaded only when its update needs it).
template <class V, class ReceivedF>
inline V GrowVector(const V& T0, const V& T1, const V& G0, const V& G1, const V& G2,
                    ReceivedF Received, V* n0, V* n1, V* ng0, V* ng1, V* ng2) {
  V a[6], dd[6];
#pragma GCC unroll 6
  for (int d = 0; d < 6; ++d) Received(d, &a[d], &dd[d]);
  V any_a, one_a, any_d, one_d;
  OneOfSix(a, &any_a, &one_a);
  OneOfSix(dd, &any_d, &one_d);
  const V new_a = NorAnd(T0, T1, one_a);
  const V new_d = Nor3(T0, T1, any_a) & one_d;
  const V grown = new_a | new_d;
  *n1 = T1 | grown;
  *n0 = T0 | new_d;
  GrownGate(a, dd, new_a, new_d, G0, G1, G2, ng0, ng1, ng2);
  return grown;
}

// Growth on the cells layout (packed_layout.h, CellGeometry). A cell on the grid's edge finds
// zero for the neighbour it lacks: the cell it reads there (at the other end of a row or slice,
// or the halo) never counts.
//
// What a cell receives from its neighbour n in direction d is split into a part fixed during
// growth, which GrowthSourcesVector writes once after loading at the receiving cell, and what n
// is (planes kSendsAxon, AXON or NEURON, and kSendsDendrite, DENDRITE or NEURON, read there).
// The fixed part is one vector per direction: the lanes in which n sends growth toward the cell
// once it is an AXON or a DENDRITE (its mask bit d ^ 1) or as a NEURON (whether d is on its axon
// axis), zero where the cell has no neighbour in direction d. An AXON or NEURON n then sends
// axon growth where that bit is set, and a DENDRITE n dendrite growth where it is set, a NEURON
// n where it is not: for the cells with no neighbour in direction d, which read a NEURON of the
// grid across a row or a slice, the dendrite growth is masked (AVX-512: by a lane mask of the
// eight cells, CellGeometry::inside_bits). The fixed part lies in planes kFrom.., the six
// vectors of a group of eight cells together (GrowFrame::From). A vector that grew is written
// again in two planes (GrowthSeenVector).
//
// GrowVectorInPlace updates the type and gate planes in place, and what the neighbours read of
// a vector that grew is written again once every vector that reads it has grown, so that each
// step reads the types of the step before. A whole phase (CellGrowPhaseT) instead leaves the
// type and gate planes until its end and keeps the new gates in the fixed part of the lanes
// that grew.
//
// GrowFrame holds the displacements, taken from the geometry once per call so that they stay in
// registers across the loop.
struct GrowFrame {
  std::uint64_t* q0;  // the first cell of plane 0
  std::ptrdiff_t stride;
  std::ptrdiff_t offset[6];
  const std::uint64_t* inside;
  std::ptrdiff_t span;
  std::uint64_t* from;  // the fixed part (planes kFrom..)
  const std::uint8_t* inside_bits;
  int partial;  // the vector that holds cells past the grid's end, if any (else the vectors)
  GrowFrame(Block& b, const CellGeometry& g)
      : q0(b.plane[0] + g.halo),
        stride(g.stride),
        inside(g.inside.data()),
        span(g.span()),
        from(b.plane[kFrom]),
        inside_bits(g.inside_bits.data()),
        partial(g.cells % 8 != 0 ? g.vectors - 1 : g.vectors) {
    for (int d = 0; d < 6; ++d) offset[d] = g.offset[d];
  }
  // Vector d of vector v's fixed part, what its cells can receive from direction d (only a
  // BLANK cell reads it; after a whole phase, CellGrowPhaseT, vectors 0..2 hold the gate of a
  // lane that grew in it).
  V8& From(int v, int d) const { return At(from + (static_cast<std::ptrdiff_t>(v) * 6 + d) * 8); }
  // Which of cells 8 v.. 8 v + 7 have a neighbour in direction d, bit i for cell 8 v + i: an
  // AVX-512 lane mask.
  std::uint8_t Inside(int v, int d) const {
    return inside_bits[8 * static_cast<std::ptrdiff_t>(v) + d];
  }
};

// What the neighbours read of vector v, from its cells' type.
inline __attribute__((always_inline)) void GrowthSeenVector(const GrowFrame& f, int v) {
  std::uint64_t* q = f.q0 + 8 * static_cast<std::ptrdiff_t>(v);
  auto pl = [&](int k) -> V8& { return At(q + k * f.stride); };
  const V8 T0 = pl(kT0), T1 = pl(kT1);
  pl(kSendsAxon) = T0 ^ T1;  // NEURON (T0 = 1, T1 = 0) or AXON (0, 1)
  pl(kSendsDendrite) = T0;   // NEURON or DENDRITE (1, 1)
}

// The fixed part of what the cells of vector v receive from each direction d (spec 5), read from
// the neighbour there: for a NEURON, whether d is on its axon axis (the axis of d ^ 1); for any
// other cell, which sends only once it is an AXON or a DENDRITE, its mask bit d ^ 1; zero where
// the cell has no neighbour in direction d. Then GrowthSeenVector.
inline __attribute__((always_inline)) void GrowthSourcesVector(const GrowFrame& f, int v) {
  const std::ptrdiff_t c = 8 * static_cast<std::ptrdiff_t>(v);
  std::uint64_t* q = f.q0 + c;
#pragma GCC unroll 6
  for (int d = 0; d < 6; ++d) {
    auto nb = [&](int k) { return LoadU(q + k * f.stride + f.offset[d]); };
    const V8 neuron = nb(kT0) & ~nb(kT1);
    const V8 on_axis = AxisIs(d >> 1, nb(kG1), nb(kG2));
    const V8 mask = nb(kM0 + (d ^ 1));
    const V8 in = LoadU(f.inside + d * f.span + c);
    f.From(v, d) = Mux(neuron, on_axis, mask) & in;
  }
  GrowthSeenVector(f, v);
}

// GrowthSourcesVector for a whole block in two passes: first what each cell sends toward each
// direction e once it is an AXON or a DENDRITE, or as a NEURON (its mask bit e, or whether e is
// on its axon axis), from its own planes into planes kToward + e; then the fixed part of each
// cell from those planes at its neighbours. This loads ten aligned vectors and six at the
// neighbours where GrowthSourcesVector loads five planes at each of six neighbours.
inline void GrowthSourcesBlock(const GrowFrame& f, int vectors) {
  for (int v = 0; v < vectors; ++v) {
    std::uint64_t* q = f.q0 + 8 * static_cast<std::ptrdiff_t>(v);
    auto pl = [&](int k) -> V8& { return At(q + k * f.stride); };
    const V8 T0 = pl(kT0), T1 = pl(kT1), G1 = pl(kG1), G2 = pl(kG2);
    const V8 neuron = T0 & ~T1;
#pragma GCC unroll 6
    for (int e = 0; e < 6; ++e) pl(kToward + e) = Mux(neuron, AxisIs(e >> 1, G1, G2), pl(kM0 + e));
  }
  for (int v = 0; v < vectors; ++v) {
    const std::ptrdiff_t c = 8 * static_cast<std::ptrdiff_t>(v);
    std::uint64_t* q = f.q0 + c;
#pragma GCC unroll 6
    for (int d = 0; d < 6; ++d) {
      const V8 sends = LoadU(q + (kToward + (d ^ 1)) * f.stride + f.offset[d]);
#if defined(__AVX512F__)
      f.From(v, d) = reinterpret_cast<V8>(
          _mm512_maskz_mov_epi64(f.Inside(v, d), reinterpret_cast<__m512i>(sends)));
#else
      f.From(v, d) = sends & LoadU(f.inside + d * f.span + c);
#endif
    }
    GrowthSeenVector(f, v);
  }
}

// The axon and dendrite growth (*a, *dd) that vector v's cells receive from direction
// d, from its fixed part and what the neighbour there is (x[2 d], x[2 d + 1] for d < given, else
// loaded from planes kSendsAxon and kSendsDendrite; q: the vector's first cell in plane 0).
// kPastEnd as for GrowVectorInPlace.
template <bool kPastEnd>
inline __attribute__((always_inline)) void SourcesReceived(const GrowFrame& f, int v, int d,
                                                           const std::uint64_t* q, const V8* x,
                                                           int given, V8* a, V8* dd) {
  const V8 axon = d < given ? x[2 * d] : LoadU(q + kSendsAxon * f.stride + f.offset[d]);
  const V8 dendrite = d < given ? x[2 * d + 1] : LoadU(q + kSendsDendrite * f.stride + f.offset[d]);
  V8 from = f.From(v, d);
#if defined(__AVX512F__)
  asm("" : "+v"(from));  // loaded once for its two uses (GCC would fold it into both)
#endif
  *a = from & axon;
  if (d >= 4 && !kPastEnd) {
    *dd = dendrite & (axon ^ from);
  } else {
#if defined(__AVX512F__)
    *dd = reinterpret_cast<V8>(_mm512_maskz_ternarylogic_epi64(
        f.Inside(v, d), reinterpret_cast<__m512i>(dendrite), reinterpret_cast<__m512i>(axon),
        reinterpret_cast<__m512i>(from), 0x60));
#else
    *dd = dendrite & (axon ^ from) &
          LoadU(f.inside + d * f.span + 8 * static_cast<std::ptrdiff_t>(v));
#endif
  }
}

// GrowVector for one vector of eight cells, in place, from what its neighbours are. Returns
// whether any lane grew; the type and gate planes are written only then, since a vector in
// which nothing grew keeps them (stored every time, they also make every line dirty). What the
// neighbours in directions 0..kGiven - 1 are may be given instead (axon and dendrite of each,
// x[2 d] and x[2 d + 1]: lane shifts of aligned vectors, SeenWindow), the others loaded. The
// dendrite growth from +-x and +-y is masked, and from +-z too where the vector holds cells past
// the grid's end (kPastEnd: the last vector of a grid whose cells are not whole vectors), whose
// -z neighbour is a cell of the grid; elsewhere a cell with no neighbour in +-z reads the halo
// or a cell past the grid's end, both zero (a cell past the end never grows: its vector is
// masked in every direction).
template <int kGiven = 0, bool kPastEnd = true>
inline __attribute__((always_inline)) bool GrowVectorInPlace(const GrowFrame& f, int v,
                                                             const V8* x = nullptr) {
  std::uint64_t* q = f.q0 + 8 * static_cast<std::ptrdiff_t>(v);
  auto pl = [&](int k) -> V8& { return At(q + k * f.stride); };
  auto received = [&](int d, V8* a, V8* dd) {
    SourcesReceived<kPastEnd>(f, v, d, q, x, kGiven, a, dd);
  };
  V8 t0, t1, g0, g1, g2;
  if (!AnyLane(GrowVector(pl(kT0), pl(kT1), pl(kG0), pl(kG1), pl(kG2), received, &t0, &t1, &g0, &g1,
                          &g2))) {
    return false;
  }
  pl(kT0) = t0;
  pl(kT1) = t1;
  pl(kG0) = g0;
  pl(kG1) = g1;
  pl(kG2) = g2;
  return true;
}

// GrowVectorInPlace with the +-z dendrite growth masked only in the vector that holds cells past
// the grid's end.
template <int kGiven = 0>
inline __attribute__((always_inline)) bool GrowVectorAt(const GrowFrame& f, int v,
                                                        const V8* x = nullptr) {
  if (v < f.partial) return GrowVectorInPlace<kGiven, false>(f, v, x);
  return GrowVectorInPlace<kGiven>(f, v, x);
}

// The growth data of vectors [v0, v1), derived from their loaded cells.
void CellGrowthSources(Block& b, const CellGeometry& g, int v0, int v1) {
  const GrowFrame f(b, g);
  if (v0 == 0 && v1 == g.vectors) return GrowthSourcesBlock(f, g.vectors);
  for (int v = v0; v < v1; ++v) GrowthSourcesVector(f, v);
}

// What the neighbours read of the vectors of [v0, v1) in which a lane grew (grew[v]).
void CellGrowthSeen(Block& b, const CellGeometry& g, int v0, int v1, const std::uint8_t* grew) {
  const GrowFrame f(b, g);
  for (int v = v0; v < v1; ++v) {
    if (grew[v]) GrowthSeenVector(f, v);
  }
}

// One growth step of vectors [v0, v1), in place; grew[v]: a lane of vector v grew.
void CellGrow(Block& b, const CellGeometry& g, int v0, int v1, std::uint8_t* grew, bool* changed) {
  const GrowFrame f(b, g);
  bool any = false;
  for (int v = v0; v < v1; ++v) {
    const bool gv = GrowVectorAt(f, v);
    grew[v] = gv ? 1 : 0;
    any |= gv;
  }
  *changed = any;
}

#if defined(__AVX512F__)
// With AVX-512, what the neighbours of a block's vectors are, in order v = 0, 1, ...: lane
// shifts of aligned vectors of planes kSendsAxon and kSendsDendrite, each loaded once and kept
// for the next vectors, instead of unaligned loads that cross cache lines. Next(v, x) gives
// vector v's, x[2 d] and x[2 d + 1] (axon, dendrite) for the directions d < kGiven, and moves on
// to v + 1: for +-x from the previous, own and next vectors; with the controller's geometry
// compiled in (kRow = 5, kSlice = 25: rows and slices across vectors) +-y and +-z too (the same
// vectors as +-x for +-y, kUp and kUp + 1 vectors away for +-z). The block's steps write a vector
// again only after every vector that reads it has grown, so what is kept is what a load would
// read.
template <int kRow, int kSlice>
struct SeenWindow {
  static constexpr int kGiven = kRow > 0 ? 6 : 2;
  static constexpr int kUp = kSlice / 8, kShift = kSlice % 8;
  const std::uint64_t* plane[2];
  V8 kept[4][2];  // vectors v - 1 and v; the +-z windows, v + kUp and v - kUp - 1
  explicit SeenWindow(const GrowFrame& f) {
    plane[0] = f.q0 + kSendsAxon * f.stride;
    plane[1] = f.q0 + kSendsDendrite * f.stride;
    for (int k = 0; k < 2; ++k) {
      kept[0][k] = LoadA(plane[k] - 8);
      kept[1][k] = LoadA(plane[k]);
      if constexpr (kRow > 0) {
        kept[2][k] = LoadA(plane[k] + 8 * kUp);
        kept[3][k] = LoadA(plane[k] - 8 * (kUp + 1));
      }
    }
  }
  // Also vector v's own two planes, own[k].
  inline __attribute__((always_inline)) void Next(int v, V8 x[12], V8 own[2]) {
    const std::ptrdiff_t c = 8 * static_cast<std::ptrdiff_t>(v);
    for (int k = 0; k < 2; ++k) {
      own[k] = kept[1][k];
      const V8 after = LoadA(plane[k] + c + 8);
      x[k] = AlignQ<1>(kept[1][k], after);
      x[2 + k] = AlignQ<7>(kept[0][k], kept[1][k]);
      if constexpr (kRow > 0) {
        x[4 + k] = AlignQ<kRow>(kept[1][k], after);
        x[6 + k] = AlignQ<8 - kRow>(kept[0][k], kept[1][k]);
        const V8 z_up = LoadA(plane[k] + c + 8 * (kUp + 1));
        const V8 z_down = LoadA(plane[k] + c - 8 * kUp);
        x[8 + k] = AlignQ<kShift>(kept[2][k], z_up);
        x[10 + k] = AlignQ<8 - kShift>(kept[3][k], z_down);
        kept[2][k] = z_up;
        kept[3][k] = z_down;
      }
      kept[0][k] = kept[1][k];
      kept[1][k] = after;
    }
  }
  inline __attribute__((always_inline)) void Next(int v, V8 x[12]) {
    V8 own[2];
    Next(v, x, own);
  }
};
#endif

// A growth step of the whole block in one pass: what the neighbours read of vector u is written
// again as soon as the last vector that reads it has grown. The vectors that read u's cells lie
// within `lag` vectors of u on either side (lag = ceil(x * y / 8), the z displacement), so u is
// written after vector u + lag has grown and before vector u + lag + 1, the first that does not
// read u, reads anything.
template <int kRow = 0, int kSlice = 0>
void CellGrowBlockT(Block& b, const CellGeometry& g, std::uint8_t* grew, bool* changed) {
  const GrowFrame f(b, g);
  int reach = 0;
  for (int d = 0; d < 6; ++d) reach = std::max(reach, std::abs(g.offset[d]));
  const int lag = (reach + 7) / 8;
  bool any = false;
#if defined(__AVX512F__)
  using Window = SeenWindow<kRow, kSlice>;
  Window w(f);
#endif
  for (int v = 0; v < g.vectors; ++v) {
#if defined(__AVX512F__)
    V8 x[12];
    w.Next(v, x);
    const bool gv = GrowVectorAt<Window::kGiven>(f, v, x);
#else
    const bool gv = GrowVectorAt(f, v);
#endif
    grew[v] = gv ? 1 : 0;
    any |= gv;
    const int u = v - lag;
    if (u >= 0 && grew[u]) GrowthSeenVector(f, u);
  }
  for (int u = std::max(0, g.vectors - lag); u < g.vectors; ++u) {
    if (grew[u]) GrowthSeenVector(f, u);
  }
  *changed = any;
}

void CellGrowBlock(Block& b, const CellGeometry& g, std::uint8_t* grew, bool* changed) {
#if defined(__AVX512F__)
  if (g.x == 5 && g.y == 5) return CellGrowBlockT<5, 25>(b, g, grew, changed);
#endif
  CellGrowBlockT(b, g, grew, changed);
}

// One vector's growth step in the phase: own[0], own[1] its cells' two planes, x the given
// neighbours' (as for GrowVectorInPlace). Where a lane grew: its gate into the fixed vectors
// 0..2, the vector's new two planes into next[0], next[1]; returns whether one did.
template <int kGiven, bool kPastEnd>
inline __attribute__((always_inline)) bool GrowVectorSeen(const GrowFrame& f, int v,
                                                          const V8 own[2], const V8* x, V8* next) {
  const std::uint64_t* q = f.q0 + 8 * static_cast<std::ptrdiff_t>(v);
  V8 a[6], dd[6];
#pragma GCC unroll 6
  for (int d = 0; d < 6; ++d) SourcesReceived<kPastEnd>(f, v, d, q, x, kGiven, &a[d], &dd[d]);
  V8 any_a, one_a, any_d, one_d;
  OneOfSix(a, &any_a, &one_a);
  OneOfSix(dd, &any_d, &one_d);
  const V8 new_a = NorAnd(own[0], own[1], one_a);
  const V8 new_d = Nor3(own[0], own[1], any_a) & one_d;
  const V8 grown = new_a | new_d;
  if (!AnyLane(grown)) return false;
  V8 g0, g1, g2;
  GrownGate(a, dd, new_a, new_d, f.From(v, 0) & ~grown, f.From(v, 1) & ~grown,
            f.From(v, 2) & ~grown, &g0, &g1, &g2);
  f.From(v, 0) = g0;
  f.From(v, 1) = g1;
  f.From(v, 2) = g2;
  next[0] = own[0] | new_a;
  next[1] = own[1] | new_d;
  return true;
}

// A whole growth phase of a block: steps until one grows nothing or max_steps have run; returns
// whether the last grew nothing. A cell's type is read from the two planes its neighbours read
// (AXON or NEURON, DENDRITE or NEURON: BLANK where both are zero), so the type and gate planes
// are not read during the phase, only after it: a vector's step reads its six fixed vectors and
// the neighbours' two planes, 8 lines where a step of CellGrowBlockT reads 13, so that a
// 24x24x24 block's growth data stays within a core's second-level cache. What a vector that grew
// is now waits in a ring of lag + 1 vectors (as in CellGrowBlockT, lag vectors later the last
// vector that reads it has grown) before it is written to those planes; the gate of each lane
// that grew goes into the lane's first three fixed vectors, which only a BLANK cell reads (a cell
// grows once). After the last step the type and gate planes are written from them where a lane
// grew.
template <int kRow = 0, int kSlice = 0>
bool CellGrowPhaseT(Block& b, const CellGeometry& g, int max_steps, std::uint8_t* grew) {
  const GrowFrame f(b, g);
  int reach = 0;
  for (int d = 0; d < 6; ++d) reach = std::max(reach, std::abs(g.offset[d]));
  const int lag = (reach + 7) / 8;
  std::vector<V8> ring(2 * static_cast<std::size_t>(lag + 1));
  std::uint64_t* const seen[2] = {f.q0 + kSendsAxon * f.stride, f.q0 + kSendsDendrite * f.stride};
  auto write_back = [&](int u, int slot) {
    At(seen[0] + 8 * static_cast<std::ptrdiff_t>(u)) = ring[2 * static_cast<std::size_t>(slot)];
    At(seen[1] + 8 * static_cast<std::ptrdiff_t>(u)) = ring[2 * static_cast<std::size_t>(slot) + 1];
  };
  bool stable = false;
  bool any_grew = false;
  for (int step = 0; step < max_steps && !stable; ++step) {
    bool any = false;
#if defined(__AVX512F__)
    SeenWindow<kRow, kSlice> w(f);
    constexpr int kGiven = SeenWindow<kRow, kSlice>::kGiven;
#else
    constexpr int kGiven = 0;
#endif
    int slot = 0;  // vector v's slot, v % (lag + 1)
    for (int v = 0; v < g.vectors; ++v) {
      V8 own[2];
#if defined(__AVX512F__)
      V8 x[12];
      w.Next(v, x, own);
#else
      const V8* x = nullptr;  // every neighbour loaded
      own[0] = LoadA(seen[0] + 8 * static_cast<std::ptrdiff_t>(v));
      own[1] = LoadA(seen[1] + 8 * static_cast<std::ptrdiff_t>(v));
#endif
      V8* next = &ring[2 * static_cast<std::size_t>(slot)];
      const bool gv = v < f.partial ? GrowVectorSeen<kGiven, false>(f, v, own, x, next)
                                    : GrowVectorSeen<kGiven, true>(f, v, own, x, next);
      grew[v] = gv ? 1 : 0;
      any |= gv;
      slot = slot == lag ? 0 : slot + 1;  // also vector v - lag's
      const int u = v - lag;
      if (u >= 0 && grew[u]) write_back(u, slot);
    }
    for (int u = std::max(0, g.vectors - lag); u < g.vectors; ++u) {
      if (grew[u]) write_back(u, u % (lag + 1));
    }
    stable = !any;
    any_grew |= any;
  }
  if (!any_grew) return stable;
  for (int v = 0; v < g.vectors; ++v) {
    std::uint64_t* q = f.q0 + 8 * static_cast<std::ptrdiff_t>(v);
    auto pl = [&](int k) -> V8& { return At(q + k * f.stride); };
    const V8 A = pl(kSendsAxon), D = pl(kSendsDendrite);
    const V8 grown = NorAnd(pl(kT0), pl(kT1), A | D);
    if (!AnyLane(grown)) continue;
    pl(kT0) = D;
    pl(kT1) = A ^ D;
    pl(kG0) = OrAnd(pl(kG0), grown, f.From(v, 0));
    pl(kG1) = OrAnd(pl(kG1), grown, f.From(v, 1));
    pl(kG2) = OrAnd(pl(kG2), grown, f.From(v, 2));
  }
  return stable;
}

bool CellGrowPhase(Block& b, const CellGeometry& g, int max_steps, std::uint8_t* grew) {
#if defined(__AVX512F__)
  if (g.x == 5 && g.y == 5) return CellGrowPhaseT<5, 25>(b, g, max_steps, grew);
#endif
  return CellGrowPhaseT(b, g, max_steps, grew);
}

}  // namespace
}  // namespace codi::packed::CODI_KERNEL_NS

#endif  // CODI_SIM_PACKED_GROWTH_H_
