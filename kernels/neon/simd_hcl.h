// NEON primitives of the HCL family. Byte lanes wherever the value fits (max, min, L, the
// sector selection, the class tests: 16 cells per instruction), 16 bits for the colourfulness
// argument and the hue numerator, and float for exactly two things, each exact (see below and
// kernels/common/hcl.h): a correctly rounded square root and a correctly rounded division.
// AArch64's FSQRT / FDIV are IEEE correctly rounded and FCVTZU truncates whatever FPCR's
// rounding mode, and both arguments keep a margin far above one ulp, so the result does not
// depend on the FPCR rounding mode either.
#ifndef RVK_KERNELS_NEON_SIMD_HCL_H
#define RVK_KERNELS_NEON_SIMD_HCL_H

#include <arm_neon.h>

#include <cstdint>

namespace rvk {
namespace neon {
namespace hcl_simd {

// Low or high eight bytes.
inline uint8x8_t half(uint8x16_t x, int h) { return h ? vget_high_u8(x) : vget_low_u8(x); }

// round(sqrt(a)) for a in [0, 65025]: the float root is correctly rounded and the root of an
// integer is >= 1/2048 away from a half-integer, far more than float's ulp below 256.
inline uint32x4_t round_sqrt(uint32x4_t a) {
  return vcvtq_u32_f32(vaddq_f32(vsqrtq_f32(vcvtq_f32_u32(a)), vdupq_n_f32(0.5f)));
}

// floor(n / m) for 0 <= n < 2^19, 1 <= m <= 1530: the float quotient is correctly rounded (it
// is at most 256.5, error < 2^-16) and a non-integer quotient is >= 1/m below the next integer.
inline uint32x4_t floor_div(uint32x4_t n, uint32x4_t m) {
  return vcvtq_u32_f32(vdivq_f32(vcvtq_f32_u32(n), vcvtq_f32_u32(m)));
}

// Four u32 vectors (lanes 0-3 ... 12-15) to 16 bytes: the low 8 bits of each lane (mod 256).
inline uint8x16_t low_bytes(uint32x4_t a, uint32x4_t b, uint32x4_t c, uint32x4_t d) {
  const uint16x8_t ab = vuzp1q_u16(vreinterpretq_u16_u32(a), vreinterpretq_u16_u32(b));
  const uint16x8_t cd = vuzp1q_u16(vreinterpretq_u16_u32(c), vreinterpretq_u16_u32(d));
  return vuzp1q_u8(vreinterpretq_u8_u16(ab), vreinterpretq_u8_u16(cd));
}

struct Hcl16 {
  uint8x16_t h, c, l;
};

// H, C, L of 16 RGB triples (byte lanes), SPEC §2.
inline Hcl16 hcl16(uint8x16_t r, uint8x16_t g, uint8x16_t b) {
  const uint8x16_t mx = vmaxq_u8(vmaxq_u8(r, g), b), mn = vminq_u8(vminq_u8(r, g), b);
  const uint8x16_t d = vsubq_u8(mx, mn);
  Hcl16 o;
  o.l = vrhaddq_u8(mx, mn);  // (mx + mn + 1) >> 1
  // t = o*d + (x - y) by the sector of the maximum (R first, then G, else B), with the SPEC's
  // "+ 6d if t < 0" folded in (only the R sector goes negative, exactly when G < B):
  //   R: (G < B ? 6 : 0, G, B);  G: (2, B, R);  B: (4, R, G).  Then 0 <= t < 6d (t = 0 if d = 0).
  const uint8x16_t is_r = vceqq_u8(mx, r), is_g = vbicq_u8(vceqq_u8(mx, g), is_r);
  const uint8x16_t off = vbslq_u8(is_r, vandq_u8(vcltq_u8(g, b), vdupq_n_u8(6)),
                                  vbslq_u8(is_g, vdupq_n_u8(2), vdupq_n_u8(4)));
  const uint8x16_t x = vbslq_u8(is_r, g, vbslq_u8(is_g, b, r));
  const uint8x16_t y = vbslq_u8(is_r, b, vbslq_u8(is_g, r, g));
  const uint8x16_t dm = vmaxq_u8(d, vdupq_n_u8(1));  // d = 0 has t = 0: H = 0 / 6 = 0
  uint32x4_t c32[4], h32[4];
  for (int k = 0; k < 2; ++k) {
    // a^2 + ab + b^2 (a = R - G, b = G - B) is in [0, 65025]: exact modulo 2^16 as unsigned.
    const int16x8_t a = vreinterpretq_s16_u16(vsubl_u8(half(r, k), half(g, k)));
    const int16x8_t bb = vreinterpretq_s16_u16(vsubl_u8(half(g, k), half(b, k)));
    const uint16x8_t arg =
        vreinterpretq_u16_s16(vmlaq_s16(vmlaq_s16(vmulq_s16(a, a), a, bb), bb, bb));
    c32[2 * k] = round_sqrt(vmovl_u16(vget_low_u16(arg)));
    c32[2 * k + 1] = round_sqrt(vmovl_high_u16(arg));
    // t modulo 2^16 (x - y wraps, o*d brings it back into [0, 1530]); n = 256 t + 3 d; m = 6 d.
    const uint16x8_t t = vmlal_u8(vsubl_u8(half(x, k), half(y, k)), half(off, k), half(d, k));
    const uint16x8_t d3 = vmull_u8(half(d, k), vdup_n_u8(3)),
                     m6 = vmull_u8(half(dm, k), vdup_n_u8(6));
    h32[2 * k] = floor_div(vaddw_u16(vshll_n_u16(vget_low_u16(t), 8), vget_low_u16(d3)),
                           vmovl_u16(vget_low_u16(m6)));
    h32[2 * k + 1] = floor_div(vaddw_high_u16(vshll_high_n_u16(t, 8), d3), vmovl_high_u16(m6));
  }
  o.c = low_bytes(c32[0], c32[1], c32[2], c32[3]);  // C <= 255
  // The quotient reaches 256 (t close to 6d with d >= 171): SPEC's mod 256 makes that 0.
  o.h = low_bytes(h32[0], h32[1], h32[2], h32[3]);
  return o;
}

// x in [lo, lo + width] modulo 256, per byte: zero where inside.
inline uint8x16_t outside(uint8x16_t x, uint8x16_t lo, uint8x16_t width) {
  return vqsubq_u8(vsubq_u8(x, lo), width);
}

}  // namespace hcl_simd
}  // namespace neon
}  // namespace rvk

#endif  // RVK_KERNELS_NEON_SIMD_HCL_H
