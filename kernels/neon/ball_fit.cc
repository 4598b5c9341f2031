// NEON SPEC §7 response rows, 8 centres per vector: vld2 splits the gx and gy bytes, widened to
// 16 bits minus 128; v = gx nx + gy ny in 16 bits (|v| <= 16 384); vmull squares it into 32 bits
// exactly and a shift by 16 gives floor(v^2 / 65536) (v^2 >= 0); the sums stay 32-bit.
// The same row loop as the x86 paths (kernels/common/ball_fit_kernel.h), over this file's
// primitive struct: NEON has no pmaddubsw/pmulhw pair, so its squares are 32-bit and the sums
// two uint32x4 vectors (the x86 16-bit-sum block bound is not needed here, and holds anyway).
// (Not compiled on this project's x86 CI; the AArch64 build and its emulated tests check it.)
#include <arm_neon.h>

#include "kernels/common/ball_fit.h"
#include "kernels/common/ball_fit_kernel.h"

namespace rvk {
namespace neon {
namespace {

// The ball fit primitives of kernels/common/ball_fit_kernel.h for NEON (kernels/neon/simd.h
// has no Simd struct yet; these move there when it does).
struct Simd {
  static constexpr int32_t kFitLanes = 8;
  static constexpr bool kFitMaskedAdd = false;  // no fit_add_widened: sums via a buffer
  struct FitSq {
    uint32x4_t lo, hi;
  };
  struct FitPt {
    int16_t nx, ny;
  };
  static FitPt fit_point(int nx, int ny) {
    return {static_cast<int16_t>(nx), static_cast<int16_t>(ny)};
  }
  static FitSq fit_sq_zero() { return {vdupq_n_u32(0), vdupq_n_u32(0)}; }
  static FitSq fit_squares(const uint8_t* p, const FitPt& pt) {
    const uint8x8x2_t g = vld2_u8(p);
    const int16x8_t c = vdupq_n_s16(128);
    const int16x8_t gx = vsubq_s16(vreinterpretq_s16_u16(vmovl_u8(g.val[0])), c);
    const int16x8_t gy = vsubq_s16(vreinterpretq_s16_u16(vmovl_u8(g.val[1])), c);
    const int16x8_t v = vmlaq_n_s16(vmulq_n_s16(gx, pt.nx), gy, pt.ny);  // |v| <= 16 384
    const int32x4_t lo = vmull_s16(vget_low_s16(v), vget_low_s16(v));
    const int32x4_t hi = vmull_high_s16(v, v);
    return {vshrq_n_u32(vreinterpretq_u32_s32(lo), 16), vshrq_n_u32(vreinterpretq_u32_s32(hi), 16)};
  }
  static FitSq fit_sq_add(FitSq a, FitSq b) {
    return {vaddq_u32(a.lo, b.lo), vaddq_u32(a.hi, b.hi)};
  }
  static void fit_store_widened(uint32_t* out, FitSq s) {
    vst1q_u32(out, s.lo);
    vst1q_u32(out + 4, s.hi);
  }
};

}  // namespace

void fit_rows(const CnsView& cns, const FitPoint* pts, int32_t K, int32_t cx, int32_t cy, int32_t n,
              int32_t m, uint32_t* R) {
  fit_kernel::fit_rows_kernel<Simd>(cns, pts, K, cx, cy, n, m, R);
}

}  // namespace neon
}  // namespace rvk
