// SSSE3 contrast-normalised Sobel (SPEC §3), 8 pixels per block: separable 16-bit sums (column
// transforms of a chunk of the row in a stack buffer, then the horizontal filters), exact 32-bit
// V as a sum of squares via pmaddwd, float candidate + exact integer correction of g
// (kernels/common/cns.h explains why the result equals the portable one bit for bit). This file
// holds the per-ISA g; the row loop is kernels/common/cns_row_loop.inc.
#include "kernels/common/cns.h"

#include <cstring>

#include "kernels/ssse3/simd_cns.h"

namespace rvk {
namespace ssse3 {
namespace {

using namespace cns_simd;

using G = cns_math::G<8>;

// 1/sqrt(V) scaled by kRScale (approximately), per half block. kZero: V may be 0
// (min_contrast 0); clamped to 1 so the float stays finite (masked later).
template <bool kZero>
inline F32 recip(const V32& v) {
  const __m128 s = _mm_set1_ps(G::kRScale), one = _mm_set1_ps(1.0f);
  __m128 lo = _mm_cvtepi32_ps(v.lo), hi = _mm_cvtepi32_ps(v.hi);
  if (kZero) {
    lo = _mm_max_ps(lo, one);
    hi = _mm_max_ps(hi, one);
  }
  return {rsqrt_nr(lo, s), rsqrt_nr(hi, s)};
}

// The candidates z of one half block with m - 1 where u's fraction is 0 and (2m-1)^2 V >
// 131072 s^2 (exact; see cns.h). q: the (sx, sy) lanes, v: V, same layout. Rare.
inline __m128i correct(__m128i z, __m128i q, __m128i v) {
  const __m128i zero = _mm_setzero_si128(), lo16 = _mm_set1_epi32(0xFFFF);
  const __m128i m = _mm_srli_epi16(z, 8);  // m_x, m_y in the 16-bit halves
  const __m128i d = _mm_sub_epi16(_mm_add_epi16(m, m), _mm_set1_epi16(1));
  const __m128i d2 = _mm_mullo_epi16(d, d);  // (2m-1)^2 <= 255^2 < 2^16: exact as unsigned
  // (2m-1)^2 of x, of y, in both halves of the lane (what mul_lo32_u16 takes)
  const __m128i d2x = _mm_shufflehi_epi16(_mm_shufflelo_epi16(d2, 0xA0), 0xA0);
  const __m128i d2y = _mm_shufflehi_epi16(_mm_shufflelo_epi16(d2, 0xF5), 0xF5);
  // 131072 s^2 mod 2^32 = ((2 s^2) mod 2^16) * 2^16
  const __m128i s2 = _mm_slli_epi16(_mm_mullo_epi16(q, q), 1);
  const __m128i rx = _mm_sub_epi32(_mm_slli_epi32(s2, 16), mul_lo32_u16(v, d2x));
  const __m128i ry = _mm_sub_epi32(_mm_andnot_si128(lo16, s2), mul_lo32_u16(v, d2y));
  const __m128i ax = _mm_cmpeq_epi32(_mm_slli_epi32(z, 24), zero);  // fraction bytes 0
  const __m128i ay = _mm_cmpeq_epi32(_mm_and_si128(z, _mm_set1_epi32(0xFF0000)), zero);
  const __m128i dx =
      _mm_and_si128(_mm_and_si128(_mm_srai_epi32(rx, 31), ax), _mm_set1_epi32(0x100));
  const __m128i dy =
      _mm_and_si128(_mm_and_si128(_mm_srai_epi32(ry, 31), ay), _mm_set1_epi32(0x1000000));
  return _mm_sub_epi32(z, _mm_or_si128(dx, dy));
}

// g(sx, V), g(sy, V) of SPEC §3 for 8 pixels, exactly (scheme and proof in cns.h), as the 16
// output bytes at out. q: the (sx, sy) lanes. kFix = false: no correction, returns non-zero
// iff it was needed (the caller then runs the block again with kFix = true, which corrects).
template <bool kZero, bool kFix>
inline int g_pair(const V32& q, const V32& v, uint8_t* out) {
  const F32 f = recip<kZero>(v);
  V32 z = {candidates(_mm_abs_epi16(q.lo), f.lo), candidates(_mm_abs_epi16(q.hi), f.hi)};
  // rare: t + 1/2 within 2^-9 of an integer (the caller runs the block again
  // with kFix: the common path carries no correction code)
  const int ambiguous = kFix ? 0 : any_frac_zero(z.lo, z.hi);
  if (kFix) {
    z.lo = correct(z.lo, q.lo, v.lo);
    z.hi = correct(z.hi, q.hi, v.hi);
  }
  if (kZero) {  // V = 0: g = 0 (m = 0)
    const __m128i zero = _mm_setzero_si128();
    z.lo = _mm_andnot_si128(_mm_cmpeq_epi32(v.lo, zero), z.lo);
    z.hi = _mm_andnot_si128(_mm_cmpeq_epi32(v.hi, zero), z.hi);
  }
  store_pairs(out, z, q);
  return ambiguous;
}

}  // namespace

#include "kernels/common/cns_row_loop.inc"

// The row kernel's g_pair on (s, V) directly (as both sx and sy; gx is kept).
void cns_g_values(const int16_t* s, const int32_t* v, int32_t n, int8_t* g) {
  for (int32_t i = 0; i + kPixels <= n; i += kPixels) {
    const V16 sv = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s + i));
    const V32 vv = {_mm_loadu_si128(reinterpret_cast<const __m128i*>(v + i)),
                    _mm_loadu_si128(reinterpret_cast<const __m128i*>(v + i + 4))};
    uint8_t out[2 * kPixels];
    if (g_pair<true, false>(interleave(sv, sv), vv, out)) g_pair<true, true>(interleave(sv, sv), vv, out);
    for (int j = 0; j < kPixels; ++j) g[i + j] = static_cast<int8_t>(out[2 * j] - 128);
  }
}

}  // namespace ssse3
}  // namespace rvk
