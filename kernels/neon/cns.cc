// NEON contrast-normalised Sobel (SPEC §3), 16 pixels per block: widening byte arithmetic for
// the Sobel and [1 2 1] sums, exact 32-bit V, float candidate + exact 64-bit correction of g
// (kernels/neon/simd_cns.h explains why the result equals the portable one bit for bit).
// vst2q interleaves (gx + 128, gy + 128) on the way out.
// Not the x86 template (kernels/common/cns_kernel.h): this block keeps its 32-bit values in four
// q registers rather than the (lo, hi) unpack halves that the x86 packs put back in pixel order,
// rounds g by a truncating conversion (not the magic add) and corrects in 64 bits, so it would
// share no primitive of that block shape; it stays a per-row kernel (cns_rows_by_row).
#include "kernels/common/cns.h"

#include <cstring>

#include "kernels/neon/simd_cns.h"

namespace rvk {
namespace neon {
namespace {

using namespace cns_simd;

// r * kRScale per lane, r ~ 1/sqrt(max(V, 1)) (V = 0 only when min_contrast is 0; masked later).
template <bool kZero>
inline void recip(const Q32& v, float32x4_t r[4]) {
  for (int k = 0; k < 4; ++k) {
    float32x4_t x = vcvtq_f32_s32(v.v[k]);
    if (kZero) x = vmaxq_f32(x, vdupq_n_f32(1.0f));
    r[k] = vmulq_f32(rsqrt(x), vdupq_n_f32(kRScale));
  }
}

// g(s, V) of SPEC §3 for 16 lanes (s: lanes 0-7, 8-15), as signed bytes. vzero: lanes with
// V == 0 (only looked at when kZero), which give 0.
template <bool kZero>
inline int8x16_t g16(int16x8_t s_lo, int16x8_t s_hi, const Q32& v, const float32x4_t r[4],
                     uint8x16_t vzero) {
  const int16x8_t a16[2] = {vabsq_s16(s_lo), vabsq_s16(s_hi)};
  int32x4_t a[4], m[4];
  uint32x4_t clear[4];  // all-ones where not ambiguous
  for (int k = 0; k < 4; ++k) {
    a[k] = (k & 1) ? vmovl_high_s16(a16[k >> 1]) : vmovl_s16(vget_low_s16(a16[k >> 1]));
    const float32x4_t t = vaddq_f32(vmulq_f32(vcvtq_f32_s32(a[k]), r[k]), vdupq_n_f32(kUBias));
    const int32x4_t u = vcvtq_s32_f32(t);  // truncates whatever FPCR's rounding mode
    m[k] = vshrq_n_s32(u, kJ);
    clear[k] = vtstq_s32(u, vdupq_n_s32(kAmbMask));
  }
  const uint32x4_t all_clear =
      vandq_u32(vandq_u32(clear[0], clear[1]), vandq_u32(clear[2], clear[3]));
  if (vminvq_u32(all_clear) == 0) {  // rare: some t + 1/2 lies within 2^(1-J) above an integer
    for (int k = 0; k < 4; ++k) {
      const int32x4_t mc = vminq_s32(m[k], vdupq_n_s32(128));  // >= 128 gives 127 either way
      const uint32x4_t down = vbicq_u32(above_boundary(mc, a[k], v.v[k]), clear[k]);
      m[k] = vaddq_s32(mc, vreinterpretq_s32_u32(down));  // -1 where ambiguous and above
    }
  }
  const int16x8_t k127 = vdupq_n_s16(127);
  int16x8_t g[2];
  for (int h = 0; h < 2; ++h) {
    const int16x8_t mag = vminq_s16(vqmovn_high_s32(vqmovn_s32(m[2 * h]), m[2 * h + 1]), k127);
    const int16x8_t neg = vshrq_n_s16(h ? s_hi : s_lo, 15);  // -1 where s < 0
    g[h] = vsubq_s16(veorq_s16(mag, neg), neg);
  }
  int8x16_t out = vmovn_high_s16(vmovn_s16(g[0]), g[1]);
  if (kZero) out = vreinterpretq_s8_u8(vbicq_u8(vreinterpretq_u8_s8(out), vzero));
  return out;
}

template <bool kZero>
inline uint8x16_t zero_lanes(const Q32& v) {
  if (!kZero) return vdupq_n_u8(0);
  return narrow_mask(vceqzq_s32(v.v[0]), vceqzq_s32(v.v[1]), vceqzq_s32(v.v[2]),
                     vceqzq_s32(v.v[3]));
}

// Output pixels x .. x+15; p0, p1, p2 point at column x-1 of rows y-1, y, y+1 (reads 18 bytes
// of each); writes 32 bytes (gx+128, gy+128) at out.
template <bool kZero>
inline void block(const uint8_t* p0, const uint8_t* p1, const uint8_t* p2, int32_t bias,
                  uint8_t* out) {
  const uint8x16_t A[3] = {vld1q_u8(p0), vld1q_u8(p0 + 1), vld1q_u8(p0 + 2)};
  const uint8x16_t B[3] = {vld1q_u8(p1), vld1q_u8(p1 + 1), vld1q_u8(p1 + 2)};
  const uint8x16_t C[3] = {vld1q_u8(p2), vld1q_u8(p2 + 1), vld1q_u8(p2 + 2)};
  int16x8_t sx[2], sy[2];
  Q32 v;
  for (int h = 0; h < 2; ++h) {  // pixels 0-7, 8-15
    uint8x8_t a[3], b[3], c[3];
    for (int i = 0; i < 3; ++i) {
      a[i] = h ? vget_high_u8(A[i]) : vget_low_u8(A[i]);
      b[i] = h ? vget_high_u8(B[i]) : vget_low_u8(B[i]);
      c[i] = h ? vget_high_u8(C[i]) : vget_low_u8(C[i]);
    }
    const uint16x8_t col0 = tap121(a[0], b[0], c[0]), col1 = tap121(a[1], b[1], c[1]),
                     col2 = tap121(a[2], b[2], c[2]);
    sx[h] = vreinterpretq_s16_u16(vsubq_u16(col2, col0));
    sy[h] = tap121(sub_s16(c[0], a[0]), sub_s16(c[1], a[1]), sub_s16(c[2], a[2]));
    const int16x8_t s1 = vreinterpretq_s16_u16(tap121(col0, col1, col2));  // <= 4080
    // 16*S2 - S1^2 = 16*(corners + 2*edges) + (8*b1 - S1)(8*b1 + S1)
    const Sum4 corners = sum_sq4(a[0], a[2], c[0], c[2]);
    const Sum4 edges = sum_sq4(a[1], c[1], b[0], b[2]);
    const int16x8_t b8 = vreinterpretq_s16_u16(vshll_n_u8(b[1], 3));
    const int16x8_t dif = vsubq_s16(b8, s1), sum = vaddq_s16(b8, s1);  // |.| <= 6120
    const int32x4_t w_lo = vreinterpretq_s32_u32(vaddq_u32(corners.lo, vshlq_n_u32(edges.lo, 1)));
    const int32x4_t w_hi = vreinterpretq_s32_u32(vaddq_u32(corners.hi, vshlq_n_u32(edges.hi, 1)));
    const int32x4_t vb = vdupq_n_s32(bias);
    v.v[2 * h] = vmlal_s16(vmlaq_n_s32(vb, w_lo, 16), vget_low_s16(dif), vget_low_s16(sum));
    v.v[2 * h + 1] = vmlal_high_s16(vmlaq_n_s32(vb, w_hi, 16), dif, sum);
  }
  float32x4_t r[4];
  recip<kZero>(v, r);
  const uint8x16_t vzero = zero_lanes<kZero>(v);
  const uint8x16_t off = vdupq_n_u8(0x80);  // g + 128 of g in [-127, 127]
  const uint8x16_t gx = veorq_u8(vreinterpretq_u8_s8(g16<kZero>(sx[0], sx[1], v, r, vzero)), off);
  const uint8x16_t gy = veorq_u8(vreinterpretq_u8_s8(g16<kZero>(sy[0], sy[1], v, r, vzero)), off);
  vst2q_u8(out, (uint8x16x2_t{{gx, gy}}));
}

template <bool kZero>
void row(const uint8_t* r0, const uint8_t* r1, const uint8_t* r2, int32_t x0, int32_t x1,
         int32_t bias, int32_t read_end, uint8_t* dst) {
  int32_t x = x0;
  for (; x1 - x >= kPixels; x += kPixels)
    block<kZero>(r0 + x - 1, r1 + x - 1, r2 + x - 1, bias, dst + 2 * x);
  if (x < x1 && x - 1 + kPixels + 2 <= read_end) {  // readable in place: only the output staged
    uint8_t out[2 * kPixels];
    block<kZero>(r0 + x - 1, r1 + x - 1, r2 + x - 1, bias, out);
    std::memcpy(dst + 2 * x, out, 2 * static_cast<size_t>(x1 - x));
    return;
  }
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
  if (p.bias == 0) row<true>(r0, r1, r2, x0, x1, p.bias, p.read_end, dst);
  else row<false>(r0, r1, r2, x0, x1, p.bias, p.read_end, dst);
}

void cns_rows(const uint8_t* src, int64_t src_stride, int32_t y0, int32_t y1, int32_t x0,
              int32_t x1, const CnsRowParams& p, uint8_t* dst, int64_t dst_stride) {
  cns_rows_by_row(cns_row, src, src_stride, y0, y1, x0, x1, p, dst, dst_stride);
}

void cns_g_values(const int16_t* s, const int32_t* v, int32_t n, int8_t* g) {
  for (int32_t i = 0; i + kPixels <= n; i += kPixels) {
    const Q32 vv = {
        {vld1q_s32(v + i), vld1q_s32(v + i + 4), vld1q_s32(v + i + 8), vld1q_s32(v + i + 12)}};
    float32x4_t r[4];
    recip<true>(vv, r);
    vst1q_s8(g + i, g16<true>(vld1q_s16(s + i), vld1q_s16(s + i + 8), vv, r, zero_lanes<true>(vv)));
  }
}

}  // namespace neon
}  // namespace rvk
