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

// 16 bytes at p, zero-extended to 16 bits.
inline V16 load_u8(const uint8_t* p) {
  return _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
}
inline void store_u16(uint8_t* p, V16 v) { _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), v); }

inline V16 add(V16 a, V16 b) { return _mm256_add_epi16(a, b); }
inline V16 sub(V16 a, V16 b) { return _mm256_sub_epi16(a, b); }
inline V16 twice(V16 a) { return _mm256_add_epi16(a, a); }
// a + 2b + c: the [1 2 1] smoothing tap.
inline V16 tap121(V16 a, V16 b, V16 c) {
  return _mm256_add_epi16(_mm256_add_epi16(a, c), twice(b));
}

// x*x + y*y per pixel, 32-bit (|x|, |y| < 2^15, pmaddwd on the interleaved pair).
inline V32 sum_sq(V16 x, V16 y) {
  const __m256i l = _mm256_unpacklo_epi16(x, y), h = _mm256_unpackhi_epi16(x, y);
  return {_mm256_madd_epi16(l, l), _mm256_madd_epi16(h, h)};
}
// x*x - y*y per pixel, 32-bit.
inline V32 diff_sq(V16 x, V16 y) {
  const __m256i ny = _mm256_sub_epi16(_mm256_setzero_si256(), y);
  return {_mm256_madd_epi16(_mm256_unpacklo_epi16(x, y), _mm256_unpacklo_epi16(x, ny)),
          _mm256_madd_epi16(_mm256_unpackhi_epi16(x, y), _mm256_unpackhi_epi16(x, ny))};
}
inline V32 add32(V32 a, V32 b) {
  return {_mm256_add_epi32(a.lo, b.lo), _mm256_add_epi32(a.hi, b.hi)};
}
template <int n>
inline V32 shl32(V32 a) {
  return {_mm256_slli_epi32(a.lo, n), _mm256_slli_epi32(a.hi, n)};
}
inline V32 add32(V32 a, int32_t k) {
  const __m256i kk = _mm256_set1_epi32(k);
  return {_mm256_add_epi32(a.lo, kk), _mm256_add_epi32(a.hi, kk)};
}
// Zero-extends 16-bit lanes (values < 2^15) to the V32 layout.
inline V32 widen(V16 a) {
  const __m256i z = _mm256_setzero_si256();
  return {_mm256_unpacklo_epi16(a, z), _mm256_unpackhi_epi16(a, z)};
}
// Narrows with signed saturation (int32 -> int16), back to pixel order.
inline V16 narrow(V32 a) { return _mm256_packs_epi32(a.lo, a.hi); }

inline __m256 to_float(__m256i a) { return _mm256_cvtepi32_ps(a); }
// Approximate 1/sqrt(x), one Newton step without the 1/2 (folded into `scale`), times scale.
// x >= 1. rsqrtps differs between CPU vendors; the caller corrects the result exactly.
inline __m256 rsqrt_nr(__m256 x, __m256 scale) {
  const __m256 y0 = _mm256_rsqrt_ps(x);
  const __m256 e = _mm256_sub_ps(_mm256_set1_ps(3.0f), _mm256_mul_ps(_mm256_mul_ps(x, y0), y0));
  return _mm256_mul_ps(_mm256_mul_ps(y0, scale), e);
}
// trunc(a * r + bias) for a >= 0 (the result fits int32).
inline __m256i scaled_trunc(__m256i a, __m256 r, __m256 bias) {
  return _mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(_mm256_cvtepi32_ps(a), r), bias));
}

// (a * b) mod 2^32 for 32-bit lanes a and b < 2^16 given in both 16-bit halves of each lane
// (see the SSSE3 twin: pmullw gives both low products in place, pmulhuw the carry half).
inline __m256i mul_lo32_u16(__m256i a, __m256i b16) {
  return _mm256_add_epi32(_mm256_mullo_epi16(a, b16),
                          _mm256_slli_epi32(_mm256_mulhi_epu16(a, b16), 16));
}

inline int any_set(V32 a) { return _mm256_movemask_epi8(_mm256_or_si256(a.lo, a.hi)); }

}  // namespace cns_simd
}  // namespace avx2
}  // namespace rvk

#endif  // RVK_KERNELS_AVX2_SIMD_CNS_H
