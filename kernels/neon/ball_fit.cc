// NEON SPEC §7 response row, 8 centres per vector: vld2 splits gx and gy bytes, widened to
// 16 bits minus 128; v = gx nx + gy ny in 16 bits (|v| <= 16 256); vmull_s16 squares it into
// 32 bits exactly and vsra adds floor(v^2 / 65536) (the 16-bit sums of the other paths are not
// needed: the shift-accumulate is already 32-bit, so Sq carries the 32-bit terms).
#include <arm_neon.h>

#include "kernels/common/ball_fit.h"

namespace rvk {
namespace neon {
namespace {

#include "kernels/common/ball_fit_row.inc"

struct Isa {
  static constexpr int32_t kLanes = 8;
  struct Sq {
    uint32x4_t lo, hi;
  };
  using Acc = Sq;
  static Sq sq_zero() { return {vdupq_n_u32(0), vdupq_n_u32(0)}; }
  static Acc acc_zero() { return sq_zero(); }
  static Sq squares(const uint8_t* p, int nx, int ny) {
    const uint8x8x2_t g = vld2_u8(p);
    const int16x8_t c = vdupq_n_s16(128);
    const int16x8_t gx = vsubq_s16(vreinterpretq_s16_u16(vmovl_u8(g.val[0])), c);
    const int16x8_t gy = vsubq_s16(vreinterpretq_s16_u16(vmovl_u8(g.val[1])), c);
    const int16x8_t v = vmlaq_n_s16(vmulq_n_s16(gx, static_cast<int16_t>(nx)), gy, static_cast<int16_t>(ny));
    const int32x4_t lo = vmull_s16(vget_low_s16(v), vget_low_s16(v));
    const int32x4_t hi = vmull_s16(vget_high_s16(v), vget_high_s16(v));
    return {vshrq_n_u32(vreinterpretq_u32_s32(lo), 16), vshrq_n_u32(vreinterpretq_u32_s32(hi), 16)};
  }
  static Sq sq_add(Sq a, Sq b) { return {vaddq_u32(a.lo, b.lo), vaddq_u32(a.hi, b.hi)}; }
  static Acc widen_add(Acc a, Sq s) { return sq_add(a, s); }
  static void store(uint32_t* out, Acc a) {
    vst1q_u32(out, a.lo);
    vst1q_u32(out + 4, a.hi);
  }
};

}  // namespace

void fit_row(const CnsView& cns, const FitPoint* pts, int32_t K, int32_t cx, int32_t cy,
             int32_t n, uint32_t* R) {
  fit_row_impl<Isa>(cns, pts, K, cx, cy, n, R);
}

}  // namespace neon
}  // namespace rvk
