// SSSE3 primitives of the CNS kernel (kept apart from simd.h, which the split kernel owns).
// 16-bit vectors hold 8 pixels; 32-bit quantities come as (lo, hi) pairs of 4 pixels each, in
// the order unpacklo/unpackhi give and packs restores. No SSE4.1 (the NAO Atom lacks it).
#ifndef RVK_KERNELS_SSSE3_SIMD_CNS_H
#define RVK_KERNELS_SSSE3_SIMD_CNS_H

#include <tmmintrin.h>

#include <cstdint>

namespace rvk {
namespace ssse3 {
namespace cns_simd {

using V16 = __m128i;
constexpr int kPixels = 8;  // pixels per block

struct V32 {  // a 32-bit quantity of one block: pixels 0-3 and 4-7
  __m128i lo, hi;
};

// 8 bytes at p, zero-extended to 16 bits.
inline V16 load_u8(const uint8_t* p) {
  return _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p)),
                           _mm_setzero_si128());
}
inline void store_u16(uint8_t* p, V16 v) { _mm_storeu_si128(reinterpret_cast<__m128i*>(p), v); }

inline V16 add(V16 a, V16 b) { return _mm_add_epi16(a, b); }
inline V16 sub(V16 a, V16 b) { return _mm_sub_epi16(a, b); }
inline V16 twice(V16 a) { return _mm_add_epi16(a, a); }
// a + 2b + c: the [1 2 1] smoothing tap.
inline V16 tap121(V16 a, V16 b, V16 c) { return _mm_add_epi16(_mm_add_epi16(a, c), twice(b)); }

// x*x + y*y per pixel, 32-bit (|x|, |y| < 2^15, pmaddwd on the interleaved pair).
inline V32 sum_sq(V16 x, V16 y) {
  const __m128i l = _mm_unpacklo_epi16(x, y), h = _mm_unpackhi_epi16(x, y);
  return {_mm_madd_epi16(l, l), _mm_madd_epi16(h, h)};
}
// x*x - y*y per pixel, 32-bit.
inline V32 diff_sq(V16 x, V16 y) {
  const __m128i ny = _mm_sub_epi16(_mm_setzero_si128(), y);
  return {_mm_madd_epi16(_mm_unpacklo_epi16(x, y), _mm_unpacklo_epi16(x, ny)),
          _mm_madd_epi16(_mm_unpackhi_epi16(x, y), _mm_unpackhi_epi16(x, ny))};
}
inline V32 add32(V32 a, V32 b) { return {_mm_add_epi32(a.lo, b.lo), _mm_add_epi32(a.hi, b.hi)}; }
template <int n>
inline V32 shl32(V32 a) {
  return {_mm_slli_epi32(a.lo, n), _mm_slli_epi32(a.hi, n)};
}
inline V32 add32(V32 a, int32_t k) {
  const __m128i kk = _mm_set1_epi32(k);
  return {_mm_add_epi32(a.lo, kk), _mm_add_epi32(a.hi, kk)};
}
// Zero-extends 16-bit lanes (values < 2^15) to the V32 layout.
inline V32 widen(V16 a) {
  return {_mm_unpacklo_epi16(a, _mm_setzero_si128()), _mm_unpackhi_epi16(a, _mm_setzero_si128())};
}
// Narrows with signed saturation (int32 -> int16), back to pixel order.
inline V16 narrow(V32 a) { return _mm_packs_epi32(a.lo, a.hi); }

// Float helpers, 4 lanes.
inline __m128 to_float(__m128i a) { return _mm_cvtepi32_ps(a); }
// Approximate 1/sqrt(x), one Newton step without the 1/2 (folded into `scale`), times scale.
// x >= 1. rsqrtps differs between CPU vendors; the caller corrects the result exactly.
inline __m128 rsqrt_nr(__m128 x, __m128 scale) {
  const __m128 y0 = _mm_rsqrt_ps(x);
  const __m128 e = _mm_sub_ps(_mm_set1_ps(3.0f), _mm_mul_ps(_mm_mul_ps(x, y0), y0));
  return _mm_mul_ps(_mm_mul_ps(y0, scale), e);
}
// trunc(a * r + bias) for a >= 0 (the result fits int32).
inline __m128i scaled_trunc(__m128i a, __m128 r, __m128 bias) {
  return _mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(_mm_cvtepi32_ps(a), r), bias));
}

// (a * b) mod 2^32 for 32-bit lanes a (any) and b < 2^16 given as b16 = b in both 16-bit halves
// of each lane: a = ah*2^16 + al, a*b = al*b + (ah*b mod 2^16)*2^16 (mod 2^32); pmullw gives
// lo(al*b) and lo(ah*b) in place, pmulhuw gives hi(al*b) which belongs 16 bits up.
inline __m128i mul_lo32_u16(__m128i a, __m128i b16) {
  return _mm_add_epi32(_mm_mullo_epi16(a, b16), _mm_slli_epi32(_mm_mulhi_epu16(a, b16), 16));
}

inline int any_set(V32 a) { return _mm_movemask_epi8(_mm_or_si128(a.lo, a.hi)); }

}  // namespace cns_simd
}  // namespace ssse3
}  // namespace rvk

#endif  // RVK_KERNELS_SSSE3_SIMD_CNS_H
