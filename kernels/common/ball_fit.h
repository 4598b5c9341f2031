// The ball contour fit (SPEC §7): coded contours, the circle contour C(r), the camera-model
// contour, the response row kernel every ISA implements (written once over each ISA's primitives
// in kernels/common/ball_fit_kernel.h), and the search + refinement written once on top of it
// (below; instantiated only in baseline files). Integer arithmetic only in the response: every
// ISA gives the same R, hence the same Q, the same best and the same refinement. This header is
// also included by the ISA files: everything non-template in it is constexpr or a declaration
// (no inline function with external linkage that objects built with other flags could share).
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
// (cos64(j) = T[j & 63], sin64(j) = T[(j + 48) & 63] in kernels/common/ball_fit.cc.)
extern const int16_t kCos64[64];

// rnd(a) = sign(a) ((|a| + 8192) >> 14), halves away from zero.
constexpr int32_t rnd14(int64_t a) {
  return static_cast<int32_t>(a < 0 ? -((-a + 8192) >> 14) : ((a + 8192) >> 14));
}

// K(r) of the circle contour: 16 for r < 6, 32 for r < 12, 64 otherwise.
constexpr int32_t circle_points(int32_t r) { return r < 6 ? 16 : (r < 12 ? 32 : 64); }

// C(r) into pts (at least 64 entries); returns K(r).
int32_t circle_contour(int32_t r, FitPoint* pts);

// D = sum_k floor((nx^2 + ny^2) / 4).
int64_t contour_d(const FitPoint* pts, int32_t K);

// Q = min(65535, floor(65535 R / D)), D >= 1.
constexpr int32_t response_q(uint32_t R, int64_t D) {
  const int64_t q = 65535 * static_cast<int64_t>(R) / D;
  return q > 65535 ? 65535 : static_cast<int32_t>(q);
}

// The same Q without a 64-bit division per centre (the search's hot scalar step): q from the
// double product with inv = 1.0 / D (relative error < 2^-51, so q is off by at most one where
// 65535 R / D is within 2^-30 of an integer), then corrected exactly with integer products.
constexpr int32_t response_q_fast(uint32_t R, int64_t D, double inv) {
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
                      ContourFn&& contour, uint16_t* grid) {
  using namespace fit_math;
  const int32_t n = 2 * S + 1;
  FitPoint pts[kMaxPoints];
  uint32_t R[kMaxBlock];
  const int32_t m_call = kMaxBlock / n;  // rows per fit_rows call (>= 4: n <= 1024)
  FitOutcome best{x0 - S, y0 - S, lo, 0, 0, 0, -1};
  int64_t best_d = 1;
  for (int32_t r = lo; r <= hi; ++r) {
    const int32_t K = contour(r, pts);
    const int64_t D = contour_d(pts, K);
    const double inv = 1.0 / static_cast<double>(D);
    for (int32_t dy0 = -S; dy0 <= S; dy0 += m_call) {
      const int32_t m = S - dy0 + 1 < m_call ? S - dy0 + 1 : m_call;
      rows(cns, pts, K, x0 - S, y0 + dy0, n, m, R);
      if (grid) {  // every Q is an output
        const uint32_t* Rt = R;
        for (int32_t dy = dy0; dy < dy0 + m; ++dy)
          for (int32_t i = 0; i < n; ++i) {
            const int32_t q = response_q_fast(*Rt++, D, inv);
            *grid++ = static_cast<uint16_t>(q);
            if (q > best.q) {  // strictly greater: ties keep the smallest r, then dy, then dx
              best = FitOutcome{x0 - S + i, y0 + dy, r, 0, 0, 0, q};
              best_d = D;
            }
          }
        continue;
      }
      // Without the grid: Q is non-decreasing in R (D fixed), so the block's best Q is that of
      // its largest R, and the first centre reaching it is the first with R >= ceil(q D / 65535)
      // (the smallest R whose Q is q): the same winner, no Q per centre.
      uint32_t rmax = 0;
      for (int32_t t = 0; t < n * m; ++t) rmax = R[t] > rmax ? R[t] : rmax;
      const int32_t q = response_q_fast(rmax, D, inv);
      if (q <= best.q) continue;
      const int64_t need = (static_cast<int64_t>(q) * D + 65534) / 65535;
      int32_t t = 0;
      while (static_cast<int64_t>(R[t]) < need) ++t;
      best = FitOutcome{x0 - S + t % n, y0 + dy0 + t / n, r, 0, 0, 0, q};
      best_d = D;
    }
  }
  // Refinement: q- and q+ one step below and above on each axis, measured (also outside the
  // window); an index outside [index_min, index_max] gives delta 0.
  const int32_t K = contour(best.r, pts);
  auto q_at = [&](int32_t x, int32_t y) {
    uint32_t v = 0;
    rows(cns, pts, K, x, y, 1, 1, &v);
    return response_q(v, best_d);
  };
  const int32_t dx = refine_delta(q_at(best.x - 1, best.y), best.q, q_at(best.x + 1, best.y));
  const int32_t dy = refine_delta(q_at(best.x, best.y - 1), best.q, q_at(best.x, best.y + 1));
  int32_t dr = 0;
  if (best.r - 1 >= index_min && best.r + 1 <= index_max) {
    auto q_r = [&](int32_t r) {
      const int32_t k = contour(r, pts);
      uint32_t v = 0;
      rows(cns, pts, k, best.x, best.y, 1, 1, &v);
      return response_q(v, contour_d(pts, k));
    };
    const int32_t qm = q_r(best.r - 1), qp = q_r(best.r + 1);
    dr = refine_delta(qm, best.q, qp);
  }
  best.x16 = 16 * best.x + dx;
  best.y16 = 16 * best.y + dy;
  best.r16 = 16 * best.r + dr;
  return best;
}

}  // namespace rvk

#endif  // RVK_KERNELS_COMMON_BALL_FIT_H
