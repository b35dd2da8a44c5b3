// packed_ops.h: the packed kernels' vector values and bitwise operations, for the instruction
// set of the including file (packed_kernel.h). Only bitwise logic is used, so every instruction
// set gives the same bits.
#ifndef CODI_SIM_PACKED_OPS_H_
#define CODI_SIM_PACKED_OPS_H_

#include <cstdint>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#if !defined(CODI_KERNEL_NS)
#error "define CODI_KERNEL_NS before including the packed kernels"
#endif

// The vector helpers below are inlined inside the kernels and never cross an ABI boundary, so
// GCC's note that vector arguments pass differently per instruction set does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace codi::packed::CODI_KERNEL_NS {
namespace {

// Eight 64-bit words, one per cell of a vector of eight cells (64 lanes each), as one vector
// value (a member of a class template, whose attributes GCC keeps where it is a template
// argument); U8 the same for unaligned loads.
template <int kBytes>
struct VectorOf {
  typedef std::uint64_t type __attribute__((vector_size(kBytes), may_alias));
};
using V8 = VectorOf<64>::type;
typedef std::uint64_t U8 __attribute__((vector_size(64), aligned(8), may_alias));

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
// ~(a ^ b)
template <class V>
inline V Xnor(V a, V b) {
  V r;
  return TernOp<0xC3>(a, b, b, &r) ? r : ~(a ^ b);
}

// a | (b & c), a & b & c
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

// Aligned and unaligned loads of a vector of eight cells' words, and an aligned vector in place.
inline V8 LoadU(const std::uint64_t* p) {
  return reinterpret_cast<V8>(*reinterpret_cast<const U8*>(p));
}
inline V8& At(std::uint64_t* p) { return *reinterpret_cast<V8*>(p); }
inline V8 LoadA(const std::uint64_t* p) { return *reinterpret_cast<const V8*>(p); }

#if defined(__AVX512F__)
// Words k..k + 7 of the 16 in (lo, hi), lo's first: one valignq, written as the instruction
// (GCC 12's intrinsic for it warns of an uninitialized value, and a shuffle becomes a permute
// that overwrites one of its sources, which costs a register copy).
template <int k>
inline V8 AlignQ(V8 lo, V8 hi) {
  V8 r;
  asm("valignq %3, %1, %2, %0" : "=v"(r) : "v"(lo), "v"(hi), "i"(k));
  return r;
}
#endif

// Whether any lane of v is set.
inline bool AnyLane(V8 v) {
#if defined(__AVX512F__)
  const __m512i x = reinterpret_cast<__m512i>(v);
  return _mm512_test_epi64_mask(x, x) != 0;
#else
  std::uint64_t r = 0;
  for (int i = 0; i < 8; ++i) r |= v[i];
  return r != 0;
#endif
}

}  // namespace
}  // namespace codi::packed::CODI_KERNEL_NS

#endif  // CODI_SIM_PACKED_OPS_H_
