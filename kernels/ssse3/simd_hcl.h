// SSSE3 primitives of the HCL family. Only SSE2/SSSE3 instructions (the NAO's Atom): no
// pblendvb, pmulld, packusdw, roundps; selects are and/andnot/or.
#ifndef RVK_KERNELS_SSSE3_SIMD_HCL_H
#define RVK_KERNELS_SSSE3_SIMD_HCL_H

#include <tmmintrin.h>

#include <cstdint>

namespace rvk {
namespace ssse3 {
namespace hcl_simd {

inline __m128i select(__m128i mask, __m128i yes, __m128i no) {
  return _mm_or_si128(_mm_and_si128(mask, yes), _mm_andnot_si128(mask, no));
}
inline __m128i lo32(__m128i x) { return _mm_unpacklo_epi16(x, _mm_setzero_si128()); }
inline __m128i hi32(__m128i x) { return _mm_unpackhi_epi16(x, _mm_setzero_si128()); }

// round(sqrt(a)) for 32-bit a in [0, 65025] (exact: see the AVX2 twin and common/hcl.h).
inline __m128i round_sqrt32(__m128i a) {
  const __m128 s = _mm_sqrt_ps(_mm_cvtepi32_ps(a));
  return _mm_cvttps_epi32(_mm_add_ps(s, _mm_set1_ps(0.5f)));
}

// floor(n / m) for 0 <= n < 2^19, 1 <= m <= 1530: correctly rounded float quotient, exact
// after truncation (a non-integer quotient is >= 1/m below the next integer).
inline __m128i floor_div32(__m128i n, __m128i m) {
  return _mm_cvttps_epi32(_mm_div_ps(_mm_cvtepi32_ps(n), _mm_cvtepi32_ps(m)));
}

// H, C, L (16-bit lanes, 0 ... 255) of 8 RGB triples in 16-bit lanes (0 ... 255), SPEC §2.
inline void hcl8(__m128i r, __m128i g, __m128i b, __m128i* h, __m128i* c, __m128i* l) {
  const __m128i mx = _mm_max_epi16(_mm_max_epi16(r, g), b);
  const __m128i mn = _mm_min_epi16(_mm_min_epi16(r, g), b);
  const __m128i d = _mm_sub_epi16(mx, mn);
  *l = _mm_avg_epu16(mx, mn);  // (mx + mn + 1) >> 1
  // a^2 + ab + b^2 (a = R - G, b = G - B) is in [0, 65025]: exact modulo 2^16 as unsigned.
  const __m128i a = _mm_sub_epi16(r, g), bb = _mm_sub_epi16(g, b);
  const __m128i arg = _mm_add_epi16(_mm_add_epi16(_mm_mullo_epi16(a, a), _mm_mullo_epi16(a, bb)),
                                    _mm_mullo_epi16(bb, bb));
  *c = _mm_packs_epi32(round_sqrt32(lo32(arg)), round_sqrt32(hi32(arg)));
  // t by the sector of the maximum (R first, then G, else B); only the R sector goes negative.
  const __m128i is_r = _mm_cmpeq_epi16(mx, r);
  const __m128i is_g = _mm_andnot_si128(is_r, _mm_cmpeq_epi16(mx, g));
  const __m128i d2 = _mm_add_epi16(d, d), d4 = _mm_add_epi16(d2, d2);
  __m128i t = _mm_add_epi16(d4, _mm_sub_epi16(r, g));
  t = select(is_g, _mm_add_epi16(d2, _mm_sub_epi16(b, r)), t);
  t = select(is_r, bb, t);
  t = _mm_add_epi16(t, _mm_and_si128(_mm_cmpgt_epi16(_mm_setzero_si128(), t), _mm_add_epi16(d4, d2)));
  // n = 256 t + 3 d (pmaddwd of (t, d) pairs), m = 6 max(d, 1) (d = 0 has t = 0: H = 0).
  const __m128i k = _mm_set1_epi32(256 | (3 << 16));
  const __m128i m = _mm_mullo_epi16(_mm_max_epi16(d, _mm_set1_epi16(1)), _mm_set1_epi16(6));
  const __m128i qlo = floor_div32(_mm_madd_epi16(_mm_unpacklo_epi16(t, d), k), lo32(m));
  const __m128i qhi = floor_div32(_mm_madd_epi16(_mm_unpackhi_epi16(t, d), k), hi32(m));
  // The quotient reaches 256 (t close to 6d with d >= 171): SPEC's mod 256 makes that 0.
  *h = _mm_and_si128(_mm_packs_epi32(qlo, qhi), _mm_set1_epi16(255));
}

// x in [lo, lo + width] modulo 256, per byte: zero where inside.
inline __m128i outside8(__m128i x, __m128i lo, __m128i width) {
  return _mm_subs_epu8(_mm_sub_epi8(x, lo), width);
}

}  // namespace hcl_simd
}  // namespace ssse3
}  // namespace rvk

#endif
