// Portable reference of the SPEC §7 contour response: per centre, per point, v = gx nx + gy ny,
// R += floor(v^2 / 65536); pixels outside the plane contribute 0.
#include "kernels/common/ball_fit.h"

namespace rvk {
namespace portable {

namespace {

void fit_row(const CnsView& cns, const FitPoint* pts, int32_t K, int32_t cx, int32_t cy, int32_t n,
             uint32_t* R) {
  for (int32_t i = 0; i < n; ++i) R[i] = 0;
  for (int32_t k = 0; k < K; ++k) {
    const int64_t y = static_cast<int64_t>(cy) + pts[k].oy;
    if (y < 0 || y >= cns.height) continue;
    const uint8_t* rowp = cns.data + y * cns.stride;
    const int32_t nx = pts[k].nx, ny = pts[k].ny;
    const int64_t xb = static_cast<int64_t>(cx) + pts[k].ox;
    for (int32_t i = 0; i < n; ++i) {
      const int64_t x = xb + i;
      if (x < 0 || x >= cns.width) continue;
      const int32_t gx = rowp[2 * x] - 128, gy = rowp[2 * x + 1] - 128;
      const int32_t v = gx * nx + gy * ny;
      R[i] += static_cast<uint32_t>(v * v) >> 16;
    }
  }
}

}  // namespace

void fit_rows(const CnsView& cns, const FitPoint* pts, int32_t K, int32_t cx, int32_t cy, int32_t n,
              int32_t m, uint32_t* R) {
  for (int32_t j = 0; j < m; ++j)
    fit_row(cns, pts, K, cx, cy + j, n, R + static_cast<int64_t>(j) * n);
}

}  // namespace portable
}  // namespace rvk
