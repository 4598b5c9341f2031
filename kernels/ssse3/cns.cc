// SSSE3 contrast-normalised Sobel (SPEC §3), 8 pixels per block: separable 16-bit sums (column
// transforms of a chunk of the row in a stack buffer, then the horizontal filters), exact 32-bit
// V as a sum of squares via pmaddwd, float candidate + exact integer correction of g
// (kernels/common/cns.h explains why the result equals the portable one bit for bit).
#include "kernels/common/cns.h"

#include <cstring>

#include "kernels/ssse3/simd_cns.h"

namespace rvk {
namespace ssse3 {
namespace {

using namespace cns_simd;

using G = cns_math::G<8>;
static_assert(cns_math::kSimdChunk % kPixels == 0, "chunks are whole blocks");
static_assert(cns_math::kSimdChunk / kPixels <= 64, "one bit of the redo mask per block");

// Column transforms v0 = u + 2m + d, v1 = d - u, v2 = u - 2m + d of one chunk (cns.h), column j
// of the buffer being input column (chunk start - 1 + j).
constexpr int32_t kCols = cns_math::kSimdChunk + kPixels;
struct Cols {
  int16_t v[3][kCols];
};

// Columns j .. j+7 from 8 bytes at u, m, d (the same columns of rows y-1, y, y+1).
inline void columns(const uint8_t* u, const uint8_t* m, const uint8_t* d, Cols* c, int32_t j) {
  const V16 a = load_u8(u), b = load_u8(m), e = load_u8(d);
  const V16 ae = add(a, e), b2 = twice(b);
  store16(c->v[0] + j, add(ae, b2));
  store16(c->v[1] + j, sub(e, a));
  store16(c->v[2] + j, sub(ae, b2));
}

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

// Output pixels i .. i+7 of the chunk from buffer columns i .. i+9; writes 16 bytes at out.
template <bool kZero, bool kFix>
inline int pixels(const Cols& c, int32_t i, int32_t bias, uint8_t* out) {
  // h0 = (1 2 1), h1 = (-1 0 1), h2 = (1 -2 1) across v0, v1, v2: p_ij = h_i(v_j)
  const int16_t *c0 = c.v[0] + i, *c1 = c.v[1] + i, *c2 = c.v[2] + i;
  const V16 l0 = load16(c0), m0 = load16(c0 + 1), r0 = load16(c0 + 2);
  const V16 l1 = load16(c1), m1 = load16(c1 + 1), r1 = load16(c1 + 2);
  const V16 l2 = load16(c2), m2 = load16(c2 + 1), r2 = load16(c2 + 2);
  const V16 sx = sub(r0, l0), p20 = sub(add(l0, r0), twice(m0));
  const V16 e1 = add(l1, r1), t1 = twice(m1);
  const V16 sy = add(e1, t1), p21 = sub(e1, t1), p11x2 = twice(sub(r1, l1));
  const V16 e2 = add(l2, r2), t2 = twice(m2);
  const V16 p02 = add(e2, t2), p22 = sub(e2, t2), p12 = sub(r2, l2);
  // V = 2 (sx^2 + sy^2 + p21^2 + p12^2) + p20^2 + p22^2 + p02^2 + (2 p11)^2 + bias; the
  // (sx, sy) pairs feed g too
  const V32 q = interleave(sx, sy);
  const V32 v = add32(add32(twice32(add32(sum_sq(q), sum_sq(p21, p12))),
                            add32(sum_sq(p20, p22), sum_sq(p02, p11x2))),
                      bias);
  return g_pair<kZero, kFix>(q, v, out);
}

template <bool kZero>
void row(const uint8_t* r0, const uint8_t* r1, const uint8_t* r2, int32_t x0, int32_t x1,
         int32_t bias, int32_t read_end, uint8_t* dst) {
  Cols c;
  for (int32_t xc = x0; xc < x1; xc += cns_math::kSimdChunk) {
    const int32_t n = x1 - xc < cns_math::kSimdChunk ? x1 - xc : cns_math::kSimdChunk;
    const int32_t need = (n + kPixels - 1) / kPixels * kPixels + 2;  // columns pixels() reads
    const int32_t avail = (read_end > x1 + 1 ? read_end : x1 + 1) - (xc - 1);  // readable columns
    const int32_t base = xc - 1;
    // whole blocks of columns where the row holds all their bytes, then the rest staged
    const int32_t direct = need < avail - kPixels + 1 ? need : avail - kPixels + 1;
    int32_t j = 0;
    for (; j < direct; j += kPixels) columns(r0 + base + j, r1 + base + j, r2 + base + j, &c, j);
    for (; j < need; j += kPixels) {  // the last partial block, through the stack (zero padded)
      uint8_t in[3][kPixels] = {};
      if (avail > j) {
        const size_t k = static_cast<size_t>(avail - j);
        std::memcpy(in[0], r0 + base + j, k);
        std::memcpy(in[1], r1 + base + j, k);
        std::memcpy(in[2], r2 + base + j, k);
      }
      columns(in[0], in[1], in[2], &c, j);
    }
    int32_t i = 0;
    for (; n - i >= kPixels; i += kPixels)
      if (__builtin_expect(pixels<kZero, false>(c, i, bias, dst + 2 * (xc + i)) != 0, 0))
        pixels<kZero, true>(c, i, bias, dst + 2 * (xc + i));  // rare: again, corrected
    if (i < n) {  // the last partial block of outputs, corrected, staged through the stack
      uint8_t out[2 * kPixels];
      pixels<kZero, true>(c, i, bias, out);
      std::memcpy(dst + 2 * (xc + i), out, 2 * static_cast<size_t>(n - i));
    }
  }
}

}  // namespace

void cns_row(const uint8_t* r0, const uint8_t* r1, const uint8_t* r2, int32_t x0, int32_t x1,
             const CnsRowParams& p, uint8_t* dst) {
  if (p.bias == 0)
    row<true>(r0, r1, r2, x0, x1, p.bias, p.read_end, dst);
  else
    row<false>(r0, r1, r2, x0, x1, p.bias, p.read_end, dst);
}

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
