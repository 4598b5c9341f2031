// SPEC §7 search and refinement, written once over a contour family (included by ball_fit.h).
// Compiled wherever it is instantiated: only in baseline files (kernels/api, kernels/common).
#ifndef RVK_KERNELS_COMMON_BALL_FIT_SEARCH_INC
#define RVK_KERNELS_COMMON_BALL_FIT_SEARCH_INC

namespace rvk {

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

#endif  // RVK_KERNELS_COMMON_BALL_FIT_SEARCH_INC
