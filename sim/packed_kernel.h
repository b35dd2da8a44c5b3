// packed_kernel.h: the CoDi-1Bit growth and signaling steps on bit planes (spec 5-7), written
// once with the compiler's vector extension and compiled once per instruction set by
// packed_kernel_<isa>.cc, each of which defines CODI_KERNEL_NS and CODI_KERNEL_ISA first. Only
// bitwise logic is used, so every instruction set gives the same bits.
#include <cstdint>
#include <utility>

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

// Spec 5: a BLANK lane that receives exactly one axon growth signal becomes AXON, else with no
// axon signal and exactly one dendrite signal DENDRITE; its gate is the signal's direction.
template <int K>
void GrowRows(Block& b, const Geometry& g, int row0, int row1, bool* changed) {
  using V = typename VecOf<K>::type;
  auto P = [&b](int k) { return reinterpret_cast<V*>(b.plane[k]); };
  V *t0 = P(kT0), *t1 = P(kT1), *g0 = P(kG0), *g1 = P(kG1), *g2 = P(kG2);
  V* m[6] = {P(kM0), P(kM1), P(kM2), P(kM3), P(kM4), P(kM5)};
  V *n0 = P(kNextT0), *n1 = P(kNextT1), *ng0 = P(kNextG0), *ng1 = P(kNextG1), *ng2 = P(kNextG2);
  V grew = V{} ^ V {};
  for (int row = row0; row < row1; ++row) {
    {
      int p = g.Padded(0, row % g.y, row / g.y);
      for (int cx = 0; cx < g.x; ++cx, ++p) {
        const V T0 = t0[p], T1 = t1[p];
        const V blank = ~(T0 | T1);
        V any_a = V{} ^ V {}, two_a = any_a, any_d = any_a, two_d = any_a;
        V odd_a = any_a, y_a = any_a, z_a = any_a, odd_d = any_a, y_d = any_a, z_d = any_a;
        for (int d = 0; d < 6; ++d) {
          const int n = p + g.offset[d];
          const int e = d ^ 1;  // where this cell lies, seen from n
          const V nt0 = t0[n], nt1 = t1[n];
          const V neuron = nt0 & ~nt1;
          const V on_axis = neuron & AxisIs(d >> 1, g1[n], g2[n]);
          const V a = (nt1 & ~nt0 & m[e][n]) | on_axis;
          const V dd = (nt1 & nt0 & m[e][n]) | (neuron & ~on_axis);
          two_a |= any_a & a;
          any_a |= a;
          two_d |= any_d & dd;
          any_d |= dd;
          if (d & 1) {
            odd_a |= a;
            odd_d |= dd;
          }
          if ((d >> 1) == 1) {
            y_a |= a;
            y_d |= dd;
          } else if ((d >> 1) == 2) {
            z_a |= a;
            z_d |= dd;
          }
        }
        const V new_a = blank & any_a & ~two_a;
        const V new_d = blank & ~any_a & any_d & ~two_d;
        n1[p] = T1 | new_a | new_d;
        n0[p] = T0 | new_d;
        ng0[p] = g0[p] | (new_a & odd_a) | (new_d & odd_d);
        ng1[p] = g1[p] | (new_a & y_a) | (new_d & y_d);
        ng2[p] = g2[p] | (new_a & z_a) | (new_d & z_d);
        grew |= new_a | new_d;
      }
    }
  }
  *changed = Any<K>(grew);
}

// Spec 6, the structural part: for every cell and direction, the lanes in which the cell takes
// its neighbour's signal. A neighbour n sends toward c when it is an AXON, a DENDRITE whose gate
// points at c, or a NEURON with c on its axon axis; c takes the signal from d when it is an AXON
// with gate d, a DENDRITE with gate other than d, or a NEURON with d off its axon axis.
template <int K>
void BuildRows(Block& b, const Geometry& g, int row0, int row1) {
  using V = typename VecOf<K>::type;
  auto P = [&b](int k) { return reinterpret_cast<V*>(b.plane[k]); };
  V *t0 = P(kT0), *t1 = P(kT1), *g0 = P(kG0), *g1 = P(kG1), *g2 = P(kG2);
  V* m[6] = {P(kM0), P(kM1), P(kM2), P(kM3), P(kM4), P(kM5)};
  V* rec = reinterpret_cast<V*>(b.record);
  for (int row = row0; row < row1; ++row) {
    {
      int p = g.Padded(0, row % g.y, row / g.y);
      for (int cx = 0; cx < g.x; ++cx, ++p) {
        V* st = rec + static_cast<std::ptrdiff_t>(p) * kRecord;
        const V axon = t1[p] & ~t0[p], dend = t1[p] & t0[p], neuron = t0[p] & ~t1[p];
        for (int d = 0; d < 6; ++d) {
          const int n = p + g.offset[d];
          const int e = d ^ 1;
          const V n_neuron = t0[n] & ~t1[n];
          const V sends = (t1[n] & ~t0[n]) | (t1[n] & t0[n] & GateIs(e, g0[n], g1[n], g2[n])) |
                          (n_neuron & AxisIs(d >> 1, g1[n], g2[n]));
          const V gate_d = GateIs(d, g0[p], g1[p], g2[p]);
          const V takes =
              (axon & gate_d) | (dend & ~gate_d) | (neuron & ~AxisIs(d >> 1, g1[p], g2[p]));
          const V recv = sends & takes;
          st[kPass + d] = recv & (~neuron | m[d][p]);
          st[kInhibit + d] = recv & neuron & ~m[d][p];
        }
        st[kNeuron] = neuron;
      }
    }
  }
}

// Spec 6 and 7, the signaling step: AXON copies its parent, DENDRITE combines its inputs (XOR,
// or OR), NEURON adds its inputs to its counter, fires above T and saturates at -8; an injected
// NEURON fires; a clamped NEURON ends with sig 0 and acc 0, injected or not. kInj holds the
// inject bits of every step of this call, kClamp the clamp bits.
template <int K, bool kOr>
void SignalRowsT(Block& b, const Geometry& g, const SignalConfig& c, int row0, int row1,
                 const std::uint64_t* sig_words, std::uint64_t* out_words) {
  using V = typename VecOf<K>::type;
  const V zero = V{} ^ V {};
  const V ones = ~zero;
  const V tb0 = (c.threshold & 1) ? ones : zero;
  const V tb1 = (c.threshold & 2) ? ones : zero;
  const V tb2 = (c.threshold & 4) ? ones : zero;
  V* rec = reinterpret_cast<V*>(b.record);
  const V* inj = reinterpret_cast<const V*>(b.plane[kInj]);
  const V* clamp = reinterpret_cast<const V*>(b.plane[kClamp]);
  const int o0 = g.offset[0], o1 = g.offset[1], o2 = g.offset[2], o3 = g.offset[3],
            o4 = g.offset[4], o5 = g.offset[5];
  {
    const V* sig = reinterpret_cast<const V*>(sig_words);
    V* out = reinterpret_cast<V*>(out_words);
    for (int row = row0; row < row1; ++row) {
      {
        int p = g.Padded(0, row % g.y, row / g.y);
        for (int cx = 0; cx < g.x; ++cx, ++p) {
          V* st = rec + static_cast<std::ptrdiff_t>(p) * kRecord;
          const V s0 = sig[p + o0], s1 = sig[p + o1], s2 = sig[p + o2], s3 = sig[p + o3],
                  s4 = sig[p + o4], s5 = sig[p + o5];
          const V e0 = s0 & st[kPass + 0], e1 = s1 & st[kPass + 1], e2 = s2 & st[kPass + 2],
                  e3 = s3 & st[kPass + 3], e4 = s4 & st[kPass + 4], e5 = s5 & st[kPass + 5];
          const V i0 = s0 & st[kInhibit + 0], i1 = s1 & st[kInhibit + 1],
                  i2 = s2 & st[kInhibit + 2], i3 = s3 & st[kInhibit + 3],
                  i4 = s4 & st[kInhibit + 4], i5 = s5 & st[kInhibit + 5];
          const V neuron = st[kNeuron];
          // pe, pn: counts of excitatory and inhibitory inputs (at most four of each).
          V sa = Xor3(e0, e1, e2), ca = Maj3(e0, e1, e2);
          V sb = Xor3(e3, e4, e5), cb = Maj3(e3, e4, e5);
          V h = sa & sb;
          const V pe0 = sa ^ sb, pe1 = Xor3(ca, cb, h), pe2 = Maj3(ca, cb, h);
          // AXON (one input) and DENDRITE lanes; neuron lanes are masked out below. The XOR of
          // all six inputs is pe0.
          const V comb = kOr ? (e0 | e1 | e2 | e3 | e4 | e5) : pe0;
          sa = Xor3(i0, i1, i2);
          ca = Maj3(i0, i1, i2);
          sb = Xor3(i3, i4, i5);
          cb = Maj3(i3, i4, i5);
          h = sa & sb;
          const V pn0 = sa ^ sb, pn1 = Xor3(ca, cb, h), pn2 = Maj3(ca, cb, h);
          // u = acc + pe (five bits), then s = u - pn = u + ~pn + 1.
          const V a0 = st[kAcc], a1 = st[kAcc + 1], a2 = st[kAcc + 2], a3 = st[kAcc + 3];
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
          st[kAcc] = AndNotAnd(keep, sat, q0);
          st[kAcc + 1] = AndNotAnd(keep, sat, q1);
          st[kAcc + 2] = AndNotAnd(keep, sat, q2);
          st[kAcc + 3] = AndOr(keep, sat, q3);
          out[p] = Mux(neuron, fire, comb);
        }
      }
    }
    // Injected neurons fire and reset, whatever their inputs.
    for (int p : b.injected) {
      const int row = (p / g.pxy - 1) * g.y + (p % g.pxy) / g.px - 1;
      if (row < row0 || row >= row1) continue;
      V* st = rec + static_cast<std::ptrdiff_t>(p) * kRecord;
      const V fire = inj[p] & st[kNeuron];
      out[p] |= fire;
      for (int k = 0; k < 4; ++k) st[kAcc + k] &= ~fire;
    }
    // Clamped neurons are silent and reset, after the inject bits: clamp wins.
    for (int p : b.clamped) {
      const int row = (p / g.pxy - 1) * g.y + (p % g.pxy) / g.px - 1;
      if (row < row0 || row >= row1) continue;
      V* st = rec + static_cast<std::ptrdiff_t>(p) * kRecord;
      const V off = clamp[p] & st[kNeuron];
      out[p] &= ~off;
      for (int k = 0; k < 4; ++k) st[kAcc + k] &= ~off;
    }
  }
}

template <int K>
void SignalRows(Block& b, const Geometry& g, const SignalConfig& c, int row0, int row1,
                const std::uint64_t* sig, std::uint64_t* out) {
  if (c.dendrite_or) {
    SignalRowsT<K, true>(b, g, c, row0, row1, sig, out);
  } else {
    SignalRowsT<K, false>(b, g, c, row0, row1, sig, out);
  }
}

// steps signaling steps of the whole block, swapping the signal planes after each.
template <int K>
void SignalBlock(Block& b, const Geometry& g, const SignalConfig& c, int steps) {
  for (int step = 0; step < steps; ++step) {
    SignalRows<K>(b, g, c, 0, g.y * g.z, b.plane[kSig], b.plane[kSigNext]);
    std::swap(b.plane[kSig], b.plane[kSigNext]);
  }
}

}  // namespace

const KernelTable& Table() {
  static const KernelTable table = {
      CODI_KERNEL_ISA,
      {&GrowRows<1>, &GrowRows<2>, &GrowRows<4>, &GrowRows<8>},
      {&BuildRows<1>, &BuildRows<2>, &BuildRows<4>, &BuildRows<8>},
      {&SignalBlock<1>, &SignalBlock<2>, &SignalBlock<4>, &SignalBlock<8>},
      {&SignalRows<1>, &SignalRows<2>, &SignalRows<4>, &SignalRows<8>},
  };
  return table;
}

}  // namespace codi::packed::CODI_KERNEL_NS
