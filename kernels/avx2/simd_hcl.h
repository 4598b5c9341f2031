// AVX2 primitives of the HCL family (no FMA: the file is built with -mavx2 -mno-fma).
// Integer lanes hold values in [0, 255] or small signed ones; float is used for exactly two
// things, each proven exact in kernels/common/hcl.h's notes and checked on all 2^24 colours.
#ifndef RVK_KERNELS_AVX2_SIMD_HCL_H
#define RVK_KERNELS_AVX2_SIMD_HCL_H

#include <immintrin.h>

#include <cstdint>

namespace rvk {
namespace avx2 {
namespace hcl_simd {

// Both halves of 16-bit lanes as 32-bit lanes (in-lane unpack: packs_epi32(lo, hi) undoes it).
inline __m256i lo32(__m256i x) { return _mm256_unpacklo_epi16(x, _mm256_setzero_si256()); }
inline __m256i hi32(__m256i x) { return _mm256_unpackhi_epi16(x, _mm256_setzero_si256()); }

// round(sqrt(a)) for 32-bit a in [0, 65025]: the float root is correctly rounded and a root of
// an integer is >= 1/2048 away from a half-integer, far more than float's error below 256.
inline __m256i round_sqrt32(__m256i a) {
  const __m256 s = _mm256_sqrt_ps(_mm256_cvtepi32_ps(a));
  return _mm256_cvttps_epi32(_mm256_add_ps(s, _mm256_set1_ps(0.5f)));
}

// floor(n / m) for 32-bit 0 <= n < 2^19, 1 <= m <= 1530: the float quotient is correctly
// rounded (error < 2^-15, the quotient is at most 256) and a non-integer quotient is >= 1/m
// below the next integer, so truncation is exact.
inline __m256i floor_div32(__m256i n, __m256i m) {
  return _mm256_cvttps_epi32(_mm256_div_ps(_mm256_cvtepi32_ps(n), _mm256_cvtepi32_ps(m)));
}

// H, C, L (16-bit lanes, 0 ... 255) of 16 RGB triples in 16-bit lanes (0 ... 255), SPEC §2.
inline void hcl16(__m256i r, __m256i g, __m256i b, __m256i* h, __m256i* c, __m256i* l) {
  const __m256i mx = _mm256_max_epi16(_mm256_max_epi16(r, g), b);
  const __m256i mn = _mm256_min_epi16(_mm256_min_epi16(r, g), b);
  const __m256i d = _mm256_sub_epi16(mx, mn);
  *l = _mm256_avg_epu16(mx, mn);  // (mx + mn + 1) >> 1
  // a^2 + ab + b^2 (a = R - G, b = G - B) is in [0, 65025]: exact modulo 2^16 as unsigned.
  const __m256i a = _mm256_sub_epi16(r, g), bb = _mm256_sub_epi16(g, b);
  const __m256i arg = _mm256_add_epi16(
      _mm256_add_epi16(_mm256_mullo_epi16(a, a), _mm256_mullo_epi16(a, bb)),
      _mm256_mullo_epi16(bb, bb));
  *c = _mm256_packs_epi32(round_sqrt32(lo32(arg)), round_sqrt32(hi32(arg)));
  // t by the sector of the maximum (R first, then G, else B); only the R sector goes negative.
  const __m256i is_r = _mm256_cmpeq_epi16(mx, r);
  const __m256i is_g = _mm256_andnot_si256(is_r, _mm256_cmpeq_epi16(mx, g));
  const __m256i d2 = _mm256_add_epi16(d, d), d4 = _mm256_add_epi16(d2, d2);
  __m256i t = _mm256_add_epi16(d4, _mm256_sub_epi16(r, g));
  t = _mm256_blendv_epi8(t, _mm256_add_epi16(d2, _mm256_sub_epi16(b, r)), is_g);
  t = _mm256_blendv_epi8(t, bb, is_r);
  t = _mm256_add_epi16(t, _mm256_and_si256(_mm256_cmpgt_epi16(_mm256_setzero_si256(), t),
                                           _mm256_add_epi16(d4, d2)));
  // n = 256 t + 3 d in 32 bits (pmaddwd of (t, d) pairs); m = 6 max(d, 1) (d = 0 gives t = 0,
  // so n / m = 0 as SPEC's H = 0).
  const __m256i k = _mm256_set1_epi32(256 | (3 << 16));
  const __m256i m = _mm256_mullo_epi16(_mm256_max_epi16(d, _mm256_set1_epi16(1)), _mm256_set1_epi16(6));
  const __m256i qlo = floor_div32(_mm256_madd_epi16(_mm256_unpacklo_epi16(t, d), k), lo32(m));
  const __m256i qhi = floor_div32(_mm256_madd_epi16(_mm256_unpackhi_epi16(t, d), k), hi32(m));
  // The quotient reaches 256 (t close to 6d with d >= 171): SPEC's mod 256 makes that 0.
  *h = _mm256_and_si256(_mm256_packs_epi32(qlo, qhi), _mm256_set1_epi16(255));
}

// x in [lo, lo + width] modulo 256, per byte: zero where inside.
inline __m256i outside8(__m256i x, __m256i lo, __m256i width) {
  return _mm256_subs_epu8(_mm256_sub_epi8(x, lo), width);
}

}  // namespace hcl_simd
}  // namespace avx2
}  // namespace rvk

#endif
