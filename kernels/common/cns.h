// The contrast-normalised Sobel family (SPEC §3): the row-kernel signature every ISA implements,
// the exact scalar math of the portable path, and the constants of the SIMD float-candidate +
// exact-correction scheme (the argument that makes it exact is written out below).
#ifndef RVK_KERNELS_COMMON_CNS_H
#define RVK_KERNELS_COMMON_CNS_H

#include <cmath>
#include <cstdint>

#include "kernels/dispatch/dispatch.h"

namespace rvk {

// Parameters as the row kernels see them (validated by the ABI layer).
struct CnsRowParams {
  int32_t bias;  // 256 * min_contrast^2, min_contrast in [0, 255]
};

// One output row y (1 <= y <= H-2): r0, r1, r2 are input rows y-1, y, y+1 (pixel 0 of each);
// computes the interior output pixels x in [x0, x1), 1 <= x0 <= x1 <= W-1, into dst (pixel 0
// of the output row, 2 bytes per pixel). Reads exactly bytes [x0-1, x1+1) of each input row and
// writes exactly bytes [2*x0, 2*x1) of dst. Borders are the frame function's business.
using CnsRowFn = void (*)(const uint8_t* r0, const uint8_t* r1, const uint8_t* r2, int32_t x0,
                          int32_t x1, const CnsRowParams& p, uint8_t* dst);

RVK_DECLARE_ALL_ISAS(void cns_row(const uint8_t* r0, const uint8_t* r1, const uint8_t* r2,
                                  int32_t x0, int32_t x1, const CnsRowParams& p, uint8_t* dst))

// Test hook: g(s[i], v[i]) for i < n, n a multiple of 16 (whole vectors of every ISA, so no
// tail), |s| <= 1020, 0 <= v <= kCnsMaxV. The SIMD paths run exactly the code the row kernel
// runs on (sx or sy, V), so the (s, V) domain can be swept directly.
RVK_DECLARE_ALL_ISAS(void cns_g_values(const int16_t* s, const int32_t* v, int32_t n, int8_t* g))

namespace cns_math {

constexpr int32_t kMaxS = 1020;  // |sx|, |sy| <= 4 * 255
// V = 16*S2 - S1^2 + bias: 16*S2 - S1^2 = 256 * (weighted variance) <= 256 * 255^2 / 4, and
// bias <= 256 * 255^2, so V <= 20 808 000 < 2^25 (int32, and exact 16-bit halves below).
constexpr int32_t kMaxV = 4161600 + 256 * 255 * 255;

// SPEC §3 g(s), exactly: 0 if v == 0, else sign(s) * min(127, k), k the largest integer >= 0
// with k == 0 or (2k-1)^2 * v <= 131072 * s^2. Every product fits int64 ((2k+1)^2 <= 257^2).
inline int g(int s, int32_t v) {
  if (v == 0) return 0;
  const int64_t a = s < 0 ? -s : s;
  const int64_t rhs = 131072 * a * a;
  int64_t k = static_cast<int64_t>(static_cast<double>(a) * std::sqrt(32768.0 / v) + 0.5);
  if (k > 128) k = 128;
  while (k > 0 && (2 * k - 1) * (2 * k - 1) * static_cast<int64_t>(v) > rhs) --k;
  while (k < 128 && (2 * k + 1) * (2 * k + 1) * static_cast<int64_t>(v) <= rhs) ++k;
  if (k > 127) k = 127;
  return static_cast<int>(s < 0 ? -k : k);
}

// The SIMD paths (ssse3, avx2) compute g in float and then correct it exactly:
//
//   vf = float(max(v, 1));  y0 = rsqrt_approx(vf);  y1 = y0 * (3 - vf * y0 * y0)  (one
//   Newton step without its 1/2, folded into kRScale);  r = y1 * kRScale;
//   u  = trunc(float(|s|) * r + kUBias)      (u ~ (t + 1/2 + 2^-J) * 2^J, t = |s|*sqrt(32768/v))
//   m  = u >> J;  ambiguous = (u & (2^J - 2)) == 0  (t + 1/2 + 2^-J lies in [m, m + 2^(1-J)))
//   if ambiguous and (131072*s^2 - (2m-1)^2 * v) mod 2^32, read as int32, is < 0:  m -= 1
//   g = v == 0 ? 0 : sign(s) * min(m, 127)
//
// Why this is exact. Let k = floor(t + 1/2) (the SPEC's k before the clamp) and e the absolute
// error of the float t. rsqrtps has |relative error| <= 1.5 * 2^-12 on every x86 CPU (Intel
// SDM; AMD meets the same bound), so after the Newton step the relative error is <= 1.5 *
// (1.5 * 2^-12)^2 ~ 2.0e-7; float(v) (v < 2^25), the five float operations and the rounded
// constant add < 4e-7. For t < 130 (the only range where the result is not clamped anyway)
// e < 1e-4 < 2^-J = 2.4e-4 (J = 12; the final add rounds by < 8e-6 more). Hence:
//  * not ambiguous: t + 1/2 + 2^-J in [m + 2^(1-J), m + 1), so t + 1/2 in (m, m + 1): k = m;
//  * ambiguous: t + 1/2 in (m - 1, m + 1): k is m or m - 1, and k = m iff (2m-1)^2 v <=
//    131072 s^2, i.e. iff R = 131072 s^2 - (2m-1)^2 v >= 0. There |2t - (2m-1)| <=
//    2 * (2^-J + e) < 0.0007 and 2t + 2m - 1 < 512, so |R| = v * |2t-(2m-1)| * (2t+2m-1) <
//    2.1e7 * 0.0007 * 512 < 7.6e6 < 2^31: the wrapped 32-bit difference has the right sign.
//  * m >= 128 (clamped to 128 before the check): k >= m - 1 >= 127, the result is 127 either
//    way, so the clamp may make R meaningless there. m = 0 is never ambiguous (t >= 0 gives
//    u >= 2^(J-1) + 1).
// tests/cns_exact_test.cc sweeps every |s| against every v up to 2^16 and every v within 3 of
// each rounding boundary v = 131072 s^2 / (2k-1)^2 for every ISA, and runs this scheme in
// scalar with y0 at both ends (and inside) of the rsqrt error bound.
constexpr int kJ = 12;  // u < 1020 * sqrt(32768) * 2^12 < 2^30
constexpr float kRScale = 0.5f * 181.01933598375617f * 4096.0f;  // sqrt(32768) / 2 * 2^J
constexpr float kUBias = 2049.0f;                                // (1/2 + 2^-J) * 2^J
constexpr int32_t kAmbMask = (1 << kJ) - 2;

}  // namespace cns_math
}  // namespace rvk

#endif  // RVK_KERNELS_COMMON_CNS_H
