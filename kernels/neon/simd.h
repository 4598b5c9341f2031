// Tiny NEON (AArch64 Advanced SIMD) primitives shared by the kernels of this folder.
#ifndef RVK_KERNELS_NEON_SIMD_H
#define RVK_KERNELS_NEON_SIMD_H

#include <arm_neon.h>

#include <cstdint>

namespace rvk {
namespace neon {
namespace simd {

// Sixteen int32 lanes (a, b, c, d in order) to sixteen bytes with unsigned saturation.
inline uint8x16_t pack_u8(int32x4_t a, int32x4_t b, int32x4_t c, int32x4_t d) {
  const int16x8_t ab = vcombine_s16(vqmovn_s32(a), vqmovn_s32(b));
  const int16x8_t cd = vcombine_s16(vqmovn_s32(c), vqmovn_s32(d));
  return vcombine_u8(vqmovun_s16(ab), vqmovun_s16(cd));
}

// Widen sixteen bytes to four int32x4 (lanes 0-3, 4-7, 8-11, 12-15).
struct U8x16As32 {
  int32x4_t v[4];
};
inline U8x16As32 widen_u8(uint8x16_t x) {
  const uint16x8_t lo = vmovl_u8(vget_low_u8(x)), hi = vmovl_u8(vget_high_u8(x));
  return {{vreinterpretq_s32_u32(vmovl_u16(vget_low_u16(lo))),
           vreinterpretq_s32_u32(vmovl_u16(vget_high_u16(lo))),
           vreinterpretq_s32_u32(vmovl_u16(vget_low_u16(hi))),
           vreinterpretq_s32_u32(vmovl_u16(vget_high_u16(hi)))}};
}

}  // namespace simd
}  // namespace neon
}  // namespace rvk

#endif  // RVK_KERNELS_NEON_SIMD_H
