// SPEC §7 search and refinement, written once over a contour family (included by ball_fit.h).
// Compiled wherever it is instantiated: only in baseline files (kernels/api, kernels/common).
#ifndef RVK_KERNELS_COMMON_BALL_FIT_SEARCH_INC
#define RVK_KERNELS_COMMON_BALL_FIT_SEARCH_INC

namespace rvk {

template <class ContourFn>
FitOutcome fit_search(const CnsView& cns, FitRowFn row, int32_t x0, int32_t y0, int32_t S,
                      int32_t lo, int32_t hi, int32_t index_min, int32_t index_max,
                      ContourFn&& contour, uint16_t* grid) {
  using namespace fit_math;
  const int32_t n = 2 * S + 1;
  FitPoint pts[kMaxPoints];
  uint32_t R[kMaxRow];
  FitOutcome best{x0 - S, y0 - S, lo, 0, 0, 0, -1};
  int64_t best_d = 1;
  for (int32_t r = lo; r <= hi; ++r) {
    const int32_t K = contour(r, pts);
    const int64_t D = contour_d(pts, K);
    for (int32_t dy = -S; dy <= S; ++dy) {
      row(cns, pts, K, x0 - S, y0 + dy, n, R);
      for (int32_t i = 0; i < n; ++i) {
        const int32_t q = response_q(R[i], D);
        if (grid) *grid++ = static_cast<uint16_t>(q);
        if (q > best.q) {  // strictly greater: ties keep the smallest r, then dy, then dx
          best.q = q;
          best.x = x0 - S + i;
          best.y = y0 + dy;
          best.r = r;
          best_d = D;
        }
      }
    }
  }
  // Refinement: q- and q+ one step below and above on each axis, measured (also outside the
  // window); an index outside [index_min, index_max] gives delta 0.
  const int32_t K = contour(best.r, pts);
  auto q_at = [&](int32_t x, int32_t y) {
    uint32_t v = 0;
    row(cns, pts, K, x, y, 1, &v);
    return response_q(v, best_d);
  };
  const int32_t dx = refine_delta(q_at(best.x - 1, best.y), best.q, q_at(best.x + 1, best.y));
  const int32_t dy = refine_delta(q_at(best.x, best.y - 1), best.q, q_at(best.x, best.y + 1));
  int32_t dr = 0;
  if (best.r - 1 >= index_min && best.r + 1 <= index_max) {
    auto q_r = [&](int32_t r) {
      const int32_t k = contour(r, pts);
      uint32_t v = 0;
      row(cns, pts, k, best.x, best.y, 1, &v);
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
