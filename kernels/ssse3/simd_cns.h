// SSSE3 primitives of the CNS kernel (kept apart from simd.h, which the split kernel owns).
// 16-bit vectors hold 8 pixels; 32-bit quantities come as (lo, hi) pairs of 4 pixels each, in
// the order unpacklo/unpackhi give and packs restores. No SSE4.1 (the NAO Atom lacks it).
#ifndef RVK_KERNELS_SSSE3_SIMD_CNS_H
#define RVK_KERNELS_SSSE3_SIMD_CNS_H

#include <tmmintrin.h>

#include <cstdint>

#include "kernels/common/cns.h"

namespace rvk {
namespace ssse3 {
namespace cns_simd {

using V16 = __m128i;
constexpr int kPixels = 8;  // pixels per block

struct V32 {  // a 32-bit quantity of one block: pixels 0-3 and 4-7
  __m128i lo, hi;
};
struct F32 {  // a float quantity of one block, V32 layout
  __m128 lo, hi;
};

// 8 bytes at p, zero-extended to 16 bits.
inline V16 load_u8(const uint8_t* p) {
  return _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p)),
                           _mm_setzero_si128());
}
inline V16 load16(const int16_t* p) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p)); }
inline void store16(int16_t* p, V16 v) { _mm_storeu_si128(reinterpret_cast<__m128i*>(p), v); }

inline V16 add(V16 a, V16 b) { return _mm_add_epi16(a, b); }
inline V16 sub(V16 a, V16 b) { return _mm_sub_epi16(a, b); }
inline V16 twice(V16 a) { return _mm_add_epi16(a, a); }

// (x, y) pairs per pixel, one 32-bit lane each (V32 layout).
inline V32 interleave(V16 x, V16 y) { return {_mm_unpacklo_epi16(x, y), _mm_unpackhi_epi16(x, y)}; }
// x*x + y*y per pixel of interleaved pairs, 32-bit (|x|, |y| < 2^15).
inline V32 sum_sq(const V32& p) { return {_mm_madd_epi16(p.lo, p.lo), _mm_madd_epi16(p.hi, p.hi)}; }
inline V32 sum_sq(V16 x, V16 y) { return sum_sq(interleave(x, y)); }
inline V32 add32(V32 a, V32 b) { return {_mm_add_epi32(a.lo, b.lo), _mm_add_epi32(a.hi, b.hi)}; }
inline V32 twice32(V32 a) { return {_mm_add_epi32(a.lo, a.lo), _mm_add_epi32(a.hi, a.hi)}; }
inline V32 add32(V32 a, int32_t k) {
  const __m128i kk = _mm_set1_epi32(k);
  return {_mm_add_epi32(a.lo, kk), _mm_add_epi32(a.hi, kk)};
}
inline V32 sub32(V32 a, V32 b) { return {_mm_sub_epi32(a.lo, b.lo), _mm_sub_epi32(a.hi, b.hi)}; }
inline V32 shl4_32(V32 a) { return {_mm_slli_epi32(a.lo, 4), _mm_slli_epi32(a.hi, 4)}; }
// x^2 per pixel as 32 bits (V32 layout), x unsigned 16-bit: low and high product halves
// interleaved.
inline V32 square_u16(V16 x) { return interleave(_mm_mullo_epi16(x, x), _mm_mulhi_epu16(x, x)); }
// A V32 as 2 * 4 int32 at p (lo, then hi) and back.
inline V32 load32(const int32_t* p) {
  return {_mm_load_si128(reinterpret_cast<const __m128i*>(p)),
          _mm_load_si128(reinterpret_cast<const __m128i*>(p + 4))};
}
inline void store32(int32_t* p, const V32& v) {
  _mm_store_si128(reinterpret_cast<__m128i*>(p), v.lo);
  _mm_store_si128(reinterpret_cast<__m128i*>(p + 4), v.hi);
}

// Approximate 1/sqrt(x), one Newton step without the 1/2 (folded into `scale`), times scale.
// x >= 1. rsqrtps differs between CPU vendors; the caller corrects the result exactly.
inline __m128 rsqrt_nr(__m128 x, __m128 scale) {
  const __m128 y0 = _mm_rsqrt_ps(x);
  const __m128 e = _mm_sub_ps(_mm_set1_ps(3.0f), _mm_mul_ps(_mm_mul_ps(x, y0), y0));
  return _mm_mul_ps(_mm_mul_ps(y0, scale), e);
}
// The lane (|sx| | |sy| << 16) of a pixel, times f, rounded by the magic adds of cns.h (J = 8)
// to u_x + u_y * 2^16 (u = round(2^22 |s| f) + 128 in 16 bits each, no conversion, no pack).
inline __m128i candidates(__m128i a, __m128 f) {
  const __m128 x = _mm_cvtepi32_ps(_mm_and_si128(a, _mm_set1_epi32(0xFFFF)));
  const __m128 y = _mm_cvtepi32_ps(_mm_andnot_si128(_mm_set1_epi32(0xFFFF), a));  // |sy| 2^16
  const __m128i ux = _mm_castps_si128(_mm_add_ps(_mm_mul_ps(x, f), _mm_set1_ps(cns_math::G<8>::kMagic)));
  const __m128i uy = _mm_castps_si128(_mm_add_ps(_mm_mul_ps(y, f), _mm_set1_ps(cns_math::G<8>::kMagicY)));
  return _mm_add_epi32(ux, _mm_slli_epi32(uy, 16));
}
// Non-zero iff the fraction byte (bytes 0 and 2 of each lane) of some u in z0 or z1 is 0.
inline int any_frac_zero(__m128i z0, __m128i z1) {
  const __m128i z = _mm_cmpeq_epi8(_mm_min_epu8(z0, z1), _mm_setzero_si128());
  return _mm_movemask_epi8(z) & 0x5555;
}

// (a * b) mod 2^32 for 32-bit lanes a (any) and b < 2^16 given as b16 = b in both 16-bit halves
// of each lane: a = ah*2^16 + al, a*b = al*b + (ah*b mod 2^16)*2^16 (mod 2^32); pmullw gives
// lo(al*b) and lo(ah*b) in place, pmulhuw gives hi(al*b) which belongs 16 bits up.
inline __m128i mul_lo32_u16(__m128i a, __m128i b16) {
  return _mm_add_epi32(_mm_mullo_epi16(a, b16), _mm_slli_epi32(_mm_mulhi_epu16(a, b16), 16));
}

// 16 output bytes (gx + 128, gy + 128) in pixel order from the candidates z (m in bytes 1 and
// 3) and the (sx, sy) lanes q of the same V32 layout: packs restores pixel order, its signed
// saturation is min(m, 127) and keeps the signs of s.
inline void store_pairs(uint8_t* out, const V32& z, const V32& q) {
  const __m128i m = _mm_packs_epi16(_mm_srli_epi16(z.lo, 8), _mm_srli_epi16(z.hi, 8));
  const __m128i g = _mm_sign_epi8(m, _mm_packs_epi16(q.lo, q.hi));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out),
                   _mm_xor_si128(g, _mm_set1_epi8(static_cast<char>(0x80))));
}

}  // namespace cns_simd
}  // namespace ssse3
}  // namespace rvk

#endif  // RVK_KERNELS_SSSE3_SIMD_CNS_H
