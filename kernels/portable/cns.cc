// Portable reference of the contrast-normalised Sobel (SPEC §3): integer sums per pixel, the
// exact scalar g of kernels/common/cns.h.
#include "kernels/common/cns.h"

namespace rvk {
namespace portable {

void cns_row(const uint8_t* r0, const uint8_t* r1, const uint8_t* r2, int32_t x0, int32_t x1,
             const CnsRowParams& p, uint8_t* dst) {
  for (int32_t x = x0; x < x1; ++x) {
    const int a0 = r0[x - 1], a1 = r0[x], a2 = r0[x + 1];
    const int b0 = r1[x - 1], b1 = r1[x], b2 = r1[x + 1];
    const int c0 = r2[x - 1], c1 = r2[x], c2 = r2[x + 1];
    const int sx = (a2 - a0) + 2 * (b2 - b0) + (c2 - c0);
    const int sy = (c0 - a0) + 2 * (c1 - a1) + (c2 - a2);
    const int s1 = a0 + 2 * a1 + a2 + 2 * (b0 + 2 * b1 + b2) + c0 + 2 * c1 + c2;
    const int s2 = a0 * a0 + 2 * a1 * a1 + a2 * a2 + 2 * (b0 * b0 + 2 * b1 * b1 + b2 * b2) +
                   c0 * c0 + 2 * c1 * c1 + c2 * c2;
    const int32_t v = 16 * s2 - s1 * s1 + p.bias;
    dst[2 * x] = static_cast<uint8_t>(cns_math::g(sx, v) + 128);
    dst[2 * x + 1] = static_cast<uint8_t>(cns_math::g(sy, v) + 128);
  }
}

void cns_rows(const uint8_t* src, int64_t src_stride, int32_t y0, int32_t y1, int32_t x0,
              int32_t x1, const CnsRowParams& p, uint8_t* dst, int64_t dst_stride) {
  cns_rows_by_row(cns_row, src, src_stride, y0, y1, x0, x1, p, dst, dst_stride);
}

void cns_g_values(const int16_t* s, const int32_t* v, int32_t n, int8_t* g) {
  for (int32_t i = 0; i < n; ++i) g[i] = static_cast<int8_t>(cns_math::g(s[i], v[i]));
}

}  // namespace portable
}  // namespace rvk
