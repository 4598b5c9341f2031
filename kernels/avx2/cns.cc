// AVX2 contrast-normalised Sobel (SPEC §3), 16 pixels per block: 16-bit Sobel and [1 2 1]
// sums, exact 32-bit V via pmaddwd, float candidate + exact integer correction of g
// (kernels/common/cns.h explains why the result equals the portable one bit for bit).
#include "kernels/common/cns.h"

#include <cstring>

#include "kernels/avx2/simd_cns.h"

namespace rvk {
namespace avx2 {
namespace {

using namespace cns_simd;

struct Recip {  // kRScale / sqrt(max(V, 1)) (approximately), per half block
  __m256 lo, hi;
};

// kZero: V may be 0 (min_contrast 0); clamped to 1 so the float stays finite (masked later).
template <bool kZero>
inline __m256 recip_half(__m256i v) {
  __m256 x = to_float(v);
  if (kZero) x = _mm256_max_ps(x, _mm256_set1_ps(1.0f));
  return rsqrt_nr(x, _mm256_set1_ps(cns_math::kRScale));
}
template <bool kZero>
inline Recip recip(V32 v) {
  return {recip_half<kZero>(v.lo), recip_half<kZero>(v.hi)};
}

// g(s, V) of SPEC §3 for 16 pixels, exactly (scheme and proof in kernels/common/cns.h).
// kZero: V == 0 is possible (min_contrast 0) and must give 0.
template <bool kZero>
inline V16 g_block(V16 s, V32 v, const Recip& r) {
  const V16 a = _mm256_abs_epi16(s);
  const V32 a32 = widen(a);
  const __m256 ubias = _mm256_set1_ps(cns_math::kUBias);
  const V32 u = {scaled_trunc(a32.lo, r.lo, ubias), scaled_trunc(a32.hi, r.hi, ubias)};
  V16 m = narrow({_mm256_srai_epi32(u.lo, cns_math::kJ), _mm256_srai_epi32(u.hi, cns_math::kJ)});
  const __m256i amask = _mm256_set1_epi32(cns_math::kAmbMask), zero = _mm256_setzero_si256();
  const V32 amb = {_mm256_cmpeq_epi32(_mm256_and_si256(u.lo, amask), zero),
                   _mm256_cmpeq_epi32(_mm256_and_si256(u.hi, amask), zero)};
  if (any_set(amb)) {  // rare: some t + 1/2 lies within 2^(1-J) above an integer
    m = _mm256_min_epi16(m, _mm256_set1_epi16(128));
    const V16 d = sub(twice(m), _mm256_set1_epi16(1));
    const V16 d2 = _mm256_mullo_epi16(d, d);  // (2m-1)^2 <= 255^2 < 2^16: exact as unsigned
    // 131072 * a^2 mod 2^32 = ((2 a^2) mod 2^16) * 2^16
    const V16 a2 = _mm256_slli_epi16(_mm256_mullo_epi16(a, a), 1);
    const __m256i rlo = _mm256_sub_epi32(_mm256_unpacklo_epi16(zero, a2),
                                         mul_lo32_u16(v.lo, _mm256_unpacklo_epi16(d2, d2)));
    const __m256i rhi = _mm256_sub_epi32(_mm256_unpackhi_epi16(zero, a2),
                                         mul_lo32_u16(v.hi, _mm256_unpackhi_epi16(d2, d2)));
    const V16 below = _mm256_and_si256(
        narrow({_mm256_srai_epi32(rlo, 31), _mm256_srai_epi32(rhi, 31)}), narrow(amb));
    m = add(m, below);  // -1 where (2m-1)^2 V > 131072 s^2
  }
  V16 g = _mm256_sign_epi16(_mm256_min_epi16(m, _mm256_set1_epi16(127)), s);
  if (kZero) {
    const V16 vzero = narrow({_mm256_cmpeq_epi32(v.lo, zero), _mm256_cmpeq_epi32(v.hi, zero)});
    g = _mm256_andnot_si256(vzero, g);
  }
  return g;
}

// Output pixels x .. x+15; p0, p1, p2 point at column x-1 of rows y-1, y, y+1 (reads 18 bytes
// of each); writes 32 bytes (gx+128, gy+128) at out.
template <bool kZero>
inline void block(const uint8_t* p0, const uint8_t* p1, const uint8_t* p2, int32_t bias,
                  uint8_t* out) {
  const V16 a0 = load_u8(p0), a1 = load_u8(p0 + 1), a2 = load_u8(p0 + 2);
  const V16 b0 = load_u8(p1), b1 = load_u8(p1 + 1), b2 = load_u8(p1 + 2);
  const V16 c0 = load_u8(p2), c1 = load_u8(p2 + 1), c2 = load_u8(p2 + 2);
  const V16 col0 = tap121(a0, b0, c0), col1 = tap121(a1, b1, c1), col2 = tap121(a2, b2, c2);
  const V16 sx = sub(col2, col0);
  const V16 sy = tap121(sub(c0, a0), sub(c1, a1), sub(c2, a2));
  const V16 s1 = tap121(col0, col1, col2);
  // 16*S2 - S1^2 = 16*(corners + 2*edges) + (8*b1)^2 - S1^2
  const V32 corners = add32(sum_sq(a0, a2), sum_sq(c0, c2));
  const V32 edges = add32(sum_sq(a1, c1), sum_sq(b0, b2));
  const V32 v =
      add32(add32(shl32<4>(add32(corners, shl32<1>(edges))), diff_sq(_mm256_slli_epi16(b1, 3), s1)),
            bias);
  const Recip r = recip<kZero>(v);
  const V16 off = _mm256_set1_epi16(128);
  const V16 gx = add(g_block<kZero>(sx, v, r), off), gy = add(g_block<kZero>(sy, v, r), off);
  store_u16(out, _mm256_or_si256(gx, _mm256_slli_epi16(gy, 8)));
}

template <bool kZero>
void row(const uint8_t* r0, const uint8_t* r1, const uint8_t* r2, int32_t x0, int32_t x1,
         int32_t bias, uint8_t* dst) {
  int32_t x = x0;
  for (; x1 - x >= kPixels; x += kPixels)
    block<kZero>(r0 + x - 1, r1 + x - 1, r2 + x - 1, bias, dst + 2 * x);
  if (x < x1) {  // the last partial block, staged through the stack
    const size_t n = static_cast<size_t>(x1 - x);
    uint8_t in[3][kPixels + 2] = {};
    uint8_t out[2 * kPixels];
    std::memcpy(in[0], r0 + x - 1, n + 2);
    std::memcpy(in[1], r1 + x - 1, n + 2);
    std::memcpy(in[2], r2 + x - 1, n + 2);
    block<kZero>(in[0], in[1], in[2], bias, out);
    std::memcpy(dst + 2 * x, out, 2 * n);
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

void cns_g_values(const int16_t* s, const int32_t* v, int32_t n, int8_t* g) {
  for (int32_t i = 0; i + kPixels <= n; i += kPixels) {
    const V16 sv = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(s + i));
    const __m256i v0 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(v + i));
    const __m256i v1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(v + i + 8));
    // V32 layout: lo = values 0-3 and 8-11, hi = 4-7 and 12-15
    const V32 vv = {_mm256_permute2x128_si256(v0, v1, 0x20),
                    _mm256_permute2x128_si256(v0, v1, 0x31)};
    const V16 gv = g_block<true>(sv, vv, recip<true>(vv));
    const __m256i g8 = _mm256_permute4x64_epi64(_mm256_packs_epi16(gv, gv), 0x08);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(g + i), _mm256_castsi256_si128(g8));
  }
}

}  // namespace avx2
}  // namespace rvk
