// packed_signal.h: the packed kernels' signaling (spec 6 and 7) on the cells layout and in the
// lanes form, and the records it reads, for the instruction set of the including file
// (packed_kernel.h).
#ifndef CODI_SIM_PACKED_SIGNAL_H_
#define CODI_SIM_PACKED_SIGNAL_H_

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

#include "sim/packed_layout.h"
#include "sim/packed_ops.h"

namespace codi::packed::CODI_KERNEL_NS {
namespace {

// Adds one to the bit-sliced count c (three bits) in the lanes of x.
template <class V>
inline void CountUp(V x, V c[3]) {
  const V c0 = c[0] & x;
  c[0] ^= x;
  c[2] |= c[1] & c0;
  c[1] ^= c0;
}

// The constant inputs and bias of a neuron's record (packed_layout.h): the mux logic adds, for
// each direction d, the bit s_d ? pass_d : inhibit_d, which is the signal for an excitatory
// input, its complement 1 - s_d for an inhibitory one, 0 for no input and 1 for a constant
// one (both bits set), so that the sum is pe - pn + nI + nC with nI inhibitory and nC constant
// inputs. This sets nC and the bias bit (worth 2) so that nI + nC + 2 bias = 4 in every neuron
// lane: bias where the neuron has three or more excitatory inputs (then at most one is
// inhibitory), and then the lowest free directions (those it takes nothing from) constant until
// the sum is 4. There are always enough: a neuron takes inputs from at most the four directions
// off its axon axis, so with nP excitatory inputs and bias 0 (nP <= 2) it has 6 - nP - nI >=
// 4 - nI free directions, with bias 1 (3 <= nP <= 4) 6 - nP - nI >= 2 - nI. pass and inhibit
// are updated in place; returns the bias lanes.
template <class V>
inline V BalanceInputs(V neuron, V pass[6], V inhibit[6]) {
  const V zero = neuron ^ neuron;
  V np[3] = {zero, zero, zero}, h[3] = {zero, zero, zero};
  for (int d = 0; d < 6; ++d) {
    CountUp(pass[d] & neuron, np);
    CountUp(inhibit[d], h);
  }
  const V bias = neuron & (np[2] | (np[1] & np[0]));
  h[2] |= h[1] & bias;  // h += 2 bias (h <= 1 where bias is set)
  h[1] ^= bias;
  for (int d = 0; d < 6; ++d) {
    const V take = neuron & ~(pass[d] | inhibit[d]) & ~h[2];  // free, and h < 4
    pass[d] |= take;
    inhibit[d] |= take;
    CountUp(take, h);
  }
  return bias;
}

// Spec 6, the structural part, for one vector of cells: the lanes in which the cell takes its
// neighbour's signal. A neighbour n sends toward c when it is an AXON, a DENDRITE whose gate
// points at c, or a NEURON with c on its axon axis; c takes the signal from d when it is an AXON
// with gate d, a DENDRITE with gate other than d, or a NEURON with d off its axon axis. Nb(d, k):
// plane k of the neighbours in direction d; Inside(d): the lanes of the cells that have one;
// Put(k, v) stores record vector k. The neuron's constant inputs and bias as BalanceInputs.
template <class V, class NbF, class InsideF, class PutF>
inline void BuildVector(V T0, V T1, V G0, V G1, V G2, const V* M, NbF Nb, InsideF Inside,
                        PutF Put) {
  const V axon = T1 & ~T0, dend = T1 & T0, neuron = T0 & ~T1;
  V pass[6], inhibit[6];
#pragma GCC unroll 6
  for (int d = 0; d < 6; ++d) {
    const int e = d ^ 1;
    const V nt0 = Nb(d, kT0), nt1 = Nb(d, kT1);
    const V n_neuron = nt0 & ~nt1;
    const V sends = ((nt1 & ~nt0) | (nt1 & nt0 & GateIs(e, Nb(d, kG0), Nb(d, kG1), Nb(d, kG2))) |
                     (n_neuron & AxisIs(d >> 1, Nb(d, kG1), Nb(d, kG2)))) &
                    Inside(d);
    const V gate_d = GateIs(d, G0, G1, G2);
    const V takes = (axon & gate_d) | (dend & ~gate_d) | (neuron & ~AxisIs(d >> 1, G1, G2));
    const V recv = sends & takes;
    pass[d] = recv & (~neuron | M[d]);
    inhibit[d] = recv & neuron & ~M[d];
  }
  const V bias = BalanceInputs(neuron, pass, inhibit);
  for (int d = 0; d < 6; ++d) {
    Put(kPass + d, pass[d]);
    Put(kInhibit + d, inhibit[d]);
  }
  Put(kNeuron, neuron);
  Put(kBias, bias);
}

// The threshold of the signaling step below, whose five-bit sum y is the counter's new value s
// plus kBase: Fires(y) gives the lanes with s > T, that is y >= T + kBase + 1.
// ConstThreshold has T compiled in, which turns the compare into at most four operations;
// VecThreshold takes it at run time as all-ones or all-zero vectors (five operations).
template <int kT, int kBase>
struct ConstThreshold {
  explicit ConstThreshold(int threshold) { (void)threshold; }  // == kT (the caller's choice)
  template <class V>
  V Fires(const V* y) const {
    constexpr int k = kT + kBase + 1;
    static_assert(k > 0 && k < 32, "the compare needs a five-bit constant");
    int i = 0;
    while (i < 5 && !((k >> i) & 1)) ++i;  // below k's lowest set bit every y is at least k
    V g = y[i++];
    // Two bits at a time: g becomes "y's bits up to i + 1 are at least k's".
    for (; i + 1 < 5; i += 2) {
      const bool k0 = (k >> i) & 1, k1 = (k >> (i + 1)) & 1;
      if (!k0 && !k1) {
        g = Or3(y[i + 1], y[i], g);
      } else if (!k0) {
        g = AndOr(y[i + 1], y[i], g);
      } else if (!k1) {
        g = OrAnd(y[i + 1], y[i], g);
      } else {
        g = And3(y[i + 1], y[i], g);
      }
    }
    if (i < 5) g = ((k >> i) & 1) ? (y[i] & g) : (y[i] | g);
    return g;
  }
  // The same from y's low three bits and, for its top two, the last adder's carry c and the
  // counter's sign bit a3 (y4 y3 = c + ~a3): two operations, "y's low bits are at least k's"
  // and then the compare of the top bits with that as the tie-break.
  // Without vpternlog, the same from y's top bits themselves.
  template <class V>
  V FiresTop(V y0, V y1, V y2, V c, V a3) const {
    constexpr int k = kT + kBase + 1, lo = k & 7, hi = k >> 3;
    static_assert(k > 0 && k < 32, "the compare needs a five-bit constant");
    if constexpr (HasTernOp<V>()) {
      V low, r;
      TernOp<LowAtLeast(lo)>(y2, y1, y0, &low);
      TernOp<TopAtLeast(hi)>(c, a3, low, &r);
      return r;
    } else {
      V y[5];
      SumOf(y0, y1, y2, c, a3, y);
      return Fires(y);
    }
  }

 private:
  // The truth table of "(y2 y1 y0) >= lo" over (y2, y1, y0).
  static constexpr int LowAtLeast(int lo) {
    int imm = 0;
    for (int i = 0; i < 8; ++i) imm |= (i >= lo ? 1 : 0) << i;
    return imm;
  }
  // The truth table over (c, a3, g) of "c + ~a3 > hi, or == hi and g".
  static constexpr int TopAtLeast(int hi) {
    int imm = 0;
    for (int i = 0; i < 8; ++i) {
      const int top = ((i >> 2) & 1) + (1 - ((i >> 1) & 1));
      imm |= (top > hi || (top == hi && (i & 1)) ? 1 : 0) << i;
    }
    return imm;
  }
};
template <class V, int kBase>
struct VecThreshold {
  V kb[5];  // the bits of T + kBase
  explicit VecThreshold(int threshold) {
    const V zero = V{} ^ V {};
    for (int i = 0; i < 5; ++i) kb[i] = (((threshold + kBase) >> i) & 1) ? ~zero : zero;
  }
  V Fires(const V* y) const {
    V gt = y[0] & ~kb[0];
    for (int i = 1; i < 5; ++i) gt = MajNot(y[i], kb[i], gt);
    return gt;
  }
  V FiresTop(V y0, V y1, V y2, V c, V a3) const {
    V y[5];
    SumOf(y0, y1, y2, c, a3, y);
    return Fires(y);
  }
};

// Spec 6 and 7, the signaling step for one vector of cells: AXON copies its parent, DENDRITE
// combines its inputs (XOR, or OR), NEURON adds its inputs to its counter, fires above T and
// saturates at -8. s[d]: the neighbours' signals; Rec(k): record vector k; acc: the counter,
// updated in place; returns the next signal. Each input is one multiplexer, b_d = s_d ? kPass
// + d : kInhibit + d, that is s_d for an excitatory (or plain) input, 1 - s_d for an inhibitory one
// and 1 for a constant one, so that with the record's bias (BalanceInputs) y = (acc + 8) + sum b_d
// + 2 bias = s + 12, s = acc + pe - pn, from one carry-save tree of six full adders; the counter's
// sign bit enters inverted (acc + 8) and, with the last carry, stands for y's top two bits. y stays
// in 0..23 (s in -12..11 while the counter is at most 7). Every cell that is not a NEURON keeps its
// counter at zero (the step writes zero there), so its y gives its XOR or OR at once. 28
// operations a vector at every T with XOR dendrites, 29 with OR.
template <bool kOr, class V, class RecF, class ThrF>
inline V SignalVectorMux(const V* s, RecF Rec, V* acc, const ThrF& thr) {
  V b[6];
#pragma GCC unroll 6
  for (int d = 0; d < 6; ++d) b[d] = Mux(s[d], Rec(kPass + d), Rec(kInhibit + d));
  V s1, c1, s2, c2, c3, s4, c4, c5, c6, y[3];
  // Weight 1: b0..b5, acc0.
  FullAdd(b[0], b[1], b[2], &s1, &c1);
  FullAdd(b[3], b[4], b[5], &s2, &c2);
  FullAdd(s1, s2, acc[0], &y[0], &c3);
  // Weight 2: c1, c2, c3, acc1, bias.
  FullAdd(c1, c2, c3, &s4, &c4);
  FullAdd(s4, acc[1], Rec(kBias), &y[1], &c5);
  // Weight 4: c4, c5, acc2; weight 8: c6 and ~acc3, so that y's top bits are y4 y3 = c6 +
  // ~acc3, which every operation below reads as (c6, acc3) without computing them.
  FullAdd(c4, c5, acc[2], &y[2], &c6);
  const V a3 = acc[3];
  // A DENDRITE's (or AXON's) counter is zero, and it has neither constant inputs nor bias, so
  // its y is 8 plus the number of its inputs that fire (at most 5): y0 is their XOR, and one
  // fires when y's low three bits are not all zero.
  const V comb = kOr ? Or3(y[0], y[1], y[2]) : y[0];
  // A neuron fires when s > T; it saturates at -8 when s < -8, that is y < 4; else its new
  // counter is s = y - 12 = y + 4 (mod 16): bits y0, y1, ~y2 and y3 ^ y2.
  const V neuron = Rec(kNeuron);
  const V fire = thr.FiresTop(y[0], y[1], y[2], c6, a3);
  const V keep = neuron & ~fire;
  const V at_least_4 = OrNotOr(c6, a3, y[2]);
  // The new bit 3 where y >= 4, else 1 (-8): ~at_least_4 | (y3 ^ y2).
  const V bit_3 = SaturatedOrBit3(c6, a3, y[2]);
  acc[0] = And3(y[0], keep, at_least_4);
  acc[1] = And3(y[1], keep, at_least_4);
  acc[2] = AndNotAnd(keep, y[2], at_least_4);
  acc[3] = keep & bit_3;
  return Mux(neuron, fire, comb);
}

// The offset of the step's sum: y = s + kMuxBase.
inline constexpr int kMuxBase = 12;

// The signaling step for vectors V with the threshold Thr, built from the threshold once per
// call.
template <bool kOr, class V, class Thr>
struct MuxLogic {
  Thr thr;
  explicit MuxLogic(int threshold) : thr(threshold) {}
  template <class RecF>
  V operator()(const V* s, RecF rec, V* acc) const {
    return SignalVectorMux<kOr>(s, rec, acc, thr);
  }
};
template <class L>
struct LogicTag {
  using type = L;
};

// The records of vectors [v0, v1) from the grown cells (BuildVector).
void CellBuild(Block& b, const CellGeometry& g, int v0, int v1) {
  for (int v = v0; v < v1; ++v) {
    const int c = 8 * v;
    std::uint64_t* q = b.plane[0] + g.halo + c;
    auto pl = [&](int k) { return At(q + k * g.stride); };
    const V8 m[6] = {pl(kM0), pl(kM1), pl(kM2), pl(kM3), pl(kM4), pl(kM5)};
    auto nb = [&](int d, int k) { return LoadU(q + k * g.stride + g.offset[d]); };
    auto inside = [&](int d) { return LoadU(g.inside.data() + d * g.span() + c); };
    std::uint64_t* r = b.record + static_cast<std::ptrdiff_t>(v) * kRecord * 8;
    auto put = [&](int k, V8 x) { At(r + 8 * k) = x; };
    BuildVector(pl(kT0), pl(kT1), pl(kG0), pl(kG1), pl(kG2), m, nb, inside, put);
  }
}

// The inject and clamp bits of one vector of cells after its step: an injected NEURON fires
// whatever its inputs, and resets; a clamped one ends with sig 0 and acc 0 (clamp wins). r: the
// vector's record; o: its new signals.
inline void FixVector(std::uint64_t* r, V8 inject, V8 clamp, V8& o) {
  const V8 neuron = At(r + 8 * kNeuron);
  const V8 fire = inject & neuron, off = clamp & neuron;
  o = (o | fire) & ~off;
  for (int k = 0; k < 4; ++k) At(r + 8 * (kAcc + k)) &= ~(fire | off);
}

// One signaling step of vectors [v0, v1) from the signal plane sig into out. kRow and kSlice:
// 0, or a geometry compiled in (AVX-512 only) whose row x = kRow is shorter than a vector and
// whose slice x * y = kSlice is not a whole number of vectors (the controller's 5x5x5): then
// the y and z neighbours are lane shifts of aligned vectors as the x neighbours are, instead of
// unaligned loads that each cross a cache line.
template <class Logic, int kRow = 0, int kSlice = 0>
inline __attribute__((always_inline)) void CellSignalT(Block& b, const CellGeometry& g,
                                                       const SignalConfig& cfg, int v0, int v1,
                                                       const std::uint64_t* sig,
                                                       std::uint64_t* out) {
  const Logic logic(cfg.threshold);
  // With AVX-512 the +-x neighbours come from the vector before, the cell's own and the one
  // after (aligned loads, each used three times) by a lane shift (AlignQ); the others, and all
  // six with narrower registers (where a shift across them costs more than the unaligned load),
  // are unaligned loads, each a load of its own (the empty asm), not folded into the
  // multiplexer that reads it.
#if defined(__AVX512F__)
  V8 before = LoadA(sig + g.halo + 8 * v0 - 8), own = LoadA(sig + g.halo + 8 * v0);
  // The compiled geometry's z neighbours: cells c + kSlice.. lie in the vectors kUp and kUp + 1
  // after the cell's own, at word kSlice % 8 of the first; cells c - kSlice.. in the vectors
  // kUp + 1 and kUp before it.
  constexpr int kUp = kSlice / 8, kShift = kSlice % 8;
  [[maybe_unused]] V8 up_lo{}, down_lo{};
  if constexpr (kRow > 0) {
    static_assert(kRow < 8 && kShift != 0, "a row within a vector, a slice across two");
    up_lo = LoadA(sig + g.halo + 8 * (v0 + kUp));
    down_lo = LoadA(sig + g.halo + 8 * (v0 - kUp - 1));
  }
#endif
  for (int v = v0; v < v1; ++v) {
    const int p = g.halo + 8 * v;
    const std::uint64_t* sp = sig + p;
    V8 s[6];
#if defined(__AVX512F__)
    const V8 after = LoadA(sp + 8);
    s[0] = AlignQ<1>(own, after);
    s[1] = AlignQ<7>(before, own);
    if constexpr (kRow > 0) {
      s[2] = AlignQ<kRow>(own, after);
      s[3] = AlignQ<8 - kRow>(before, own);
      const V8 up_hi = LoadA(sp + 8 * (kUp + 1)), down_hi = LoadA(sp - 8 * kUp);
      s[4] = AlignQ<kShift>(up_lo, up_hi);
      s[5] = AlignQ<8 - kShift>(down_lo, down_hi);
      up_lo = up_hi;
      down_lo = down_hi;
    }
    before = own;
    own = after;
#else
    s[0] = LoadU(sp + 1);
    s[1] = LoadU(sp - 1);
#endif
    if constexpr (kRow == 0) {
#pragma GCC unroll 4
      for (int d = 2; d < 6; ++d) {
        V8 x = LoadU(sp + g.offset[d]);
#if defined(__AVX512F__)
        asm("" : "+v"(x));
#endif
        s[d] = x;
      }
    }
    std::uint64_t* r = b.record + static_cast<std::ptrdiff_t>(v) * kRecord * 8;
    // The neuron vector and the counter bits are held in registers as well: the mux logic
    // reads each twice, and GCC would load each twice.
    auto rec = [r](int k) {
      V8 x = At(r + 8 * k);
#if defined(__AVX512F__)
      if (k == kNeuron || k >= kAcc) asm("" : "+v"(x));
#endif
      return x;
    };
    V8 acc[4] = {rec(kAcc), rec(kAcc + 1), rec(kAcc + 2), rec(kAcc + 3)};
    At(out + p) = logic(s, rec, acc);
    for (int k = 0; k < 4; ++k) At(r + 8 * (kAcc + k)) = acc[k];
  }
  // Then the inject and clamp bits, a vector of eight cells at a time on
  // the vectors that hold an injected or clamped cell: the planes are zero elsewhere.
  const std::uint64_t* inj = b.plane[kInj] + g.halo;
  const std::uint64_t* clamp = b.plane[kClamp] + g.halo;
  for (auto it = std::lower_bound(b.fixed.begin(), b.fixed.end(), v0);
       it != b.fixed.end() && *it < v1; ++it) {
    const int c = 8 * *it;
    FixVector(b.record + static_cast<std::ptrdiff_t>(*it) * kRecord * 8, LoadA(inj + c),
              LoadA(clamp + c), At(out + g.halo + c));
  }
}

// CellSignalT with the controller's geometry compiled in where it applies.
template <class Logic>
inline __attribute__((always_inline)) void CellSignalOf(Block& b, const CellGeometry& g,
                                                        const SignalConfig& cfg, int v0, int v1,
                                                        const std::uint64_t* sig,
                                                        std::uint64_t* out) {
#if defined(__AVX512F__)
  if (g.x == 5 && g.y == 5) return CellSignalT<Logic, 5, 25>(b, g, cfg, v0, v1, sig, out);
#endif
  CellSignalT<Logic>(b, g, cfg, v0, v1, sig, out);
}

// Calls f(std::integral_constant<int, t>) for t = kT..7 (7 for anything above).
template <int kT, class F>
void WithThreshold(int t, F f) {
  if constexpr (kT < 7) {
    if (t != kT) return WithThreshold<kT + 1>(t, f);
  }
  f(std::integral_constant<int, kT>{});
}
// Calls f(LogicTag<L>{}) with the signaling step L for c: the threshold compiled in (T = 0..7)
// where vpternlog makes that pay (AVX-512), else taken at run time (which compiles an eighth as
// much).
template <class F>
void WithCellLogic(const SignalConfig& c, F f) {
  if constexpr (!HasTernOp<V8>()) {
    if (c.dendrite_or) return f(LogicTag<MuxLogic<true, V8, VecThreshold<V8, kMuxBase>>>{});
    f(LogicTag<MuxLogic<false, V8, VecThreshold<V8, kMuxBase>>>{});
  } else {
    WithThreshold<0>(c.threshold, [&](auto t) {
      using Thr = ConstThreshold<decltype(t)::value, kMuxBase>;
      if (c.dendrite_or) return f(LogicTag<MuxLogic<true, V8, Thr>>{});
      f(LogicTag<MuxLogic<false, V8, Thr>>{});
    });
  }
}

// steps signaling steps of a whole block whose records fit a core's second-level cache
// (RecordsCached; a larger block signals in the lanes form), one after another.
void CellSignal(Block& b, const CellGeometry& g, const SignalConfig& c, int steps) {
  WithCellLogic(c, [&](auto tag) {
    using L = typename decltype(tag)::type;
    // The planes swapped here and written back once, not stored and loaded again every step.
    std::uint64_t *sig = b.plane[kSig], *out = b.plane[kSigNext];
    for (int i = 0; i < steps; ++i) {
      CellSignalOf<L>(b, g, c, 0, g.vectors, sig, out);
      std::swap(sig, out);
    }
    if (steps % 2 == 1) std::swap(b.plane[kSig], b.plane[kSigNext]);
  });
}

// The lanes form (LaneGeometry): the signal of the cell offset o cells (bits) away from each
// cell of the vector at sp, for a lane's plane: the 64 bytes from the byte that holds its
// first bit, shifted down by the bit within that byte, the bits the shift leaves empty from
// the next byte's 64 (kBytes: o is whole bytes, one read).
inline V8 LoadBytes(const void* p) {
  V8 x;
  std::memcpy(&x, p, sizeof x);
  return x;
}
template <bool kBytes>
inline __attribute__((always_inline)) V8 LaneNeighbour(const std::uint64_t* sp, int o) {
  const int ob = o >= 0 ? o / 8 : -((7 - o) / 8);
  const char* p = reinterpret_cast<const char*>(sp) + ob;
  V8 a = LoadBytes(p);
  if constexpr (!kBytes) {
    const int r = o - 8 * ob;
    if (r != 0) a = (a >> r) | (LoadBytes(p + 1) << (8 - r));
  }
#if defined(__AVX512F__)
  asm("" : "+v"(a));  // a load of its own, as in CellSignalT
#endif
  return a;
}

// One signaling step of a lane in the lanes form, from plane sig into out (each at its cells'
// first vector), the inject and clamp bits after it (as CellSignalT). kSlice: 0, or a slice of
// x * y = kSlice cells compiled in (AVX-512 only), a whole number of words: then the +-z
// neighbours are lane shifts of aligned vectors, each loaded once, instead of reads across
// cache lines.
template <class Logic, bool kBytes, int kSlice = 0>
inline __attribute__((always_inline)) void LaneStepT(const LaneGeometry& g, const SignalConfig& cfg,
                                                     std::uint64_t* lane, const std::uint64_t* sig,
                                                     std::uint64_t* out, const int* fixed,
                                                     int nfixed) {
  const Logic logic(cfg.threshold);
  std::uint64_t* record = lane + g.Record();
#if defined(__AVX512F__)
  // The +-x neighbours: the cell's own vector shifted by one bit, the bit from across each
  // word's end from the next or previous word (valignq of aligned vectors, each loaded once).
  V8 before = LoadA(sig - 8), own = LoadA(sig);
  // The compiled slice's +z neighbours of vector v lie in vectors v + kUp and v + kUp + 1 from
  // word kWord of the first, the -z ones in v - kUp - 1 and v - kUp from word 8 - kWord.
  constexpr int kUp = kSlice / 512, kWord = kSlice / 64 % 8;
  [[maybe_unused]] V8 up_lo{}, down_lo{};
  if constexpr (kSlice > 0) {
    static_assert(kSlice % 64 == 0 && kWord != 0, "a slice of whole words, across vectors");
    up_lo = LoadA(sig + 8 * kUp);
    down_lo = LoadA(sig - 8 * (kUp + 1));
  }
#endif
  for (int v = 0; v < g.vectors; ++v) {
    const std::uint64_t* sp = sig + 8 * v;
    V8 s[6];
#if defined(__AVX512F__)
    const V8 after = LoadA(sp + 8);
    s[0] = (own >> 1) | (AlignQ<1>(own, after) << 63);
    s[1] = (own << 1) | (AlignQ<7>(before, own) >> 63);
    before = own;
    own = after;
    if constexpr (kSlice > 0) {
      const V8 up_hi = LoadA(sp + 8 * (kUp + 1)), down_hi = LoadA(sp - 8 * kUp);
      s[4] = AlignQ<kWord>(up_lo, up_hi);
      s[5] = AlignQ<8 - kWord>(down_lo, down_hi);
      up_lo = up_hi;
      down_lo = down_hi;
    }
#else
    s[0] = LaneNeighbour<false>(sp, 1);
    s[1] = LaneNeighbour<false>(sp, -1);
#endif
    constexpr int kLoaded = kSlice > 0 ? 4 : 6;  // the neighbours read across lines
#pragma GCC unroll 4
    for (int d = 2; d < kLoaded; ++d) s[d] = LaneNeighbour<kBytes>(sp, g.offset[d]);
    // The record's step as in CellSignalT, written out again: a helper shared by both measured
    // slower.
    std::uint64_t* r = record + static_cast<std::ptrdiff_t>(v) * kRecord * 8;
    auto rec = [r](int k) {
      V8 x = At(r + 8 * k);
#if defined(__AVX512F__)
      if (k == kNeuron || k >= kAcc) asm("" : "+v"(x));
#endif
      return x;
    };
    V8 acc[4] = {rec(kAcc), rec(kAcc + 1), rec(kAcc + 2), rec(kAcc + 3)};
    At(out + 8 * v) = logic(s, rec, acc);
    for (int k = 0; k < 4; ++k) At(r + 8 * (kAcc + k)) = acc[k];
  }
  const std::uint64_t* inj = lane + g.Inject();
  const std::uint64_t* clamp = lane + g.Clamp();
  for (int i = 0; i < nfixed; ++i) {
    const int v = fixed[i];
    FixVector(record + static_cast<std::ptrdiff_t>(v) * kRecord * 8, LoadA(inj + 8 * v),
              LoadA(clamp + 8 * v), At(out + 8 * v));
  }
}

void LaneSignal(std::uint64_t* lane, const LaneGeometry& g, const SignalConfig& c, int plane,
                int steps, const int* fixed, int nfixed) {
  WithCellLogic(c, [&](auto tag) {
    using L = typename decltype(tag)::type;
    std::uint64_t *sig = lane + g.Plane(plane), *out = lane + g.Plane(1 - plane);
    auto run = [&](auto bytes, auto slice) {
      for (int i = 0; i < steps; ++i) {
        LaneStepT<L, decltype(bytes)::value, decltype(slice)::value>(g, c, lane, sig, out, fixed,
                                                                     nfixed);
        std::swap(sig, out);
      }
    };
    using Generic = std::integral_constant<int, 0>;
#if defined(__AVX512F__)
    // A CBM module's slice, 24 x 24.
    if (g.x % 8 == 0 && g.x * g.y == 576)
      return run(std::true_type{}, std::integral_constant<int, 576>{});
#endif
    if (g.x % 8 == 0) {
      run(std::true_type{}, Generic{});
    } else {
      run(std::false_type{}, Generic{});
    }
  });
}

}  // namespace
}  // namespace codi::packed::CODI_KERNEL_NS

#endif  // CODI_SIM_PACKED_SIGNAL_H_
