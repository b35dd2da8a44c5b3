// packed_kernel.h: the CoDi-1Bit growth and signaling steps on bit planes (spec 5-7), written
// once with the compiler's vector extension and compiled once per instruction set by
// packed_kernel_<isa>.cc, each of which defines CODI_KERNEL_NS and CODI_KERNEL_ISA first. Only
// bitwise logic is used, so every instruction set gives the same bits.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include "sim/packed_layout.h"

#if !defined(CODI_KERNEL_NS) || !defined(CODI_KERNEL_ISA)
#error "define CODI_KERNEL_NS and CODI_KERNEL_ISA before including packed_kernel.h"
#endif

// The vector helpers below are inlined inside this file and never cross an ABI boundary, so
// GCC's note that vector arguments pass differently per instruction set does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace codi::packed::CODI_KERNEL_NS {
namespace {

// K 64-bit words as one vector value.
template <int K>
struct VecOf {
  typedef std::uint64_t type __attribute__((vector_size(8 * K), may_alias));
};

template <int K>
bool Any(typename VecOf<K>::type v) {
  std::uint64_t r = 0;
  for (int i = 0; i < K; ++i) r |= v[i];
  return r != 0;
}

// Three-input bitwise functions. With AVX-512 each is one vpternlog instruction (the immediate
// is the function's truth table, bit 4a+2b+c); elsewhere the plain formula.
template <int Imm, class V>
inline bool TernOp(V a, V b, V c, V* out) {
#if defined(__AVX512F__)
  if constexpr (sizeof(V) == 64) {
    *out = reinterpret_cast<V>(_mm512_ternarylogic_epi64(reinterpret_cast<__m512i>(a),
                                                         reinterpret_cast<__m512i>(b),
                                                         reinterpret_cast<__m512i>(c), Imm));
    return true;
  }
#endif
#if defined(__AVX512VL__)
  if constexpr (sizeof(V) == 32) {
    *out = reinterpret_cast<V>(_mm256_ternarylogic_epi64(reinterpret_cast<__m256i>(a),
                                                         reinterpret_cast<__m256i>(b),
                                                         reinterpret_cast<__m256i>(c), Imm));
    return true;
  }
  if constexpr (sizeof(V) == 16) {
    *out = reinterpret_cast<V>(_mm_ternarylogic_epi64(reinterpret_cast<__m128i>(a),
                                                      reinterpret_cast<__m128i>(b),
                                                      reinterpret_cast<__m128i>(c), Imm));
    return true;
  }
#endif
  (void)a, (void)b, (void)c, (void)out;
  return false;
}

// a ^ b ^ c: the sum of a full adder.
template <class V>
inline V Xor3(V a, V b, V c) {
  V r;
  return TernOp<0x96>(a, b, c, &r) ? r : a ^ b ^ c;
}
// ~(a ^ b ^ c)
template <class V>
inline V Xnor3(V a, V b, V c) {
  V r;
  return TernOp<0x69>(a, b, c, &r) ? r : ~(a ^ b ^ c);
}
// The majority of a, b, c: the carry of a full adder.
template <class V>
inline V Maj3(V a, V b, V c) {
  V r;
  return TernOp<0xE8>(a, b, c, &r) ? r : (a & b) | (c & (a ^ b));
}
// The majority of a, ~b, c: the carry of a full adder that subtracts b. Also one bit of an
// unsigned compare: "a > b, or a == b and c".
template <class V>
inline V MajNot(V a, V b, V c) {
  V r;
  return TernOp<0xB2>(a, b, c, &r) ? r : (a & ~b) | (c & ~(a ^ b));
}
// s ? a : b, lane by lane.
template <class V>
inline V Mux(V s, V a, V b) {
  V r;
  return TernOp<0xCA>(s, a, b, &r) ? r : (s & a) | (~s & b);
}
// a & ~b & c
template <class V>
inline V AndNotAnd(V a, V b, V c) {
  V r;
  return TernOp<0x20>(a, b, c, &r) ? r : a & ~b & c;
}
// a & (b | c)
template <class V>
inline V AndOr(V a, V b, V c) {
  V r;
  return TernOp<0xE0>(a, b, c, &r) ? r : a & (b | c);
}
// a | b | c
template <class V>
inline V Or3(V a, V b, V c) {
  V r;
  return TernOp<0xFE>(a, b, c, &r) ? r : a | b | c;
}
// a | ~b, ~(a ^ b)
template <class V>
inline V OrNot(V a, V b) {
  V r;
  return TernOp<0xF3>(a, b, b, &r) ? r : a | ~b;
}
template <class V>
inline V Xnor(V a, V b) {
  V r;
  return TernOp<0xC3>(a, b, b, &r) ? r : ~(a ^ b);
}

// a | (b & c), a & b & c, a & (b ^ c), a & (~b | c)
template <class V>
inline V OrAnd(V a, V b, V c) {
  V r;
  return TernOp<0xF8>(a, b, c, &r) ? r : a | (b & c);
}
template <class V>
inline V And3(V a, V b, V c) {
  V r;
  return TernOp<0x80>(a, b, c, &r) ? r : a & b & c;
}
template <class V>
inline V AndXor(V a, V b, V c) {
  V r;
  return TernOp<0x60>(a, b, c, &r) ? r : a & (b ^ c);
}
template <class V>
inline V AndOrNot(V a, V b, V c) {
  V r;
  return TernOp<0xB0>(a, b, c, &r) ? r : a & (~b | c);
}

// ~a & ~b & c, ~(a | b | c), (a ^ b) & ~c
template <class V>
inline V NorAnd(V a, V b, V c) {
  V r;
  return TernOp<0x02>(a, b, c, &r) ? r : ~a & ~b & c;
}
template <class V>
inline V Nor3(V a, V b, V c) {
  V r;
  return TernOp<0x01>(a, b, c, &r) ? r : ~(a | b | c);
}
template <class V>
inline V XorAndNot(V a, V b, V c) {
  V r;
  return TernOp<0x14>(a, b, c, &r) ? r : (a ^ b) & ~c;
}

// The majority of a, ~b, ~c.
template <class V>
inline V MajNot2(V a, V b, V c) {
  V r;
  return TernOp<0x71>(a, b, c, &r) ? r : ~Maj3(~a, b, c);
}
// The sum and carry of a + b + c. The carry is the majority of a, b and the sum's complement
// (when a and b differ it is c, which is then ~sum), computed after the sum so that c, then a,
// can be overwritten.
template <class V>
inline void FullAdd(V a, V b, V c, V* sum, V* carry) {
  *sum = Xor3(c, a, b);
  *carry = MajNot(a, *sum, b);
}

// Whether TernOp is one instruction for vectors V.
template <class V>
constexpr bool HasTernOp() {
#if defined(__AVX512VL__)
  if (sizeof(V) == 16 || sizeof(V) == 32) return true;
#endif
#if defined(__AVX512F__)
  if (sizeof(V) == 64) return true;
#endif
  return false;
}

// The mux logic's five-bit sum y from its low three bits and, for the top two, the last
// adder's carry c and the counter's sign bit a3: y4 y3 = c + ~a3.
template <class V>
inline void SumOf(V y0, V y1, V y2, V c, V a3, V y[5]) {
  y[0] = y0;
  y[1] = y1;
  y[2] = y2;
  y[3] = Xnor(a3, c);
  y[4] = c & ~a3;
}

// c | ~a3 | y2 and ~(c | ~a3 | y2) | (~(c ^ a3) ^ y2), for the mux logic below.
template <class V>
inline V OrNotOr(V c, V a3, V y2) {
  V r;
  return TernOp<0xFB>(c, a3, y2, &r) ? r : c | ~a3 | y2;
}
template <class V>
inline V SaturatedOrBit3(V c, V a3, V y2) {
  V r;
  return TernOp<0x6D>(c, a3, y2, &r) ? r : ~(c | ~a3 | y2) | (~(c ^ a3) ^ y2);
}

// The lanes whose gate (g2 g1 g0) equals the constant direction e.
template <class V>
inline V GateIs(int e, V g0, V g1, V g2) {
  return ((e & 1) ? g0 : ~g0) & ((e & 2) ? g1 : ~g1) & ((e & 4) ? g2 : ~g2);
}
// Neuron lanes whose axon axis is axis a: a neuron's gate is 2 * axis (g0 = 0).
template <class V>
inline V AxisIs(int a, V g1, V g2) {
  return a == 0 ? ~(g1 | g2) : (a == 1 ? g1 : g2);
}

// Spec 5, the growth signals a vector of cells sends toward its neighbour in direction e: an
// AXON sends axon growth where its gene mask has bit e, a DENDRITE dendrite growth likewise; a
// NEURON sends axon growth along its axon axis and dendrite growth in the four other directions.
// M: the cells' mask bit e.
template <class V>
inline void GrowthSent(int e, V T0, V T1, V G1, V G2, V M, V* axon_growth, V* dendrite_growth) {
  const V neuron = T0 & ~T1;
  const V on_axis = neuron & AxisIs(e >> 1, G1, G2);
  *axon_growth = (T1 & ~T0 & M) | on_axis;
  *dendrite_growth = (T1 & T0 & M) | (neuron & ~on_axis);
}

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
// with gate d, a DENDRITE with gate other than d, or a NEURON with d off its axon axis. Nb and
// Inside as for GrowVector; Put(k, v) stores record vector k. The neuron's constant inputs and
// bias as BalanceInputs.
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

// Spec 6 and 7, the signaling step for one vector of cells: AXON copies its parent, DENDRITE
// combines its inputs (XOR, or OR), NEURON adds its inputs to its counter, fires above T and
// saturates at -8. s[d]: the neighbours' signals; Rec(k): record vector k; acc: the counter,
// updated in place. Returns the next signal.
template <bool kOr, class V, class RecF>
inline V SignalVector(const V* s, RecF Rec, V* acc, V tb0, V tb1, V tb2) {
  const V e0 = s[0] & Rec(kPass + 0), e1 = s[1] & Rec(kPass + 1), e2 = s[2] & Rec(kPass + 2),
          e3 = s[3] & Rec(kPass + 3), e4 = s[4] & Rec(kPass + 4), e5 = s[5] & Rec(kPass + 5);
  const V i0 = s[0] & Rec(kInhibit + 0), i1 = s[1] & Rec(kInhibit + 1),
          i2 = s[2] & Rec(kInhibit + 2), i3 = s[3] & Rec(kInhibit + 3),
          i4 = s[4] & Rec(kInhibit + 4), i5 = s[5] & Rec(kInhibit + 5);
  const V neuron = Rec(kNeuron);
  // pe, pn: counts of excitatory and inhibitory inputs (at most four of each).
  V sa = Xor3(e0, e1, e2), ca = Maj3(e0, e1, e2);
  V sb = Xor3(e3, e4, e5), cb = Maj3(e3, e4, e5);
  V h = sa & sb;
  const V pe0 = sa ^ sb, pe1 = Xor3(ca, cb, h), pe2 = Maj3(ca, cb, h);
  // AXON (one input) and DENDRITE lanes; neuron lanes are masked out below. The XOR of all six
  // inputs is pe0; their OR is "the count is not zero".
  const V comb = kOr ? Or3(pe0, pe1, pe2) : pe0;
  sa = Xor3(i0, i1, i2);
  ca = Maj3(i0, i1, i2);
  sb = Xor3(i3, i4, i5);
  cb = Maj3(i3, i4, i5);
  h = sa & sb;
  const V pn0 = sa ^ sb, pn1 = Xor3(ca, cb, h), pn2 = Maj3(ca, cb, h);
  // u = acc + pe (five bits), then s = u - pn = u + ~pn + 1.
  const V a0 = acc[0], a1 = acc[1], a2 = acc[2], a3 = acc[3];
  const V u0 = a0 ^ pe0;
  V cr = a0 & pe0;
  const V u1 = Xor3(a1, pe1, cr);
  cr = Maj3(a1, pe1, cr);
  const V u2 = Xor3(a2, pe2, cr);
  cr = Maj3(a2, pe2, cr);
  const V u3 = a3 ^ cr;
  cr = a3 & cr;
  const V u4 = a3 ^ cr;
  const V q0 = u0 ^ pn0;
  cr = OrNot(u0, pn0);
  const V q1 = Xnor3(u1, pn1, cr);
  cr = MajNot(u1, pn1, cr);
  const V q2 = Xnor3(u2, pn2, cr);
  cr = MajNot(u2, pn2, cr);
  const V q3 = Xnor(u3, cr);
  cr = u3 | cr;
  const V q4 = Xnor(u4, cr);
  // s > T for s >= 0: the low four bits exceed T (T < 8).
  V gt = q0 & ~tb0;
  gt = MajNot(q1, tb1, gt);
  gt = MajNot(q2, tb2, gt);
  gt = q3 | gt;
  const V fire = ~q4 & gt;
  const V sat = q4 & ~q3;  // s < -8
  const V keep = neuron & ~fire;
  acc[0] = AndNotAnd(keep, sat, q0);
  acc[1] = AndNotAnd(keep, sat, q1);
  acc[2] = AndNotAnd(keep, sat, q2);
  acc[3] = AndOr(keep, sat, q3);
  return Mux(neuron, fire, comb);
}

// The threshold of the tree and mux logics below, whose five-bit sum y is the counter's new
// value s plus kBase: Fires(y) gives the lanes with s > T, that is y >= T + kBase + 1.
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

// The same signaling step as SignalVector with fewer operations (49 at T = 2 against 59): one
// carry-save tree adds the counter and all twelve input bits at once, and the compares and the
// new counter come from its sum. With a_d the excitatory (or plain) input from d and m_d the
// inhibitory one, y = (acc + 8) + sum a_d + sum ~m_d = s + 14, s = acc + pe - pn: the counter's
// sign bit enters inverted (acc + 8 is acc's four bits with bit 3 flipped) and each inhibitory
// input as ~m_d = 1 - m_d. y stays below 32 (at most 15 + 6 + 6). A full adder of inverted
// inputs gives the inverted sum and carry, so the sums of the ~m_d are kept as complements (t
// and e below) and the inversions folded into the operations that read them. Each carry comes
// from two of the adder's inputs and its sum (FullAdd), so that vpternlog, which overwrites its
// first operand, mostly finds that operand dead and needs no register copy.
template <bool kOr, class V, class RecF, class ThrF>
inline V SignalVectorTree(const V* s, RecF Rec, V* acc, const ThrF& thr) {
  V a[6], m[6];
#pragma GCC unroll 6
  for (int d = 0; d < 6; ++d) {
    a[d] = s[d] & Rec(kPass + d);
    m[d] = s[d] & Rec(kInhibit + d);
  }
  // Weight 1: a0..a5, ~m0..~m5, acc0.
  V s1, c1, s2, c2, t3, e3, t4, e4, s5, c5;
  FullAdd(a[0], a[1], a[2], &s1, &c1);
  FullAdd(a[3], a[4], a[5], &s2, &c2);
  FullAdd(m[0], m[1], m[2], &t3, &e3);  // the complements of the ~m's sum and carry
  FullAdd(m[3], m[4], m[5], &t4, &e4);
  // AXON and DENDRITE lanes: the XOR of the inputs, or their OR.
  const V comb = kOr ? Or3(s1, c1, s2 | c2) : s1 ^ s2;
  FullAdd(s1, s2, acc[0], &s5, &c5);
  V y[5];
  y[0] = Xor3(s5, t3, t4);          // s5 + ~t3 + ~t4: the sum
  const V e6 = Maj3(t3, t4, y[0]);  // and the complement of the carry
  // Weight 2: c1, c2, c5, ~e3, ~e4, ~e6, acc1.
  V s7, c7, t8, e8;
  FullAdd(c1, c2, c5, &s7, &c7);
  FullAdd(e3, e4, e6, &t8, &e8);  // complements again
  y[1] = Xnor3(acc[1], s7, t8);   // acc1 + s7 + ~t8
  const V c9 = MajNot2(s7, t8, y[1]);
  // Weight 4: c7, ~e8, c9, acc2.
  const V s10 = Xnor3(c9, c7, e8);
  const V c10 = MajNot2(c7, e8, s10);
  y[2] = s10 ^ acc[2];
  const V c11 = s10 & acc[2];
  // Weight 8: c10, c11, ~acc3; the carry is weight 16.
  y[3] = Xnor3(acc[3], c10, c11);
  y[4] = MajNot(c10, y[3], c11);
  // A neuron fires when s > T; it saturates at -8 when s < -8, that is y < 6; else its new
  // counter is s = y - 14 = y + 2 (mod 16).
  const V neuron = Rec(kNeuron);
  const V fire = thr.Fires(y);
  const V keep = neuron & ~fire;
  const V c21 = y[2] & y[1];
  const V at_least_6 = Or3(y[4], y[3], c21);
  const V kept = keep & at_least_6;
  acc[3] = AndOrNot(keep, at_least_6, y[3] ^ c21);
  acc[0] = kept & y[0];
  acc[1] = kept & ~y[1];
  acc[2] = AndXor(kept, y[2], y[1]);
  return Mux(neuron, fire, comb);
}

// The same signaling step with fewer operations again (28 at every T with XOR dendrites, 29
// with OR, against the tree's 49 and 50 at T = 2): each input is one multiplexer, b_d = s_d ? kPass
// + d : kInhibit + d, that is s_d for an excitatory (or plain) input, 1 - s_d for an inhibitory one
// and 1 for a constant one, so that with the record's bias (BalanceInputs) y = (acc + 8) + sum b_d
// + 2 bias = s + 12, s = acc + pe - pn, from one carry-save tree of six full adders; the counter's
// sign bit enters inverted (acc + 8) and, with the last carry, stands for y's top two bits. y stays
// in 0..23 (s in -12..11 while the counter is at most 7). Every cell that is not a NEURON keeps its
// counter at zero (each logic writes zero there), so its y gives its XOR or OR at once.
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

// The threshold's bits as all-ones or all-zero vectors.
template <class V>
void ThresholdBits(int threshold, V tb[3]) {
  const V zero = V{} ^ V {};
  for (int k = 0; k < 3; ++k) tb[k] = ((threshold >> k) & 1) ? ~zero : zero;
}

// The offsets of the tree's and the mux's sums: y = s + kTreeBase, s + kMuxBase.
inline constexpr int kTreeBase = 14;
inline constexpr int kMuxBase = 12;

// A kernel's signaling logic for vectors V: the adders (SignalVector), the tree
// (SignalVectorTree) or the mux (SignalVectorMux), the last two with a threshold Thr; built
// from the threshold once per call.
template <bool kOr, class V>
struct Adders {
  V tb[3];
  explicit Adders(int threshold) { ThresholdBits(threshold, tb); }
  template <class RecF>
  V operator()(const V* s, RecF rec, V* acc) const {
    return SignalVector<kOr>(s, rec, acc, tb[0], tb[1], tb[2]);
  }
};
template <bool kOr, class V, class Thr>
struct MuxTree {
  Thr thr;
  explicit MuxTree(int threshold) : thr(threshold) {}
  template <class RecF>
  V operator()(const V* s, RecF rec, V* acc) const {
    return SignalVectorMux<kOr>(s, rec, acc, thr);
  }
};
template <bool kOr, class V, class Thr>
struct Tree {
  Thr thr;
  explicit Tree(int threshold) : thr(threshold) {}
  template <class RecF>
  V operator()(const V* s, RecF rec, V* acc) const {
    return SignalVectorTree<kOr>(s, rec, acc, thr);
  }
};

template <class L>
struct LogicTag {
  using type = L;
};
// Calls f(LogicTag<L>{}) with the signaling logic L of c on vectors V, the mux's and the tree's
// thresholds MuxThr and TreeThr.
template <class V, class MuxThr, class TreeThr, class F>
void WithLogic(const SignalConfig& c, F f) {
  switch (c.logic) {
    case SignalLogic::kMux:
      return c.dendrite_or ? f(LogicTag<MuxTree<true, V, MuxThr>>{})
                           : f(LogicTag<MuxTree<false, V, MuxThr>>{});
    case SignalLogic::kTree:
      return c.dendrite_or ? f(LogicTag<Tree<true, V, TreeThr>>{})
                           : f(LogicTag<Tree<false, V, TreeThr>>{});
    case SignalLogic::kAdders:
      break;
  }
  return c.dendrite_or ? f(LogicTag<Adders<true, V>>{}) : f(LogicTag<Adders<false, V>>{});
}

// The planes layout (packed_layout.h, Block with K-word vectors on the padded grid).

template <int K>
void GrowRows(Block& b, const Geometry& g, int row0, int row1, bool* changed) {
  using V = typename VecOf<K>::type;
  auto P = [&b](int k) { return reinterpret_cast<V*>(b.plane[k]); };
  V *t0 = P(kT0), *t1 = P(kT1), *g0 = P(kG0), *g1 = P(kG1), *g2 = P(kG2);
  V *n0 = P(kNextT0), *n1 = P(kNextT1), *ng0 = P(kNextG0), *ng1 = P(kNextG1), *ng2 = P(kNextG2);
  V grew = V{} ^ V {};
  for (int row = row0; row < row1; ++row) {
    int p = g.Padded(0, row % g.y, row / g.y);
    for (int cx = 0; cx < g.x; ++cx, ++p) {
      // The padding cells are BLANK: nothing comes from outside.
      auto received = [&](int d, V* a, V* dd) {
        const int n = p + g.offset[d];
        GrowthSent(d ^ 1, t0[n], t1[n], g1[n], g2[n], P(kM0 + (d ^ 1))[n], a, dd);
      };
      grew |= GrowVector(t0[p], t1[p], g0[p], g1[p], g2[p], received, &n0[p], &n1[p], &ng0[p],
                         &ng1[p], &ng2[p]);
    }
  }
  *changed = Any<K>(grew);
}

template <int K>
void BuildRows(Block& b, const Geometry& g, int row0, int row1) {
  using V = typename VecOf<K>::type;
  auto P = [&b](int k) { return reinterpret_cast<V*>(b.plane[k]); };
  V* rec = reinterpret_cast<V*>(b.record);
  const V ones = ~(V{} ^ V{});
  for (int row = row0; row < row1; ++row) {
    int p = g.Padded(0, row % g.y, row / g.y);
    for (int cx = 0; cx < g.x; ++cx, ++p) {
      V* st = rec + static_cast<std::ptrdiff_t>(p) * kRecord;
      const V m[6] = {P(kM0)[p], P(kM1)[p], P(kM2)[p], P(kM3)[p], P(kM4)[p], P(kM5)[p]};
      auto nb = [&](int d, int k) { return P(k)[p + g.offset[d]]; };
      auto inside = [&](int) { return ones; };
      auto put = [&](int k, V v) { st[k] = v; };
      BuildVector(P(kT0)[p], P(kT1)[p], P(kG0)[p], P(kG1)[p], P(kG2)[p], m, nb, inside, put);
    }
  }
}

// After a signaling step: injected neurons fire and reset, whatever their inputs, then clamped
// neurons are silent and reset (clamp wins). Only the cells for which mine(p) holds (the ones
// this call stepped) are touched; neuron(p) gives cell p's NEURON lanes, acc(p, k) its counter
// bit k.
template <class V, class MineF, class NeuronF, class AccF>
void FixInjectClamp(const Block& b, MineF mine, V* out, NeuronF neuron, AccF acc) {
  const V* inj = reinterpret_cast<const V*>(b.plane[kInj]);
  const V* clamp = reinterpret_cast<const V*>(b.plane[kClamp]);
  for (int p : b.injected) {
    if (!mine(p)) continue;
    const V fire = inj[p] & neuron(p);
    out[p] |= fire;
    for (int k = 0; k < 4; ++k) acc(p, k) &= ~fire;
  }
  for (int p : b.clamped) {
    if (!mine(p)) continue;
    const V off = clamp[p] & neuron(p);
    out[p] &= ~off;
    for (int k = 0; k < 4; ++k) acc(p, k) &= ~off;
  }
}

// Spec 6 and 7, the signaling step of rows [row0, row1) on the planes layout, then the inject
// and clamp bits: an injected NEURON fires; a clamped NEURON ends with sig 0 and acc 0,
// injected or not. kInj holds the inject bits of every step of this call, kClamp the clamp
// bits.
template <int K, class Logic>
void SignalRowsT(Block& b, const Geometry& g, const SignalConfig& c, int row0, int row1,
                 const std::uint64_t* sig_words, std::uint64_t* out_words) {
  using V = typename VecOf<K>::type;
  const Logic logic(c.threshold);
  V* rec = reinterpret_cast<V*>(b.record);
  const V* sig = reinterpret_cast<const V*>(sig_words);
  V* out = reinterpret_cast<V*>(out_words);
  for (int row = row0; row < row1; ++row) {
    int p = g.Padded(0, row % g.y, row / g.y);
    for (int cx = 0; cx < g.x; ++cx, ++p) {
      V* st = rec + static_cast<std::ptrdiff_t>(p) * kRecord;
      V s[6];
      for (int d = 0; d < 6; ++d) s[d] = sig[p + g.offset[d]];
      auto r = [st](int k) { return st[k]; };
      out[p] = logic(s, r, st + kAcc);
    }
  }
  auto in_rows = [&](int p) {
    const int row = (p / g.pxy - 1) * g.y + (p % g.pxy) / g.px - 1;
    return row >= row0 && row < row1;
  };
  auto state = [&](int p) { return rec + static_cast<std::ptrdiff_t>(p) * kRecord; };
  FixInjectClamp<V>(
      b, in_rows, out, [&](int p) { return state(p)[kNeuron]; },
      [&](int p, int k) -> V& { return state(p)[kAcc + k]; });
}
template <int K>
void SignalRows(Block& b, const Geometry& g, const SignalConfig& c, int row0, int row1,
                const std::uint64_t* sig, std::uint64_t* out) {
  using V = typename VecOf<K>::type;
  WithLogic<V, VecThreshold<V, kMuxBase>, VecThreshold<V, kTreeBase>>(c, [&](auto tag) {
    SignalRowsT<K, typename decltype(tag)::type>(b, g, c, row0, row1, sig, out);
  });
}

// steps signaling steps of the whole block, swapping the signal planes after each.
template <int K>
void SignalBlock(Block& b, const Geometry& g, const SignalConfig& c, int steps) {
  for (int step = 0; step < steps; ++step) {
    SignalRows<K>(b, g, c, 0, g.y * g.z, b.plane[kSig], b.plane[kSigNext]);
    std::swap(b.plane[kSig], b.plane[kSigNext]);
  }
}

// The cells layout (packed_layout.h, CellGeometry): 64-lane blocks, one word per cell, eight
// neighbouring cells per vector. A plane's cells and record vectors are 64-byte aligned; the
// neighbours' words are unaligned loads at fixed offsets. The record vectors of each group of
// eight cells lie together (record vector k of vector v at words (v * kRecord + k) * 8), so
// that one pointer reaches them all.
using V8 = VecOf<8>::type;
typedef std::uint64_t U8 __attribute__((vector_size(64), aligned(8), may_alias));

inline V8 LoadU(const std::uint64_t* p) {
  return reinterpret_cast<V8>(*reinterpret_cast<const U8*>(p));
}
inline V8& At(std::uint64_t* p) { return *reinterpret_cast<V8*>(p); }
inline V8 LoadA(const std::uint64_t* p) { return *reinterpret_cast<const V8*>(p); }

// The planes of a block lie `stride` words apart from plane 0 (packed_engine.cc allocates them
// so), so that one pointer reaches every plane of a vector of cells; the signal planes, whose
// pointers the steps swap, are passed to the signaling kernels. (A variant with the geometry
// compiled in for 5x5x5 and 24x24x24, all displacements constant, measured the same speed:
// bench/README.md.)

#if defined(__AVX512F__)
// Words k..k + 7 of the 16 in (lo, hi), lo's first: one valignq, written as the instruction
// (see CellSignalT).
template <int k>
inline V8 AlignQ(V8 lo, V8 hi) {
  V8 r;
  asm("valignq %3, %1, %2, %0" : "=v"(r) : "v"(lo), "v"(hi), "i"(k));
  return r;
}
#endif

// Growth on the cells layout, in one of two forms (GrowthForm). A cell on the grid's edge
// finds zero for the neighbour it lacks in both: the cell it reads there (at the other end of a
// row or slice, or the halo) never counts.
//
// kSent: GrowthSentVector writes the growth signals each cell sends toward each direction
// (planes kSentAxon + e, kSentDendrite + e), zero toward the outside of the grid, and
// GrowVectorInPlace reads them at the neighbours. What a cell sends depends on its own type,
// gate and mask only, and only a cell that grows changes them, so the sent planes are written for
// the whole block once after loading and then, after each step, again for the vectors that grew
// (GrowthResendVector): twelve stores for each.
//
// kSources: what a cell receives from its neighbour n in direction d is split into a part fixed
// during growth, which GrowthSourcesVector writes once after loading at the receiving cell, and
// what n is (planes kSendsAxon, AXON or NEURON, and kSendsDendrite, DENDRITE or NEURON, read
// there). The fixed part is one vector per direction: the lanes in which n sends growth toward
// the cell once it is an AXON or a DENDRITE (its mask bit d ^ 1) or as a NEURON (whether d is on
// its axon axis), zero where the cell has no neighbour in direction d. An AXON or NEURON n then
// sends axon growth where that bit is set, and a DENDRITE n dendrite growth where it is set, a
// NEURON n where it is not: for the cells with no neighbour in direction d, which read a NEURON
// of the grid across a row or a slice, the dendrite growth is masked (AVX-512: by a lane mask of
// the eight cells, CellGeometry::inside_bits). The fixed part lies in the memory of the sent
// planes, the six vectors of a group of eight cells together (GrowFrame::From). A vector that
// grew is written again in two planes (GrowthSeenVector), not twelve; every step reads six
// vectors and two planes where kSent reads twelve planes. On a Zen 5 (bench/README.md), against
// kSent: a whole growth phase 1.19-2.15x from 6x6x6 to 24x24x24 (64 and 512 lanes, one thread);
// a step that grows nothing 0.89-1.22x with 512 lanes, 0.73-0.95x on one 64-lane block from
// 6x6x6 to 20x20x20 (whose data stays in the first two cache levels) and 1.24x at 24x24x24.
// AVX2: a phase 1.10-1.27x, a step 0.98-1.02x; the generic kernels 1.06-1.13x and 0.79-0.83x.
// So the engine uses it unless told otherwise.
//
// In both, GrowVectorInPlace updates the type and gate planes in place, and what the
// neighbours read of a vector that grew is written again once every vector that reads it has
// grown, so that each step reads the types of the step before. A whole phase of the kSources
// form (CellGrowPhaseT) instead leaves the type and gate planes until its end and keeps the
// new gates in the fixed part of the lanes that grew.
//
// GrowFrame holds the displacements both read, taken from the geometry once per call so that
// they stay in registers across the loop.
struct GrowFrame {
  std::uint64_t* q0;  // the first cell of plane 0
  std::ptrdiff_t stride;
  std::ptrdiff_t offset[6];
  const std::uint64_t* inside;
  std::ptrdiff_t span;
  std::uint64_t* from;  // kSources: the fixed part, in the memory of the kSent planes
  const std::uint8_t* inside_bits;
  int partial;  // the vector that holds cells past the grid's end, if any (else the vectors)
  GrowFrame(Block& b, const CellGeometry& g)
      : q0(b.plane[0] + g.halo),
        stride(g.stride),
        inside(g.inside.data()),
        span(g.span()),
        from(b.plane[kSentAxon]),
        inside_bits(g.inside_bits.data()),
        partial(g.cells % 8 != 0 ? g.vectors - 1 : g.vectors) {
    for (int d = 0; d < 6; ++d) offset[d] = g.offset[d];
  }
  // kSources: vector d of vector v's fixed part, what its cells can receive from direction d
  // (only a BLANK cell reads it; after a whole phase, CellGrowPhaseT, vectors 0..2 hold the gate
  // of a lane that grew in it).
  V8& From(int v, int d) const { return At(from + (static_cast<std::ptrdiff_t>(v) * 6 + d) * 8); }
  // Which of cells 8 v.. 8 v + 7 have a neighbour in direction d, bit i for cell 8 v + i: an
  // AVX-512 lane mask.
  std::uint8_t Inside(int v, int d) const {
    return inside_bits[8 * static_cast<std::ptrdiff_t>(v) + d];
  }
};

inline __attribute__((always_inline)) void GrowthSentVector(const GrowFrame& f, int v) {
  const std::ptrdiff_t c = 8 * static_cast<std::ptrdiff_t>(v);
  std::uint64_t* q = f.q0 + c;
  auto pl = [&](int k) -> V8& { return At(q + k * f.stride); };
  const V8 T0 = pl(kT0), T1 = pl(kT1), G1 = pl(kG1), G2 = pl(kG2);
#pragma GCC unroll 6
  for (int e = 0; e < 6; ++e) {
    V8 a, dd;
    GrowthSent(e, T0, T1, G1, G2, pl(kM0 + e), &a, &dd);
    const V8 in = LoadU(f.inside + e * f.span + c);
    pl(kSentAxon + e) = a & in;
    pl(kSentDendrite + e) = dd & in;
  }
}

// GrowthSentVector again for a vector after a growth step, from what it sent before: a lane
// that grew was BLANK (which sends nothing) and is now AXON or DENDRITE (which sends along its
// mask), and nothing else changes, so the new axon and dendrite growth toward e are the old ones
// with the AXON and DENDRITE lanes' mask bit e added. The cells layout's mask planes hold only
// the directions in which a cell has a neighbour (LoadBlocks), so no inside mask is needed.
inline __attribute__((always_inline)) void GrowthResendVector(const GrowFrame& f, int v) {
  std::uint64_t* q = f.q0 + 8 * static_cast<std::ptrdiff_t>(v);
  auto pl = [&](int k) -> V8& { return At(q + k * f.stride); };
  const V8 T0 = pl(kT0), T1 = pl(kT1);
  const V8 axon = T1 & ~T0, dendrite = T1 & T0;
#pragma GCC unroll 6
  for (int e = 0; e < 6; ++e) {
    const V8 m = pl(kM0 + e);
    pl(kSentAxon + e) = OrAnd(pl(kSentAxon + e), axon, m);
    pl(kSentDendrite + e) = OrAnd(pl(kSentDendrite + e), dendrite, m);
  }
}

// What the neighbours read of vector v in the kSources form, from its cells' type.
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
// on its axon axis), from its own planes into the half of the sent planes' memory that the fixed
// part leaves free (plane kSentDendrite + e); then the fixed part of each cell from those planes
// at its neighbours. GrowthSourcesVector loads five planes at each of six neighbours, at 5x5x5
// each load across two cache lines; this loads ten aligned vectors and six at the neighbours.
// On a Zen 5, 5x5x5 x 512 lanes: 1.5x as fast, a whole growth phase 1.03x (bench/README.md).
inline void GrowthSourcesBlock(const GrowFrame& f, int vectors) {
  for (int v = 0; v < vectors; ++v) {
    std::uint64_t* q = f.q0 + 8 * static_cast<std::ptrdiff_t>(v);
    auto pl = [&](int k) -> V8& { return At(q + k * f.stride); };
    const V8 T0 = pl(kT0), T1 = pl(kT1), G1 = pl(kG1), G2 = pl(kG2);
    const V8 neuron = T0 & ~T1;
#pragma GCC unroll 6
    for (int e = 0; e < 6; ++e)
      pl(kSentDendrite + e) = Mux(neuron, AxisIs(e >> 1, G1, G2), pl(kM0 + e));
  }
  for (int v = 0; v < vectors; ++v) {
    const std::ptrdiff_t c = 8 * static_cast<std::ptrdiff_t>(v);
    std::uint64_t* q = f.q0 + c;
#pragma GCC unroll 6
    for (int d = 0; d < 6; ++d) {
      const V8 sends = LoadU(q + (kSentDendrite + (d ^ 1)) * f.stride + f.offset[d]);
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

inline bool AnyLane(V8 v) {
#if defined(__AVX512F__)
  const __m512i x = reinterpret_cast<__m512i>(v);
  return _mm512_test_epi64_mask(x, x) != 0;
#else
  return Any<8>(v);
#endif
}

// kSources: the axon and dendrite growth (*a, *dd) that vector v's cells receive from direction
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

// GrowVector for one vector of eight cells, in place, from what its neighbours send (kSent) or
// are (kSources). Returns whether any lane grew; the type and gate planes are written only then,
// since a vector in which nothing grew keeps them. (Stored every time, the five stores cost a
// sixth of a step of a grown machine at 5x5x5 and more than a quarter at 24x24x24, where they
// also make every line dirty; bench/README.md.) What the neighbours in directions 0..kGiven - 1
// send or are may be given instead (axon and dendrite of each, x[2 d] and x[2 d + 1]: lane
// shifts of aligned vectors, CellGrowBlockT), the others loaded. kSources masks the dendrite
// growth from +-x and +-y, and from +-z too where the vector holds cells past the grid's end
// (kPastEnd: the last vector of a grid whose cells are not whole vectors), whose -z neighbour
// is a cell of the grid; elsewhere a cell with no neighbour in +-z reads the halo or a cell past
// the grid's end, both zero (a cell past the end never grows: its vector is masked in every
// direction).
template <GrowthForm kForm, int kGiven = 0, bool kPastEnd = true>
inline __attribute__((always_inline)) bool GrowVectorInPlace(const GrowFrame& f, int v,
                                                             const V8* x = nullptr) {
  std::uint64_t* q = f.q0 + 8 * static_cast<std::ptrdiff_t>(v);
  auto pl = [&](int k) -> V8& { return At(q + k * f.stride); };
  auto received = [&](int d, V8* a, V8* dd) {
    if constexpr (kForm == GrowthForm::kSent) {
      *a = d < kGiven ? x[2 * d] : LoadU(q + (kSentAxon + (d ^ 1)) * f.stride + f.offset[d]);
      *dd =
          d < kGiven ? x[2 * d + 1] : LoadU(q + (kSentDendrite + (d ^ 1)) * f.stride + f.offset[d]);
    } else {
      SourcesReceived<kPastEnd>(f, v, d, q, x, kGiven, a, dd);
    }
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
// the grid's end (kSources; kSent masks nothing).
template <GrowthForm kForm, int kGiven = 0>
inline __attribute__((always_inline)) bool GrowVectorAt(const GrowFrame& f, int v,
                                                        const V8* x = nullptr) {
  if constexpr (kForm == GrowthForm::kSources) {
    if (v < f.partial) return GrowVectorInPlace<kForm, kGiven, false>(f, v, x);
  }
  return GrowVectorInPlace<kForm, kGiven>(f, v, x);
}

// The growth data of vector v in form kForm, derived from its loaded cells (First) or written
// again after a lane in it grew (Again).
template <GrowthForm kForm>
inline __attribute__((always_inline)) void GrowthFirstVector(const GrowFrame& f, int v) {
  if constexpr (kForm == GrowthForm::kSent) {
    GrowthSentVector(f, v);
  } else {
    GrowthSourcesVector(f, v);
  }
}
template <GrowthForm kForm>
inline __attribute__((always_inline)) void GrowthAgainVector(const GrowFrame& f, int v) {
  if constexpr (kForm == GrowthForm::kSent) {
    GrowthResendVector(f, v);
  } else {
    GrowthSeenVector(f, v);
  }
}

template <GrowthForm kForm>
void CellGrowthSentT(Block& b, const CellGeometry& g, int v0, int v1) {
  const GrowFrame f(b, g);
  if constexpr (kForm == GrowthForm::kSources) {
    if (v0 == 0 && v1 == g.vectors) return GrowthSourcesBlock(f, g.vectors);
  }
  for (int v = v0; v < v1; ++v) GrowthFirstVector<kForm>(f, v);
}

void CellGrowthSent(Block& b, const CellGeometry& g, GrowthForm form, int v0, int v1) {
  if (form == GrowthForm::kSent) return CellGrowthSentT<GrowthForm::kSent>(b, g, v0, v1);
  CellGrowthSentT<GrowthForm::kSources>(b, g, v0, v1);
}

template <GrowthForm kForm>
void CellGrowthResendT(Block& b, const CellGeometry& g, int v0, int v1, const std::uint8_t* grew) {
  const GrowFrame f(b, g);
  for (int v = v0; v < v1; ++v) {
    if (grew[v]) GrowthAgainVector<kForm>(f, v);
  }
}

void CellGrowthResend(Block& b, const CellGeometry& g, GrowthForm form, int v0, int v1,
                      const std::uint8_t* grew) {
  if (form == GrowthForm::kSent) {
    return CellGrowthResendT<GrowthForm::kSent>(b, g, v0, v1, grew);
  }
  CellGrowthResendT<GrowthForm::kSources>(b, g, v0, v1, grew);
}

template <GrowthForm kForm>
void CellGrowT(Block& b, const CellGeometry& g, int v0, int v1, std::uint8_t* grew, bool* changed) {
  const GrowFrame f(b, g);
  bool any = false;
  for (int v = v0; v < v1; ++v) {
    const bool gv = GrowVectorAt<kForm>(f, v);
    grew[v] = gv ? 1 : 0;
    any |= gv;
  }
  *changed = any;
}

void CellGrow(Block& b, const CellGeometry& g, GrowthForm form, int v0, int v1, std::uint8_t* grew,
              bool* changed) {
  if (form == GrowthForm::kSent) return CellGrowT<GrowthForm::kSent>(b, g, v0, v1, grew, changed);
  CellGrowT<GrowthForm::kSources>(b, g, v0, v1, grew, changed);
}

#if defined(__AVX512F__)
// With AVX-512, what the neighbours of a block's vectors send (SentWindow, kSent) or are
// (SeenWindow, kSources) in order v = 0, 1, ...: lane shifts of aligned vectors, each loaded once
// and kept for the next vectors, instead of unaligned loads that cross cache lines. Next(v, x)
// gives vector v's, x[2 d] and x[2 d + 1] (axon, dendrite) for the directions d < kGiven, and
// moves on to v + 1. For +-x: kSent, plane 1 of each kind at the vector's own and the next (what
// the +x neighbour sends), plane 0 at the previous and its own (-x); kSources, kSendsAxon and
// kSendsDendrite at the previous, own and next. With the controller's geometry compiled in
// (kRow = 5, kSlice = 25: rows and slices across vectors) +-y and +-z too (the same vectors as +-x
// for kSources, kUp and kUp + 1 vectors away for +-z). The block's steps write a vector again
// only after every vector that reads it has grown, so what is kept is what a load would read.
template <int kRow, int kSlice>
struct SentWindow {
  static constexpr int kGiven = kRow > 0 ? 6 : 2;
  static constexpr int kUp = kSlice / 8, kShift = kSlice % 8;
  // plane[d][k]: the planes (axon, dendrite) read for direction d, the ones its neighbour sends
  // through. kept[d][k]: the lower of the two vectors direction d's shift reads.
  const std::uint64_t* plane[6][2];
  V8 kept[6][2];
  explicit SentWindow(const GrowFrame& f) {
    for (int d = 0; d < 6; ++d) {
      plane[d][0] = f.q0 + (kSentAxon + (d ^ 1)) * f.stride;
      plane[d][1] = f.q0 + (kSentDendrite + (d ^ 1)) * f.stride;
    }
    for (int k = 0; k < 2; ++k) {
      kept[0][k] = LoadA(plane[0][k]);
      kept[1][k] = LoadA(plane[1][k] - 8);
      if constexpr (kRow > 0) {
        kept[2][k] = LoadA(plane[2][k]);
        kept[3][k] = LoadA(plane[3][k] - 8);
        kept[4][k] = LoadA(plane[4][k] + 8 * kUp);
        kept[5][k] = LoadA(plane[5][k] - 8 * (kUp + 1));
      }
    }
  }
  inline __attribute__((always_inline)) void Next(int v, V8 x[12]) {
    const std::ptrdiff_t c = 8 * static_cast<std::ptrdiff_t>(v);
    for (int k = 0; k < 2; ++k) {
      const V8 next = LoadA(plane[0][k] + c + 8), own = LoadA(plane[1][k] + c);
      x[k] = AlignQ<1>(kept[0][k], next);
      x[2 + k] = AlignQ<7>(kept[1][k], own);
      kept[0][k] = next;
      kept[1][k] = own;
      if constexpr (kRow > 0) {
        const V8 y_next = LoadA(plane[2][k] + c + 8), y_own = LoadA(plane[3][k] + c);
        x[4 + k] = AlignQ<kRow>(kept[2][k], y_next);
        x[6 + k] = AlignQ<8 - kRow>(kept[3][k], y_own);
        kept[2][k] = y_next;
        kept[3][k] = y_own;
        const V8 z_up = LoadA(plane[4][k] + c + 8 * (kUp + 1));
        const V8 z_down = LoadA(plane[5][k] + c - 8 * kUp);
        x[8 + k] = AlignQ<kShift>(kept[4][k], z_up);
        x[10 + k] = AlignQ<8 - kShift>(kept[5][k], z_down);
        kept[4][k] = z_up;
        kept[5][k] = z_down;
      }
    }
  }
};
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
template <GrowthForm kForm, int kRow, int kSlice>
using GrowWindow = std::conditional_t<kForm == GrowthForm::kSent, SentWindow<kRow, kSlice>,
                                      SeenWindow<kRow, kSlice>>;
#endif

// A growth step of the whole block in one pass: what the neighbours read of vector u is written
// again as soon as the last vector that reads it has grown. The vectors that read u's cells lie
// within `lag` vectors of u on either side (lag = ceil(x * y / 8), the z displacement), so u is
// written after vector u + lag has grown and before vector u + lag + 1, the first that does not
// read u, reads anything.
template <GrowthForm kForm, int kRow = 0, int kSlice = 0>
void CellGrowBlockT(Block& b, const CellGeometry& g, std::uint8_t* grew, bool* changed) {
  const GrowFrame f(b, g);
  int reach = 0;
  for (int d = 0; d < 6; ++d) reach = std::max(reach, std::abs(g.offset[d]));
  const int lag = (reach + 7) / 8;
  bool any = false;
#if defined(__AVX512F__)
  using Window = GrowWindow<kForm, kRow, kSlice>;
  Window w(f);
#endif
  for (int v = 0; v < g.vectors; ++v) {
#if defined(__AVX512F__)
    V8 x[12];
    w.Next(v, x);
    const bool gv = GrowVectorAt<kForm, Window::kGiven>(f, v, x);
#else
    const bool gv = GrowVectorAt<kForm>(f, v);
#endif
    grew[v] = gv ? 1 : 0;
    any |= gv;
    const int u = v - lag;
    if (u >= 0 && grew[u]) GrowthAgainVector<kForm>(f, u);
  }
  for (int u = std::max(0, g.vectors - lag); u < g.vectors; ++u) {
    if (grew[u]) GrowthAgainVector<kForm>(f, u);
  }
  *changed = any;
}

void CellGrowBlock(Block& b, const CellGeometry& g, GrowthForm form, std::uint8_t* grew,
                   bool* changed) {
  if (form == GrowthForm::kSent) {
#if defined(__AVX512F__)
    if (g.x == 5 && g.y == 5) return CellGrowBlockT<GrowthForm::kSent, 5, 25>(b, g, grew, changed);
#endif
    return CellGrowBlockT<GrowthForm::kSent>(b, g, grew, changed);
  }
#if defined(__AVX512F__)
  if (g.x == 5 && g.y == 5) return CellGrowBlockT<GrowthForm::kSources, 5, 25>(b, g, grew, changed);
#endif
  CellGrowBlockT<GrowthForm::kSources>(b, g, grew, changed);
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

// kSources, a whole growth phase of a block: steps until one grows nothing or max_steps have
// run; returns whether the last grew nothing. A cell's type is read from the two planes its
// neighbours read (AXON or NEURON, DENDRITE or NEURON: BLANK where both are zero), so the type
// and gate planes are not read during the phase, only after it: a vector's step reads its six
// fixed vectors and the neighbours' two planes, 8 lines where a step of CellGrowBlockT reads 13
// (a 24x24x24 block's 1.4 MB of growth data is then 0.9 MB, within a Zen 5's second-level
// cache). What a vector that grew is now waits in a ring of lag + 1 vectors (as in
// CellGrowBlockT, lag vectors later the last vector that reads it has grown) before it is
// written to those planes; the gate of each lane that grew goes into the lane's first three
// fixed vectors, which only a BLANK cell reads (a cell grows once). After the last step the type
// and gate planes are written from them where a lane grew. On a Zen 5 (bench/README.md),
// against CellGrowBlockT step by step: a 24x24x24 phase of 512 lanes 1.16-1.32x on one thread
// and 1.11-1.33x on two, a 5x5x5 one 1.02-1.07x.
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

// The inject and clamp bits of one vector of cells after its step (as FixInjectClamp): an
// injected NEURON fires, a clamped one ends with sig 0 and acc 0. r: the vector's record; o:
// its new signals.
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
// unaligned loads that each cross a cache line (measured 1.08x at 5x5x5 on a Zen 5).
template <class Logic, int kRow = 0, int kSlice = 0>
inline __attribute__((always_inline)) void CellSignalT(Block& b, const CellGeometry& g,
                                                       const SignalConfig& cfg, int v0, int v1,
                                                       const std::uint64_t* sig,
                                                       std::uint64_t* out) {
  const Logic logic(cfg.threshold);
  // With AVX-512 the +-x neighbours come from the vector before, the cell's own and the one
  // after (aligned loads, each used three times) by a lane shift (valignq, written as the
  // instruction: GCC 12's intrinsic for it warns of an uninitialized value, and a shuffle
  // becomes a permute that overwrites one of its sources, which costs a register copy); the
  // others, and all six with narrower registers (where a shift across them costs more than the
  // unaligned load), are unaligned loads. Each of those is held in a register (the empty asm):
  // otherwise GCC loads it again for its second use (the inhibitory input of the tree).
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
  // Then the inject and clamp bits (as FixInjectClamp), a vector of eight cells at a time on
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

// CellSignalT with the controller's geometry compiled in where it applies, for the mux logic
// (the default; the previous logics keep one loop each, which halves what the kernels compile).
template <class L>
struct IsMux : std::false_type {};
template <bool kOr, class V, class Thr>
struct IsMux<MuxTree<kOr, V, Thr>> : std::true_type {};
template <class Logic>
inline __attribute__((always_inline)) void CellSignalOf(Block& b, const CellGeometry& g,
                                                        const SignalConfig& cfg, int v0, int v1,
                                                        const std::uint64_t* sig,
                                                        std::uint64_t* out) {
#if defined(__AVX512F__)
  if constexpr (IsMux<Logic>::value) {
    if (g.x == 5 && g.y == 5) return CellSignalT<Logic, 5, 25>(b, g, cfg, v0, v1, sig, out);
  }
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
// Calls f(LogicTag<L>{}) with the signaling logic L of c: the mux or the tree with the
// threshold compiled in (T = 0..7) where vpternlog makes that pay (AVX-512), else taken at run
// time (which compiles a sixteenth as much), or the adders.
template <class F>
void WithCellLogic(const SignalConfig& c, F f) {
  if constexpr (!HasTernOp<V8>()) {
    WithLogic<V8, VecThreshold<V8, kMuxBase>, VecThreshold<V8, kTreeBase>>(c, f);
  } else {
    WithThreshold<0>(c.threshold, [&](auto t) {
      constexpr int kT = decltype(t)::value;
      WithLogic<V8, ConstThreshold<kT, kMuxBase>, ConstThreshold<kT, kTreeBase>>(c, f);
    });
  }
}

void CellSignalRange(Block& b, const CellGeometry& g, const SignalConfig& c, int v0, int v1,
                     const std::uint64_t* sig, std::uint64_t* out) {
  WithCellLogic(
      c, [&](auto tag) { CellSignalOf<typename decltype(tag)::type>(b, g, c, v0, v1, sig, out); });
}

// steps signaling steps of the whole block. A block whose records fit a core's second-level
// cache (the controller's 5x5x5 block, 18 KB, fits the first) runs them one after another. A
// larger one (24x24x24: 2.0 MB) runs them in waves of up to `depth` steps each, so that the
// records of the `depth` slices in use stay in the second-level cache and each comes from
// farther once per wave instead of once per step:
//
// - Slice waves: the vectors in chunks of a slice and one vector (as far as a signal reaches in
//   a step), step j of a wave on chunk w - j while step j - 1 has reached chunk w - j + 1.
// - Tiled waves, where a slice is whole vectors (x * y a multiple of 8): each slice's vectors in
//   tiles of `width`, and each tile runs a wave of its own through the slices, step j on slice
//   w - j, over the tile's vectors moved back by j times the reach within a slice (`reach`,
//   the vectors a +-x or +-y neighbour lies in); the tiles one after another. Step j then finds
//   step j - 1's values in this tile's part of the wave or in tiles already done. The tiles are
//   a slice wide: the first holds all but the last (depth - 1) * reach vectors of a slice, the
//   second those (narrower tiles, whose records would stay in the first-level cache, measured
//   slower: bench/README.md).
//
// Two signal planes suffice in both: step j's output overwrites step j - 2's on vectors that
// step j - 1 has already read around, and that no step still to come reads.
inline constexpr long kWaveRecordBytes = 384 * 1024;  // the chunks in use of a slice wave
inline constexpr int kMaxWaveDepth = 16;

// SliceWaves and TiledWaves each keep their loop over waves: one helper for both measured 0.98x
// at 24x24x24 on two threads (how GCC lays out the tiled loop, bench/README.md).
template <class L>
void SliceWaves(Block& b, const CellGeometry& g, const SignalConfig& c, int depth, int steps) {
  const int chunk = std::min(g.vectors, (g.x * g.y + 7) / 8 + 1);
  const int chunks = (g.vectors + chunk - 1) / chunk;
  for (int done = 0; done < steps;) {
    const int k = std::min(depth, steps - done);
    std::uint64_t* plane[2] = {b.plane[kSig], b.plane[kSigNext]};
    for (int w = 0; w < chunks + k - 1; ++w) {
      for (int j = 0; j < k; ++j) {
        const int ch = w - j;
        if (ch < 0 || ch >= chunks) continue;
        CellSignalOf<L>(b, g, c, ch * chunk, std::min(g.vectors, (ch + 1) * chunk), plane[j % 2],
                        plane[(j + 1) % 2]);
      }
    }
    // The last step's output: plane[k % 2].
    if (k % 2 == 1) std::swap(b.plane[kSig], b.plane[kSigNext]);
    done += k;
  }
}

template <class L>
void TiledWaves(Block& b, const CellGeometry& g, const SignalConfig& c, int depth, int steps) {
  const int slice = g.x * g.y / 8, slices = g.z, width = slice;
  const int reach = std::max(1, (g.x + 7) / 8);
  for (int done = 0; done < steps;) {
    const int k = std::min(depth, steps - done);
    std::uint64_t* plane[2] = {b.plane[kSig], b.plane[kSigNext]};
    for (int q0 = 0; q0 - (k - 1) * reach < slice; q0 += width) {
      for (int w = 0; w < slices + k - 1; ++w) {
        for (int j = 0; j < k; ++j) {
          const int s = w - j;
          const int qa = std::max(0, q0 - j * reach), qb = std::min(slice, q0 + width - j * reach);
          if (s < 0 || s >= slices || qa >= qb) continue;
          CellSignalOf<L>(b, g, c, s * slice + qa, s * slice + qb, plane[j % 2],
                          plane[(j + 1) % 2]);
        }
      }
    }
    if (k % 2 == 1) std::swap(b.plane[kSig], b.plane[kSigNext]);
    done += k;
  }
}

void CellSignal(Block& b, const CellGeometry& g, const SignalConfig& c, int steps) {
  WithCellLogic(c, [&](auto tag) {
    using L = typename decltype(tag)::type;
    if (RecordsCached(g)) {
      // The planes swapped here and written back once: swapped in the block every step, they
      // were stored and loaded again every step (1.03x at 5x5x5 on a Zen 5).
      std::uint64_t *sig = b.plane[kSig], *out = b.plane[kSigNext];
      for (int i = 0; i < steps; ++i) {
        CellSignalOf<L>(b, g, c, 0, g.vectors, sig, out);
        std::swap(sig, out);
      }
      if (steps % 2 == 1) std::swap(b.plane[kSig], b.plane[kSigNext]);
      return;
    }
    // The vectors a step's signals reach: a slice, and one more where slices share a vector.
    const bool whole = (g.x * g.y) % 8 == 0;
    const long chunk_bytes = ((g.x * g.y + 7) / 8 + (whole ? 0 : 1)) * kRecordVectorBytes;
    const int depth = static_cast<int>(
        std::clamp(kWaveRecordBytes / chunk_bytes, 1L, static_cast<long>(kMaxWaveDepth)));
    if (whole) {
      TiledWaves<L>(b, g, c, depth, steps);
    } else {
      SliceWaves<L>(b, g, c, depth, steps);
    }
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
  asm("" : "+v"(a));  // held in a register: the tree reads it twice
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
    // The record's step as in CellSignalT (one helper for both measured 0.98x at 24x24x24 on
    // two threads: 190.3-192.5 against 194.2-195.9 G, three alternating pairs).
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

const KernelTable& Table() {
  static const KernelTable table = {
      CODI_KERNEL_ISA,
      {&GrowRows<1>, &GrowRows<2>, &GrowRows<4>, &GrowRows<8>},
      {&BuildRows<1>, &BuildRows<2>, &BuildRows<4>, &BuildRows<8>},
      {&SignalBlock<1>, &SignalBlock<2>, &SignalBlock<4>, &SignalBlock<8>},
      {&SignalRows<1>, &SignalRows<2>, &SignalRows<4>, &SignalRows<8>},
      &CellGrowthSent,
      &CellGrow,
      &CellGrowthResend,
      &CellGrowBlock,
      &CellGrowPhase,
      &CellBuild,
      &CellSignal,
      &CellSignalRange,
      &LaneSignal,
  };
  return table;
}

}  // namespace codi::packed::CODI_KERNEL_NS
