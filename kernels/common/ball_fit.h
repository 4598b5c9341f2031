// The ball contour fit (SPEC §7): coded contours, the circle contour C(r), the camera-model
// contour, the response row kernel every ISA implements, and the search + refinement written
// once on top of it (kernels/common/ball_fit.cc). Integer arithmetic only in the response: every
// ISA gives the same R, hence the same Q, the same best and the same refinement.
#ifndef RVK_KERNELS_COMMON_BALL_FIT_H
#define RVK_KERNELS_COMMON_BALL_FIT_H

#include <cstdint>

#include "kernels/dispatch/dispatch.h"

namespace rvk {

// One point of a coded contour: integer offset from the centre, normal with |nx| + |ny| <= 128.
struct FitPoint {
  int16_t ox, oy;
  int8_t nx, ny;
};

// A CNS plane (2 bytes per pixel, gx + 128 then gy + 128) as the kernels see it: pixels outside
// [0, width) x [0, height) read as gx = gy = 0.
struct CnsView {
  const uint8_t* data;
  int64_t stride;
  int32_t width;
  int32_t height;
};

// R(p) = sum_k floor(v_k^2 / 65536), v_k = gx(p + o_k) nx_k + gy(p + o_k) ny_k, for the n x m
// centres p = (cx + i, cy + j), i = 0 ... n-1, j = 0 ... m-1, into R[j * n + i] (exactly;
// R <= 4096 K). 1 <= n <= kMaxRow, 1 <= m, n * m <= kMaxBlock, 1 <= K <= kMaxPoints,
// |cx|, |cy| <= kMaxCoord + kMaxWindow + 1. Reads only CNS pixels inside the plane (whole pixels,
// 2 bytes each); the SIMD paths may also read pixels of the plane that no centre needs (lanes
// past n), never a byte outside it.
using FitRowsFn = void (*)(const CnsView& cns, const FitPoint* pts, int32_t K, int32_t cx,
                           int32_t cy, int32_t n, int32_t m, uint32_t* R);

RVK_DECLARE_ALL_ISAS(void fit_rows(const CnsView& cns, const FitPoint* pts, int32_t K, int32_t cx,
                                   int32_t cy, int32_t n, int32_t m, uint32_t* R))

namespace fit_math {

constexpr int32_t kMaxPoints = 4096;  // points per coded contour
constexpr int32_t kMaxRow = 1024;     // centres per row (2 * kMaxWindow + 1 <= it)
constexpr int32_t kMaxBlock = 4096;   // centres per fit_rows call
constexpr int32_t kMaxWindow = 255;   // half-window S
constexpr int32_t kMinRadius = 2, kMaxRadius = 512;
constexpr int32_t kMaxCoord = 1 << 24;  // |candidate centre|

// SPEC §7: T[j] = round(16384 cos(2 pi j / 64)); S[j] = T[(j + 48) mod 64].
extern const int16_t kCos64[64];
inline int32_t cos64(int j) { return kCos64[j & 63]; }
inline int32_t sin64(int j) { return kCos64[(j + 48) & 63]; }

// rnd(a) = sign(a) ((|a| + 8192) >> 14), halves away from zero.
inline int32_t rnd14(int64_t a) {
  return static_cast<int32_t>(a < 0 ? -((-a + 8192) >> 14) : ((a + 8192) >> 14));
}

// K(r) of the circle contour: 16 for r < 6, 32 for r < 12, 64 otherwise.
inline int32_t circle_points(int32_t r) { return r < 6 ? 16 : (r < 12 ? 32 : 64); }

// C(r) into pts (at least 64 entries); returns K(r).
int32_t circle_contour(int32_t r, FitPoint* pts);

// D = sum_k floor((nx^2 + ny^2) / 4).
int64_t contour_d(const FitPoint* pts, int32_t K);

// Q = min(65535, floor(65535 R / D)), D >= 1.
inline int32_t response_q(uint32_t R, int64_t D) {
  const int64_t q = 65535 * static_cast<int64_t>(R) / D;
  return q > 65535 ? 65535 : static_cast<int32_t>(q);
}

// The same Q without a 64-bit division per centre (the search's hot scalar step): q from the
// double product with inv = 1.0 / D (relative error < 2^-51, so q is off by at most one where
// 65535 R / D is within 2^-30 of an integer), then corrected exactly with integer products.
inline int32_t response_q_fast(uint32_t R, int64_t D, double inv) {
  const int64_t num = 65535 * static_cast<int64_t>(R);
  int64_t q = static_cast<int64_t>(static_cast<double>(num) * inv);
  if (q * D > num) --q;
  else if ((q + 1) * D <= num) ++q;
  return q > 65535 ? 65535 : static_cast<int32_t>(q);
}

// delta = round(8 (qm - qp) / den) (halves away from zero) clamped to [-8, 8] if den =
// qm - 2 q0 + qp < 0, else 0.
int32_t refine_delta(int32_t qm, int32_t q0, int32_t qp);

}  // namespace fit_math

// The search of SPEC §7 over a family of contours (one per "radius" index), written once.
// contour(i, pts) fills the contour of index i (returns K); indices run lo ... hi.
struct FitOutcome {
  int32_t x, y, r;        // integer best (r: the index)
  int32_t x16, y16, r16;  // refined, 1/16
  int32_t q;              // Q at the integer best
};

// Writes Q for every (r, dy, dx) into grid (r-major, then dy, then dx; (2S+1)^2 per r) when
// grid is non-null. index_min/index_max: the valid range of indices for the refinement step
// outside [lo, hi] (an index outside it gives delta 0).
template <class ContourFn>
FitOutcome fit_search(const CnsView& cns, FitRowsFn rows, int32_t x0, int32_t y0, int32_t S,
                      int32_t lo, int32_t hi, int32_t index_min, int32_t index_max,
                      ContourFn&& contour, uint16_t* grid);

}  // namespace rvk

#include "kernels/common/ball_fit_search.inc"

#endif  // RVK_KERNELS_COMMON_BALL_FIT_H
