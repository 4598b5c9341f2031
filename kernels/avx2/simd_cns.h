// AVX2 primitives of the CNS kernel (kept apart from simd.h, which the split kernel owns).
// 16-bit vectors hold 16 pixels in order; 32-bit quantities come as (lo, hi) pairs in the
// in-lane order unpacklo/unpackhi give (lo: pixels 0-3 and 8-11, hi: 4-7 and 12-15), which
// packs restores. No FMA (compiled with -mno-fma), no AVX-512.
#ifndef RVK_KERNELS_AVX2_SIMD_CNS_H
#define RVK_KERNELS_AVX2_SIMD_CNS_H

#include <immintrin.h>

#include <cstdint>

#include "kernels/common/cns.h"

namespace rvk {
namespace avx2 {
namespace cns_simd {

using V16 = __m256i;
constexpr int kPixels = 16;  // pixels per block

struct V32 {
  __m256i lo, hi;
};
struct F32 {  // a float quantity of one block, V32 layout
  __m256 lo, hi;
};

// 16 bytes at p, zero-extended to 16 bits.
inline V16 load_u8(const uint8_t* p) {
  return _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
}
inline V16 load16(const int16_t* p) {
  return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
}
inline void store16(int16_t* p, V16 v) { _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), v); }

inline V16 add(V16 a, V16 b) { return _mm256_add_epi16(a, b); }
inline V16 sub(V16 a, V16 b) { return _mm256_sub_epi16(a, b); }
inline V16 twice(V16 a) { return _mm256_add_epi16(a, a); }

// (x, y) pairs per pixel, one 32-bit lane each (V32 layout).
inline V32 interleave(V16 x, V16 y) {
  return {_mm256_unpacklo_epi16(x, y), _mm256_unpackhi_epi16(x, y)};
}
// x*x + y*y per pixel of interleaved pairs, 32-bit (|x|, |y| < 2^15).
inline V32 sum_sq(const V32& p) { return {_mm256_madd_epi16(p.lo, p.lo), _mm256_madd_epi16(p.hi, p.hi)}; }
inline V32 sum_sq(V16 x, V16 y) { return sum_sq(interleave(x, y)); }
inline V32 add32(V32 a, V32 b) {
  return {_mm256_add_epi32(a.lo, b.lo), _mm256_add_epi32(a.hi, b.hi)};
}
inline V32 twice32(V32 a) { return {_mm256_add_epi32(a.lo, a.lo), _mm256_add_epi32(a.hi, a.hi)}; }
inline V32 add32(V32 a, int32_t k) {
  const __m256i kk = _mm256_set1_epi32(k);
  return {_mm256_add_epi32(a.lo, kk), _mm256_add_epi32(a.hi, kk)};
}
inline V32 sub32(V32 a, V32 b) {
  return {_mm256_sub_epi32(a.lo, b.lo), _mm256_sub_epi32(a.hi, b.hi)};
}
inline V32 shl4_32(V32 a) { return {_mm256_slli_epi32(a.lo, 4), _mm256_slli_epi32(a.hi, 4)}; }
// x^2 per pixel as 32 bits (V32 layout), x unsigned 16-bit: low and high product halves
// interleaved.
inline V32 square_u16(V16 x) {
  return interleave(_mm256_mullo_epi16(x, x), _mm256_mulhi_epu16(x, x));
}
// A V32 as 2 * 8 int32 at p (lo, then hi; 32-byte aligned) and back.
inline V32 load32(const int32_t* p) {
  return {_mm256_load_si256(reinterpret_cast<const __m256i*>(p)),
          _mm256_load_si256(reinterpret_cast<const __m256i*>(p + 8))};
}
inline void store32(int32_t* p, const V32& v) {
  _mm256_store_si256(reinterpret_cast<__m256i*>(p), v.lo);
  _mm256_store_si256(reinterpret_cast<__m256i*>(p + 8), v.hi);
}

// Approximate 1/sqrt(x), one Newton step without the 1/2 (folded into `scale`), times scale.
// x >= 1. rsqrtps differs between CPU vendors; the caller corrects the result exactly.
inline __m256 rsqrt_nr(__m256 x, __m256 scale) {
  const __m256 y0 = _mm256_rsqrt_ps(x);
  const __m256 e = _mm256_sub_ps(_mm256_set1_ps(3.0f), _mm256_mul_ps(_mm256_mul_ps(x, y0), y0));
  return _mm256_mul_ps(_mm256_mul_ps(y0, scale), e);
}
// The lane (|sx| | |sy| << 16) of a pixel times f, rounded by the magic adds of cns.h (J = 11)
// (no conversion back, no pack): m_x | m_y << 16 into *m; into *fx the low half frac_x, into
// *fy the low half frac_y << 5 (the high halves are not fractions).
inline void candidates(__m256i a, __m256 f, __m256i* m, __m256i* fx, __m256i* fy) {
  using G = cns_math::G<11>;
  const __m256 x = _mm256_cvtepi32_ps(_mm256_and_si256(a, _mm256_set1_epi32(0xFFFF)));
  const __m256 y = _mm256_cvtepi32_ps(_mm256_andnot_si256(_mm256_set1_epi32(0xFFFF), a));
  const __m256i ux = _mm256_castps_si256(_mm256_add_ps(_mm256_mul_ps(x, f), _mm256_set1_ps(G::kMagic)));
  const __m256i uy = _mm256_castps_si256(_mm256_add_ps(_mm256_mul_ps(y, f), _mm256_set1_ps(G::kMagicY)));
  *fy = _mm256_slli_epi32(uy, 16 - G::kJ);
  *fx = _mm256_and_si256(ux, _mm256_set1_epi32(G::kFracMask));
  *m = _mm256_blend_epi16(_mm256_srli_epi32(ux, G::kJ), *fy, 0xAA);
}
// Non-zero iff some fraction in the low halves of fx0, fy0, fx1, fy1 is 0.
inline int any_frac_zero(__m256i fx0, __m256i fy0, __m256i fx1, __m256i fy1) {
  const __m256i mn = _mm256_min_epu16(_mm256_min_epu16(fx0, fy0), _mm256_min_epu16(fx1, fy1));
  return _mm256_movemask_epi8(_mm256_cmpeq_epi16(mn, _mm256_setzero_si256())) & 0x33333333;
}

// 32 output bytes (gx + 128, gy + 128) in pixel order from m (m_x | m_y << 16 lanes) and the
// (sx, sy) lanes q of the same V32 layout: the in-lane packs of the lo and hi halves restore
// pixel order, their signed saturation is min(m, 127) and keeps the signs of s.
inline void store_pairs(uint8_t* out, const V32& m, const V32& q) {
  const __m256i g = _mm256_sign_epi8(_mm256_packs_epi16(m.lo, m.hi), _mm256_packs_epi16(q.lo, q.hi));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out),
                      _mm256_xor_si256(g, _mm256_set1_epi8(static_cast<char>(0x80))));
}

}  // namespace cns_simd
}  // namespace avx2
}  // namespace rvk

#endif  // RVK_KERNELS_AVX2_SIMD_CNS_H
