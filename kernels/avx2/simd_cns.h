// AVX2 primitives of the CNS kernel (kept apart from simd.h, which the split kernel owns).
// 16-bit vectors hold 16 pixels in order; 32-bit quantities come as (lo, hi) pairs in the
// in-lane order unpacklo/unpackhi give (lo: pixels 0-3 and 8-11, hi: 4-7 and 12-15), which
// packs restores. No FMA (compiled with -mno-fma), no AVX-512.
#ifndef RVK_KERNELS_AVX2_SIMD_CNS_H
#define RVK_KERNELS_AVX2_SIMD_CNS_H

#include <immintrin.h>

#include <cstdint>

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

// x*x + y*y per pixel, 32-bit (|x|, |y| < 2^15, pmaddwd on the interleaved pair).
inline V32 sum_sq(V16 x, V16 y) {
  const __m256i l = _mm256_unpacklo_epi16(x, y), h = _mm256_unpackhi_epi16(x, y);
  return {_mm256_madd_epi16(l, l), _mm256_madd_epi16(h, h)};
}
inline V32 add32(V32 a, V32 b) {
  return {_mm256_add_epi32(a.lo, b.lo), _mm256_add_epi32(a.hi, b.hi)};
}
inline V32 twice32(V32 a) { return {_mm256_add_epi32(a.lo, a.lo), _mm256_add_epi32(a.hi, a.hi)}; }
inline V32 add32(V32 a, int32_t k) {
  const __m256i kk = _mm256_set1_epi32(k);
  return {_mm256_add_epi32(a.lo, kk), _mm256_add_epi32(a.hi, kk)};
}
// Narrows with signed saturation (int32 -> int16), back to pixel order.
inline V16 narrow(V32 a) { return _mm256_packs_epi32(a.lo, a.hi); }

// Approximate 1/sqrt(x), one Newton step without the 1/2 (folded into `scale`), times scale.
// x >= 1. rsqrtps differs between CPU vendors; the caller corrects the result exactly.
inline __m256 rsqrt_nr(__m256 x, __m256 scale) {
  const __m256 y0 = _mm256_rsqrt_ps(x);
  const __m256 e = _mm256_sub_ps(_mm256_set1_ps(3.0f), _mm256_mul_ps(_mm256_mul_ps(x, y0), y0));
  return _mm256_mul_ps(_mm256_mul_ps(y0, scale), e);
}
// min(trunc(a * f + bias), 65535) per pixel for 0 <= a < 2^15 and a * f + bias > 0 (the
// products fit int32): the int32 -> uint16 saturation of vpackusdw is the clamp.
inline V16 scaled_trunc_satu(V16 a, const F32& f, __m256 bias) {
  const __m256i z = _mm256_setzero_si256();
  const __m256 lo = _mm256_cvtepi32_ps(_mm256_unpacklo_epi16(a, z));
  const __m256 hi = _mm256_cvtepi32_ps(_mm256_unpackhi_epi16(a, z));
  return _mm256_packus_epi32(_mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(lo, f.lo), bias)),
                             _mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(hi, f.hi), bias)));
}
// All ones in the 16-bit lanes whose low 9 bits are 0 (shifted out of the top otherwise).
inline V16 low9_zero(V16 x) {
  return _mm256_cmpeq_epi16(_mm256_slli_epi16(x, 7), _mm256_setzero_si256());
}
// Non-zero iff the low 9 bits of some 16-bit lane of x or y are 0.
inline int any_low9_zero(V16 x, V16 y) {
  const __m256i m = _mm256_min_epu16(_mm256_slli_epi16(x, 7), _mm256_slli_epi16(y, 7));
  return _mm256_movemask_epi8(_mm256_cmpeq_epi16(m, _mm256_setzero_si256()));
}

// 32 output bytes (gx + 128, gy + 128) per pixel from gx, gy in [-127, 127]: packs gives
// gx 0-7, gy 0-7 | gx 8-15, gy 8-15 per 128-bit lane, pshufb interleaves, xor adds 128.
inline void store_pairs(uint8_t* out, V16 gx, V16 gy) {
  const __m256i order = _mm256_setr_epi8(0, 8, 1, 9, 2, 10, 3, 11, 4, 12, 5, 13, 6, 14, 7, 15, 0, 8,
                                         1, 9, 2, 10, 3, 11, 4, 12, 5, 13, 6, 14, 7, 15);
  const __m256i b = _mm256_shuffle_epi8(_mm256_packs_epi16(gx, gy), order);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out),
                      _mm256_xor_si256(b, _mm256_set1_epi8(static_cast<char>(0x80))));
}

}  // namespace cns_simd
}  // namespace avx2
}  // namespace rvk

#endif  // RVK_KERNELS_AVX2_SIMD_CNS_H
