// NEON primitives and constants of the CNS kernel (kept apart from simd.h, which the split
// kernel owns). A block is 16 pixels: bytes in one uint8x16_t, 16-bit quantities as two
// int16x8_t (pixels 0-7, 8-15), 32-bit ones as four int32x4_t (pixels 0-3, 4-7, 8-11, 12-15).
//
// g(s, V) (SPEC §3) is computed as a float candidate that an exact integer test corrects; the
// constants and the argument live here (not in kernels/common/cns.h) so that this file does
// not depend on the x86 paths' tuning:
//   r  = 1/sqrt(max(V, 1)) by FRSQRTE and two Newton steps (FRSQRTS);
//   u  = trunc(float(|s|) * (r * kRScale) + kUBias) ~ (t + 1/2 + 2^-J) * 2^J,
//        t = |s| * sqrt(32768 / V);
//   m  = u >> J;  ambiguous = (u & (2^J - 2)) == 0;
//   in ambiguous lanes: m -= 1 if (2m-1)^2 * V > 131072 * s^2, in exact 64-bit arithmetic
//   (vmull_s32: no wrap-around argument needed); g = V == 0 ? 0 : sign(s) * min(m, 127).
// Exactness: FRSQRTE is defined bit for bit by the Arm architecture (RecipSqrtEstimate, 8-bit
// estimate; FEAT_RPRES only makes it better), so every AArch64 CPU gives the same r. Its
// relative error is < 2^-8 (measured 2^-8.25 over every float in [1, 4), which covers every
// input), two Newton steps bring that to 1.5 * (1.5 * 2^-16)^2 < 2^-30, and the float
// roundings (float(V) for V < 2^25, the steps, * kRScale, the rounded constant) add < 2^-21.
// Measured over every V in [1, kMaxV] (a run of this exact code under qemu-aarch64):
// |r * kRScale / (sqrt(32768) 2^J / sqrt(V)) - 1| <= 2.05e-7 = 2^-22.2. With the product by
// |s| and the add (< 2^-24 relative, < 2^-17 absolute in t) the error of t for t < 130 (above,
// the result is 127 whichever way m is corrected) is e < 130 * 2.7e-7 + 2^-17 < 2^-14. Let
// k = floor(t + 1/2) (SPEC's k before the clamp); u / 2^J = t_float + 1/2 + 2^-J (minus the
// truncation, < 2^-J). Not ambiguous: u / 2^J is in [m + 2^(1-J), m + 1), so t + 1/2 is in
// (m, m + 1) and k = m. Ambiguous: t + 1/2 is in (m - 1, m + 1), k is m - 1 or m, and the
// exact test picks it. m = 0 is never ambiguous (u >= 2049). A non-default FPCR rounding mode at most doubles each rounding error, still
// < 2^-13. tests/cns_exact_test.cc checks every |s| against every V <= 2^16 and every V near
// each rounding boundary.
#ifndef RVK_KERNELS_NEON_SIMD_CNS_H
#define RVK_KERNELS_NEON_SIMD_CNS_H

#include <arm_neon.h>

#include <cstdint>

namespace rvk {
namespace neon {
namespace cns_simd {

constexpr int kPixels = 16;                               // pixels per block
constexpr int kJ = 12;                                    // u < 1020 * 181.1 * 2^12 < 2^30
constexpr float kRScale = 181.01933598375617f * 4096.0f;  // sqrt(32768) * 2^J
constexpr float kUBias = 2049.0f;                         // (1/2 + 2^-J) * 2^J
constexpr int32_t kAmbMask = (1 << kJ) - 2;

// 16 lanes of a 32-bit quantity.
struct Q32 {
  int32x4_t v[4];
};

// a + 2b + c (the [1 2 1] tap) of byte lanes, widened to 16 bits.
inline uint16x8_t tap121(uint8x8_t a, uint8x8_t b, uint8x8_t c) {
  return vaddq_u16(vaddl_u8(a, c), vshll_n_u8(b, 1));
}
inline uint16x8_t tap121(uint16x8_t a, uint16x8_t b, uint16x8_t c) {
  return vaddq_u16(vaddq_u16(a, c), vshlq_n_u16(b, 1));
}
inline int16x8_t tap121(int16x8_t a, int16x8_t b, int16x8_t c) {
  return vaddq_s16(vaddq_s16(a, c), vshlq_n_s16(b, 1));
}
inline int16x8_t sub_s16(uint8x8_t a, uint8x8_t b) { return vreinterpretq_s16_u16(vsubl_u8(a, b)); }

// x^2 + y^2 + z^2 + w^2 of byte lanes in 32 bits (low and high four lanes of the squares).
struct Sum4 {
  uint32x4_t lo, hi;
};
inline Sum4 sum_sq4(uint8x8_t x, uint8x8_t y, uint8x8_t z, uint8x8_t w) {
  const uint16x8_t x2 = vmull_u8(x, x), y2 = vmull_u8(y, y), z2 = vmull_u8(z, z),
                   w2 = vmull_u8(w, w);
  uint32x4_t lo = vaddl_u16(vget_low_u16(x2), vget_low_u16(y2));
  uint32x4_t hi = vaddl_high_u16(x2, y2);
  lo = vaddw_u16(vaddw_u16(lo, vget_low_u16(z2)), vget_low_u16(w2));
  hi = vaddw_high_u16(vaddw_high_u16(hi, z2), w2);
  return {lo, hi};
}

// 1/sqrt(x) for x >= 1: the architected estimate and two Newton steps (vrsqrts = (3 - a*b)/2).
inline float32x4_t rsqrt(float32x4_t x) {
  float32x4_t y = vrsqrteq_f32(x);
  y = vmulq_f32(y, vrsqrtsq_f32(vmulq_f32(x, y), y));
  return vmulq_f32(y, vrsqrtsq_f32(vmulq_f32(x, y), y));
}

// Four 32-bit masks (lanes 0-3 ... 12-15) to one byte mask in pixel order.
inline uint8x16_t narrow_mask(uint32x4_t a, uint32x4_t b, uint32x4_t c, uint32x4_t d) {
  const uint16x8_t ab = vuzp1q_u16(vreinterpretq_u16_u32(a), vreinterpretq_u16_u32(b));
  const uint16x8_t cd = vuzp1q_u16(vreinterpretq_u16_u32(c), vreinterpretq_u16_u32(d));
  return vuzp1q_u8(vreinterpretq_u8_u16(ab), vreinterpretq_u8_u16(cd));
}

// 1 where (2m-1)^2 * v > 131072 * a^2, else 0, exactly (64-bit products; m <= 128, a <= 1020,
// v < 2^25: both sides < 2^42), as a -1 / 0 lane mask.
inline uint32x4_t above_boundary(int32x4_t m, int32x4_t a, int32x4_t v) {
  const int32x4_t d = vsubq_s32(vaddq_s32(m, m), vdupq_n_s32(1));
  const int32x4_t d2 = vmulq_s32(d, d), a2 = vmulq_s32(a, a);
  const uint64x2_t lo =
      vcgtq_s64(vmull_s32(vget_low_s32(d2), vget_low_s32(v)), vshll_n_s32(vget_low_s32(a2), 17));
  const uint64x2_t hi = vcgtq_s64(vmull_high_s32(d2, v), vshll_high_n_s32(a2, 17));
  return vuzp1q_u32(vreinterpretq_u32_u64(lo), vreinterpretq_u32_u64(hi));
}

}  // namespace cns_simd
}  // namespace neon
}  // namespace rvk

#endif  // RVK_KERNELS_NEON_SIMD_CNS_H
