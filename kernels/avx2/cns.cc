// AVX2 contrast-normalised Sobel (SPEC §3), 16 pixels per block: separable 16-bit sums (column
// transforms of a chunk of the row in a stack buffer, then the horizontal filters), exact 32-bit
// V as a sum of squares via pmaddwd, float candidate + exact integer correction of g
// (kernels/common/cns.h explains why the result equals the portable one bit for bit). This file
// holds the per-ISA g; the row loop is kernels/common/cns_row_loop.inc.
#include "kernels/common/cns.h"

#include <cstring>

#include "kernels/avx2/simd_cns.h"

namespace rvk {
namespace avx2 {
namespace {

using namespace cns_simd;

using G = cns_math::G<11>;

// 1/sqrt(V) scaled by kRScale (approximately), per half block. kZero: V may be 0
// (min_contrast 0); clamped to 1 so the float stays finite (masked later).
template <bool kZero>
inline F32 recip(const V32& v) {
  const __m256 s = _mm256_set1_ps(G::kRScale), one = _mm256_set1_ps(1.0f);
  __m256 lo = _mm256_cvtepi32_ps(v.lo), hi = _mm256_cvtepi32_ps(v.hi);
  if (kZero) {
    lo = _mm256_max_ps(lo, one);
    hi = _mm256_max_ps(hi, one);
  }
  return {rsqrt_nr(lo, s), rsqrt_nr(hi, s)};
}

// m of one half block (m_x | m_y << 16 lanes) minus 1 where the fraction (fx, fy of
// candidates) is 0 and (2m-1)^2 V > 131072 s^2 (exact; see cns.h). q: the (sx, sy) lanes, v: V,
// same layout. Rare.
inline __m256i correct(__m256i m, __m256i fx, __m256i fy, __m256i q, __m256i v) {
  const __m256i lo16 = _mm256_set1_epi32(0xFFFF);
  const __m256i d = _mm256_sub_epi16(_mm256_add_epi16(m, m), _mm256_set1_epi16(1));
  const __m256i d2 = _mm256_mullo_epi16(d, d);  // (2m-1)^2 <= 255^2 < 2^16: exact as unsigned
  // 131072 s^2 mod 2^32 = ((2 s^2) mod 2^16) * 2^16; vpmulld keeps the low 32 bits of (2m-1)^2 V
  const __m256i s2 = _mm256_slli_epi16(_mm256_mullo_epi16(q, q), 1);
  const __m256i rx = _mm256_sub_epi32(_mm256_slli_epi32(s2, 16),
                                      _mm256_mullo_epi32(v, _mm256_and_si256(d2, lo16)));
  const __m256i ry = _mm256_sub_epi32(_mm256_andnot_si256(lo16, s2),
                                      _mm256_mullo_epi32(v, _mm256_srli_epi32(d2, 16)));
  // R < 0 as 1 in the half of its m, where the fraction is 0
  const __m256i below = _mm256_blend_epi16(_mm256_srli_epi32(rx, 31), _mm256_srli_epi32(ry, 15), 0xAA);
  const __m256i zero = _mm256_setzero_si256();
  const __m256i amb = _mm256_blend_epi16(_mm256_cmpeq_epi16(fx, zero),
                                         _mm256_slli_epi32(_mm256_cmpeq_epi16(fy, zero), 16), 0xAA);
  return _mm256_sub_epi16(m, _mm256_and_si256(below, amb));
}

// g(sx, V), g(sy, V) of SPEC §3 for 16 pixels, exactly (scheme and proof in cns.h), as the 32
// output bytes at out. q: the (sx, sy) lanes. kFix = false: no correction, returns non-zero
// iff it was needed (the caller then runs the block again with kFix = true, which corrects).
template <bool kZero, bool kFix>
inline int g_pair(const V32& q, const V32& v, uint8_t* out) {
  const F32 f = recip<kZero>(v);
  V32 m, fx, fy;
  candidates(_mm256_abs_epi16(q.lo), f.lo, &m.lo, &fx.lo, &fy.lo);
  candidates(_mm256_abs_epi16(q.hi), f.hi, &m.hi, &fx.hi, &fy.hi);
  // rare: t + 1/2 within 2^-12 of an integer (the caller runs the block again
  // with kFix: the common path carries no correction code)
  const int ambiguous = kFix ? 0 : any_frac_zero(fx.lo, fy.lo, fx.hi, fy.hi);
  if (kFix) {
    m.lo = correct(m.lo, fx.lo, fy.lo, q.lo, v.lo);
    m.hi = correct(m.hi, fx.hi, fy.hi, q.hi, v.hi);
  }
  if (kZero) {  // V = 0: g = 0 (m = 0)
    const __m256i zero = _mm256_setzero_si256();
    m.lo = _mm256_andnot_si256(_mm256_cmpeq_epi32(v.lo, zero), m.lo);
    m.hi = _mm256_andnot_si256(_mm256_cmpeq_epi32(v.hi, zero), m.hi);
  }
  store_pairs(out, m, q);
  return ambiguous;
}

}  // namespace

#include "kernels/common/cns_row_loop.inc"

// The row kernel's g_pair on (s, V) directly (as both sx and sy; gx is kept).
void cns_g_values(const int16_t* s, const int32_t* v, int32_t n, int8_t* g) {
  for (int32_t i = 0; i + kPixels <= n; i += kPixels) {
    const V16 sv = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(s + i));
    const __m256i v0 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(v + i));
    const __m256i v1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(v + i + 8));
    // V32 layout: lo = values 0-3 and 8-11, hi = 4-7 and 12-15
    const V32 vv = {_mm256_permute2x128_si256(v0, v1, 0x20),
                    _mm256_permute2x128_si256(v0, v1, 0x31)};
    uint8_t out[2 * kPixels];
    if (g_pair<true, false>(interleave(sv, sv), vv, out)) g_pair<true, true>(interleave(sv, sv), vv, out);
    for (int j = 0; j < kPixels; ++j) g[i + j] = static_cast<int8_t>(out[2 * j] - 128);
  }
}

}  // namespace avx2
}  // namespace rvk
