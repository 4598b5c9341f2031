// AVX2 contrast-normalised Sobel (SPEC §3), 16 pixels per block: separable 16-bit sums (column
// transforms of a chunk of the row in a stack buffer, then the horizontal filters), exact 32-bit
// V as a sum of squares via pmaddwd, float candidate + exact integer correction of g
// (kernels/common/cns.h explains why the result equals the portable one bit for bit).
#include "kernels/common/cns.h"

#include <cstring>

#include "kernels/avx2/simd_cns.h"

namespace rvk {
namespace avx2 {
namespace {

using namespace cns_simd;

// g with 9 fraction bits: u is narrowed with unsigned saturation (vpackusdw), which halves the
// share of rounding-ambiguous pixels against the SSSE3 path's 8 bits.
using G = cns_math::G<9>;
static_assert(cns_math::kSimdChunk % kPixels == 0, "chunks are whole blocks");

// Column transforms v0 = u + 2m + d, v1 = d - u, v2 = u - 2m + d of one chunk (cns.h), column j
// of the buffer being input column (chunk start - 1 + j).
constexpr int32_t kCols = cns_math::kSimdChunk + kPixels;
struct Cols {
  int16_t v[3][kCols];
};

// Columns j .. j+15 from 16 bytes at u, m, d (the same columns of rows y-1, y, y+1).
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
  const __m256 s = _mm256_set1_ps(G::kRScale), one = _mm256_set1_ps(1.0f);
  __m256 lo = _mm256_cvtepi32_ps(v.lo), hi = _mm256_cvtepi32_ps(v.hi);
  if (kZero) {
    lo = _mm256_max_ps(lo, one);
    hi = _mm256_max_ps(hi, one);
  }
  return {rsqrt_nr(lo, s), rsqrt_nr(hi, s)};
}

// m - 1 in the lanes of `amb` where (2m-1)^2 V > 131072 a^2, else m (exact; see cns.h).
inline V16 correct(V16 m, V16 a, V16 amb, const V32& v) {
  const __m256i zero = _mm256_setzero_si256();
  const V16 d = sub(twice(m), _mm256_set1_epi16(1));
  const V16 d2 = _mm256_mullo_epi16(d, d);  // (2m-1)^2 <= 253^2 < 2^16: exact as unsigned
  // 131072 * a^2 mod 2^32 = ((2 a^2) mod 2^16) * 2^16
  const V16 a2 = _mm256_slli_epi16(_mm256_mullo_epi16(a, a), 1);
  // (2m-1)^2 V mod 2^32 (vpmulld keeps the low 32 bits of the product)
  const __m256i rlo = _mm256_sub_epi32(_mm256_unpacklo_epi16(zero, a2),
                                       _mm256_mullo_epi32(v.lo, _mm256_unpacklo_epi16(d2, zero)));
  const __m256i rhi = _mm256_sub_epi32(_mm256_unpackhi_epi16(zero, a2),
                                       _mm256_mullo_epi32(v.hi, _mm256_unpackhi_epi16(d2, zero)));
  const V16 below =
      _mm256_and_si256(narrow({_mm256_srai_epi32(rlo, 31), _mm256_srai_epi32(rhi, 31)}), amb);
  return add(m, below);
}

// g(sx, V), g(sy, V) of SPEC §3 for 16 pixels, exactly (scheme and proof in cns.h).
static_assert(G::kJ == 9, "low9_zero is the ambiguity test");

template <bool kZero>
inline void g_pair(V16 sx, V16 sy, const V32& v, V16* gx, V16* gy) {
  const F32 f = recip<kZero>(v);
  const __m256 ubias = _mm256_set1_ps(G::kUBias);
  const V16 ax = _mm256_abs_epi16(sx), ay = _mm256_abs_epi16(sy);
  const V16 ux = scaled_trunc_satu(ax, f, ubias), uy = scaled_trunc_satu(ay, f, ubias);
  V16 mx = _mm256_srli_epi16(ux, G::kJ), my = _mm256_srli_epi16(uy, G::kJ);
  if (any_low9_zero(ux, uy)) {  // rare: some t + 1/2 lies within 2^-J above an integer
    mx = correct(mx, ax, low9_zero(ux), v);
    my = correct(my, ay, low9_zero(uy), v);
  }
  *gx = _mm256_sign_epi16(mx, sx);
  *gy = _mm256_sign_epi16(my, sy);
  if (kZero) {
    const __m256i zero = _mm256_setzero_si256();
    const V16 vzero = narrow({_mm256_cmpeq_epi32(v.lo, zero), _mm256_cmpeq_epi32(v.hi, zero)});
    *gx = _mm256_andnot_si256(vzero, *gx);
    *gy = _mm256_andnot_si256(vzero, *gy);
  }
}

// Output pixels i .. i+15 of the chunk from buffer columns i .. i+17; writes 32 bytes at out.
template <bool kZero>
inline void pixels(const Cols& c, int32_t i, int32_t bias, uint8_t* out) {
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
  // V = 2 (sx^2 + p21^2 + sy^2 + p12^2) + p20^2 + p22^2 + p02^2 + (2 p11)^2 + bias
  const V32 v = add32(add32(twice32(add32(sum_sq(sx, p21), sum_sq(sy, p12))),
                            add32(sum_sq(p20, p22), sum_sq(p02, p11x2))),
                      bias);
  V16 gx, gy;
  g_pair<kZero>(sx, sy, v, &gx, &gy);
  store_pairs(out, gx, gy);
}

template <bool kZero>
void row(const uint8_t* r0, const uint8_t* r1, const uint8_t* r2, int32_t x0, int32_t x1,
         int32_t bias, uint8_t* dst) {
  Cols c;
  for (int32_t xc = x0; xc < x1; xc += cns_math::kSimdChunk) {
    const int32_t n = x1 - xc < cns_math::kSimdChunk ? x1 - xc : cns_math::kSimdChunk;
    const int32_t need = (n + kPixels - 1) / kPixels * kPixels + 2;  // columns pixels() reads
    const int32_t avail = x1 - xc + 2;  // input columns xc-1 .. x1 may be read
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
    for (int32_t i = 0; i < n; i += kPixels) {
      if (n - i >= kPixels) {
        pixels<kZero>(c, i, bias, dst + 2 * (xc + i));
      } else {  // the last partial block of outputs, staged through the stack
        uint8_t out[2 * kPixels];
        pixels<kZero>(c, i, bias, out);
        std::memcpy(dst + 2 * (xc + i), out, 2 * static_cast<size_t>(n - i));
      }
    }
  }
}

}  // namespace

void cns_row(const uint8_t* r0, const uint8_t* r1, const uint8_t* r2, int32_t x0, int32_t x1,
             const CnsRowParams& p, uint8_t* dst) {
  if (p.bias == 0)
    row<true>(r0, r1, r2, x0, x1, p.bias, dst);
  else
    row<false>(r0, r1, r2, x0, x1, p.bias, dst);
}

// The row kernel's g_pair on (s, V) directly (as both sx and sy).
void cns_g_values(const int16_t* s, const int32_t* v, int32_t n, int8_t* g) {
  for (int32_t i = 0; i + kPixels <= n; i += kPixels) {
    const V16 sv = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(s + i));
    const __m256i v0 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(v + i));
    const __m256i v1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(v + i + 8));
    // V32 layout: lo = values 0-3 and 8-11, hi = 4-7 and 12-15
    const V32 vv = {_mm256_permute2x128_si256(v0, v1, 0x20),
                    _mm256_permute2x128_si256(v0, v1, 0x31)};
    V16 gx, gy;
    g_pair<true>(sv, sv, vv, &gx, &gy);
    const __m256i g8 = _mm256_permute4x64_epi64(_mm256_packs_epi16(gx, gx), 0x08);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(g + i), _mm256_castsi256_si128(g8));
  }
}

}  // namespace avx2
}  // namespace rvk
