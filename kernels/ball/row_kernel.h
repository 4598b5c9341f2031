// The ball-pattern row kernel, written once with GCC vector extensions as a template over an
// ISA's primitive struct S (the ball table section of kernels/avx2/simd.h and
// kernels/avx512/simd.h; the portable struct in kernels/portable/ball_table.cc) and instantiated
// by each ISA file in its own namespace with its native vector width (portable: 2 doubles = one
// SSE2 register; avx2: 4 doubles = one AVX register; a wider-than-native vector would make GCC
// scalarise the compares). Every path computes M and p = M·s_i with exactly the reference's
// operations (IEEE add/mul, no contraction), so p is bit-identical; only the texture cell is
// found by an approximation, and a sample whose approximate cell coordinate is within a margin
// of a cell edge (or is undefined) goes through the exact rule instead. The margin is far larger
// than the approximation's error bound plus the reference's rounding, so every decision equals
// the reference's: same set on every ISA.
//
// S provides: kBallLanes (2 or 4: divides the c padding ball::kLanes), BallVD and BallVL (that many
// doubles / int64s as GCC vector types) and `static BallVD ball_sqrt(BallVD)` (correctly rounded
// like sqrt(); the one primitive GCC's vector extensions lack). S differs per ISA, so no
// instantiation is shared between objects compiled with different flags.
// Rounding: the default mode (the driver holds a ScopedDefaultFloatEnv in every thread).
#ifndef RVK_KERNELS_BALL_ROW_KERNEL_H
#define RVK_KERNELS_BALL_ROW_KERNEL_H

#include <cmath>
#include <cstdint>

#include "kernels/ball/generate.h"
#include "kernels/ball/samples.h"

// The vector helpers are inline members of a class template: the -Wpsabi note about passing
// AVX-sized vectors without AVX does not apply (no call crosses a translation unit).
#pragma GCC diagnostic ignored "-Wpsabi"

namespace rvk {
namespace ball {

template <class S>
struct RowKernel {
  using VD = typename S::BallVD;
  using VL = typename S::BallVL;
  static constexpr int kNL = S::kBallLanes;
  static_assert(ball::kLanes % kNL == 0, "c padding must be a multiple of the vector width");

  static VD vsplat(double v) { return VD{} + v; }
  static VD vabs(VD x) { return x < 0 ? -x : x; }
  static VD vmin(VD a, VD b) { return a < b ? a : b; }
  static VD vmax(VD a, VD b) { return a < b ? b : a; }

  // atan2(y, x) within ball::kAtanApproxError for finite inputs not both zero (NaN then):
  // octant reduction to |u| <= tan(π/8) with one division, then an odd degree-13 polynomial
  // (near-minimax fit of atan on [0, 0.4142], error 4e-12).
  // kXNonNegative: the caller guarantees x >= 0 (skips the left half-plane step).
  template <bool kXNonNegative = false>
  static VD atan2_approx(VD y, VD x) {
    const VD ax = vabs(x), ay = vabs(y);
    const VD mn = vmin(ax, ay), mx = vmax(ax, ay);
    const VL far = mn > 0.41421356237309503 * mx;  // tan(π/8): reduce by π/4
    const VD u = (far ? mn - mx : mn) / (far ? mn + mx : mx);
    const VD z = u * u;
    VD p = vsplat(0.04556730857118127);
    p = p * z - 0.08371973585008277;
    p = p * z + 0.11022366629476679;
    p = p * z - 0.14279715506127355;
    p = p * z + 0.19999789630639747;
    p = p * z - 0.3333333006327056;
    p = p * z + 0.9999999998526147;
    VD r = u * p + (far ? vsplat(M_PI / 4) : vsplat(0.0));
    r = ay > ax ? M_PI / 2 - r : r;
    if (!kXNonNegative) r = x < 0 ? M_PI - r : r;  // x = -0 gives the same angle as +0
    // r >= 0 takes y's sign bit, as atan2 does (atan2(-0, -1) = -π); bitwise, since int64
    // compares would be scalarised without SSE4.2.
    const VL sign = VL{} | INT64_MIN;
    return reinterpret_cast<VD>(reinterpret_cast<VL>(r) | (reinterpret_cast<VL>(y) & sign));
  }

  // floor(t) for t >= 0, and whether t is within `margin` of an integer (or negative, huge,
  // NaN): then the exact rule decides. Round-to-nearest of t - 0.5 through 1.5 * 2^52 (where the
  // ulp is 1 for every |t - 0.5| < 2^51) equals floor(t) except when t is (within an ulp of) an
  // integer, which the margin test sends to the exact rule.
  static VD cell(VD t, double margin, VL* unsure) {
    const VL ok_range = (t >= 0) & (t < 1073741824.0);
    const VD tc = ok_range ? t : vsplat(0.0);
    const VD fl = ((tc - 0.5) + 6755399441055744.0) - 6755399441055744.0;
    const VD f = tc - fl;
    *unsure |= ~(ok_range & (f >= margin) & (f <= 1.0 - margin));
    return fl;
  }

  // M = RxRy·Rz(c) for the kNL c values at k0: Rz(c) = [[cc, -sc, 0], [sc, cc, 0], [0, 0, 1]],
  // with the reference's full 3x3 sums (the zero terms included: they fix the signs of zeros).
  static void block_matrix(const ball::RowContext& ctx, const double RxRy[9], int32_t k0, VD M[9]) {
    const VD zero = vsplat(0.0), one = vsplat(1.0);
    VD cc, sc;
    __builtin_memcpy(&cc, ctx.cos_c + k0, sizeof cc);
    __builtin_memcpy(&sc, ctx.sin_c + k0, sizeof sc);
    const VD B[9] = {cc, -sc, zero, sc, cc, zero, zero, zero, one};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        M[3 * i + j] = RxRy[3 * i] * B[j] + RxRy[3 * i + 1] * B[3 + j] + RxRy[3 * i + 2] * B[6 + j];
  }

  // p = M·s_i, summed in index order as the reference does.
  static void rotate_sample(const VD M[9], int s, VD* x, VD* y, VD* z) {
    const double sx = ball::kSamples[s].x, sy = ball::kSamples[s].y, sz = ball::kSamples[s].z;
    *x = M[0] * sx + M[1] * sy + M[2] * sz;
    *y = M[3] * sx + M[4] * sy + M[5] * sz;
    *z = M[6] * sx + M[7] * sy + M[8] * sz;
  }

  // Procedural surface, or the exact rule for every sample (the reference mode).
  static void row_per_sample(const ball::RowContext& ctx, const double RxRy[9], uint32_t* out) {
    for (int32_t k0 = 0; k0 < ctx.nc_padded; k0 += kNL) {
      VD M[9];
      block_matrix(ctx, RxRy, k0, M);
      uint32_t bits[kNL] = {};
      for (int s = 0; s < ball::kSampleCount; ++s) {
        VD x, y, z;
        rotate_sample(M, s, &x, &y, &z);
        for (int l = 0; l < kNL; ++l) {
          const bool w = ctx.texture ? ball::texture_white_exact(*ctx.texture, x[l], y[l], z[l])
                         : ctx.exact_only
                             ? ball::procedural_white_exact(*ctx.procedural, x[l], y[l], z[l])
                             : ball::procedural_white_fast(*ctx.procedural, x[l], y[l], z[l]);
          bits[l] = (bits[l] << 1) | (w ? 1u : 0u);
        }
      }
      for (int l = 0; l < kNL; ++l) out[k0 + l] = bits[l];
    }
  }

  // Texture: approximate cell, exact rule near a cell edge.
  static void row_texture(const ball::RowContext& ctx, const double RxRy[9], uint32_t* out) {
    const ball::TextureSurface& t = *ctx.texture;
    const double W = t.width, H = t.height;
    const uint8_t* white = t.white.data();
    for (int32_t k0 = 0; k0 < ctx.nc_padded; k0 += kNL) {
      VD M[9];
      block_matrix(ctx, RxRy, k0, M);
      uint32_t bits[kNL] = {};
      VL near = VL{};  // some sample near a cell edge or a pole (see RowContext::near_edge)
      for (int s = 0; s < ball::kSampleCount; ++s) {
        VD x, y, z;
        rotate_sample(M, s, &x, &y, &z);
        const VD r2 = x * x + z * z;
        const VD lon = atan2_approx(x, z);
        const VD lat = atan2_approx<true>(y, S::ball_sqrt(r2)) + M_PI / 2;
        VL unsure = r2 < ball::kPoleR2 ? ~VL{} : VL{};
        const VD col = cell((lon + M_PI) * ctx.col_scale, ctx.col_margin, &unsure);
        const VD row = cell(lat * ctx.row_scale, ctx.row_margin, &unsure);
        // col, row are integers in [0, 2^30) unless unsure; W or H itself means t within the
        // margin of it (never here); both excluded anyway so that no read can leave the texture.
        unsure |= (col < 0) | (col >= W) | (row < 0) | (row >= H);
        near |= unsure;
        const VD idx = row * W + col;  // exact: < 2^48
        int64_t any = 0;
        for (int l = 0; l < kNL; ++l) any |= unsure[l];
        if (__builtin_expect(any == 0, 1)) {
          for (int l = 0; l < kNL; ++l)
            bits[l] = (bits[l] << 1) | white[static_cast<size_t>(idx[l])];
        } else {
          for (int l = 0; l < kNL; ++l) {
            const bool w = unsure[l] ? ball::texture_white_exact(t, x[l], y[l], z[l])
                                     : white[static_cast<size_t>(idx[l])] != 0;
            bits[l] = (bits[l] << 1) | (w ? 1u : 0u);
          }
        }
      }
      for (int l = 0; l < kNL; ++l) out[k0 + l] = bits[l];
      if (ctx.near_edge)
        for (int l = 0; l < kNL; ++l) ctx.near_edge[k0 + l] = near[l] != 0;
    }
  }

  // The row of patterns (ball::BallRowFn).
  static void run(const ball::RowContext& ctx, const double RxRy[9], uint32_t* out) {
    if (ctx.texture && !ctx.exact_only) row_texture(ctx, RxRy, out);
    else row_per_sample(ctx, RxRy, out);
  }
};

}  // namespace ball
}  // namespace rvk

#endif  // RVK_KERNELS_BALL_ROW_KERNEL_H
