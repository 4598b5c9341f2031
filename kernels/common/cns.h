// The contrast-normalised Sobel family (SPEC §3): the row-kernel signature every ISA implements,
// the exact scalar math of the portable path, and the separable sums and the float-candidate +
// exact-correction scheme of the SIMD paths (the argument that makes it exact is written out
// below).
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
// tail), |s| <= 1020, 2 s^2 <= v <= kMaxV (every pair the sums give: V - bias >= 2 sx^2 and
// 2 sy^2 by the Parseval form below). The SIMD paths run exactly the code the row kernel runs
// on (sx or sy, V), so the (s, V) domain can be swept directly.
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

// The SIMD paths (ssse3, avx2) compute the sums separably and g in float, then correct g
// exactly where the float could be on the wrong side of a rounding boundary.
//
// Sums. Column transforms of the three input rows u, m, d (per column, 16 bits):
//   v0 = u + 2m + d,  v1 = d - u,  v2 = u - 2m + d,
// then the same three filters across each of them, h0 = (1 2 1), h1 = (-1 0 1), h2 = (1 -2 1):
// p_ij = h_i(v_j) (h_i horizontal, on columns x-1, x, x+1). sx = p10, sy = p01. The functions
// e0 = (1,1,1), e1 = (-1,0,1), e2 = (1,-1,1) are orthogonal under the weights (1,2,1) (norms^2
// 4, 2, 4) and w_i * e_i are exactly h_i, so p_ij = <I, e_i x e_j>_w and, by Parseval,
// 16*S2 - S1^2 = sum over (i,j) != (0,0) of 16 / (|e_i|^2 |e_j|^2) * p_ij^2:
//   V - bias = 2 (sx^2 + p21^2 + sy^2 + p12^2) + p20^2 + p22^2 + p02^2 + (2 p11)^2,
// every p within +-2040 (16 bits), four pmaddwd per 32-bit vector, no cancellation.
//
// g, with 8 fraction bits, per pixel for both s = sx and s = sy (one 32-bit lane per pixel):
//   vf = float(max(v, 1));  y0 = rsqrt_approx(vf);  y1 = y0 * (3 - vf * y0 * y0)  (one
//   Newton step without its 1/2, folded into kRScale);  f = y1 * kRScale  (~ 2^8 sqrt(32768/v));
//   P = float(|s|) * f;  u = bits(P + kMagic) - bits(2^23)  (the add rounds to an integer:
//   u = round_to_nearest_even(P) + 128, no conversion instruction, no saturation)
//   m = u >> 8;  ambiguous = (u & 255) == 0
//   if ambiguous and (131072*s^2 - (2m-1)^2 * v) mod 2^32, read as int32, is < 0:  m -= 1
//   g = v == 0 ? 0 : sign(s) * min(m, 127)    (the min is the int16 -> int8 saturation)
// u_x and u_y of a pixel share its lane as u_x + u_y * 2^16: kMagicY is kMagic + 0xB500, so
// the bits of the y sum shifted up by 16 add (0xB500 + u_y) * 2^16 to the x sum's high half
// 0x4B00 (the exponent of 2^23): 0x4B00 + 0xB500 = 2^16 wraps away, leaving u_y.
//
// Why this is exact. Let t = |s| sqrt(32768/v), k = floor(t + 1/2) (the SPEC's k before the
// clamp) and t' = P / 2^8 the value the float arithmetic represents. rsqrtps has |relative
// error| <= 1.5 * 2^-12 on every x86 CPU (Intel SDM; AMD meets the same bound), so after the
// Newton step the relative error is <= 1.5 * (1.5 * 2^-12)^2 ~ 2.0e-7; float(v) (v < 2^25) and
// the five float multiplies and subtraction < 6e-7 (P included). t <= 128 (V - bias >= 2 s^2 by
// the Parseval form above), so |t' - t| = e < 1e-4. The magic add is exact but for its
// rounding to an integer: P + kMagic < 2^24 (P < 2^15 + 1), where floats are the integers, so
// u = round(P) + 128 = round(X), X = 2^8 (t' + 1/2), |u - X| <= 1/2 (ties either way), and
// u <= 2^15 + 129 < 2^16 (bits 16-22 of the x sum are 0; the y sum's are shifted out).
//  * not ambiguous, u in [256m + 1, 256m + 255]: X in [256m + 1/2, 256m + 255.5], so
//    t + 1/2 in [m + 2^-9 - e, m + 1 - 2^-9 + e], inside (m, m + 1): k = m.
//  * ambiguous, u = 256m: X in [256m - 1/2, 256m + 1/2], t + 1/2 in (m - 2^-9 - e,
//    m + 2^-9 + e): k is m or m - 1, and k = m iff (2m-1)^2 v <= 131072 s^2, i.e. iff
//    R = 131072 s^2 - (2m-1)^2 v >= 0. There |2t - (2m-1)| < 2^-8 + 2e < 0.0042 and
//    2t + 2m - 1 < 512, so |R| = v * |2t-(2m-1)| * (2t+2m-1) < 2.1e7 * 0.0042 * 512 < 4.6e7 <
//    2^31: the wrapped 32-bit difference has the right sign. m >= 1 there (u >= 128), so
//    2m - 1 >= 1, (2m-1)^2 <= 255^2 < 2^16, and m - 1 >= 0 leaves the lane's other half alone.
//  * m = 128 (t >= 127.5 - 2^-9 - e) gives k >= 127 either way: the saturation makes it 127.
// tests/cns_exact_test.cc sweeps every |s| against every v up to 2^16 and every v within 3 of
// each rounding boundary v = 131072 s^2 / (2k-1)^2 for every ISA, and runs this scheme in
// scalar with y0 at both ends (and inside) of the rsqrt error bound.
struct G {
  static constexpr int kJ = 8;                                            // fraction bits of u
  static constexpr float kRScale = 0.5f * 181.01933598375617f * (1 << kJ);  // sqrt(32768)/2 * 2^8
  static constexpr float kMagic = 8388608.0f + 128.0f;                    // 2^23 + 2^7
  static constexpr float kMagicY = kMagic + 46336.0f;                     // + 0xB500
  static constexpr int32_t kExpBits = 0x4B000000;                         // bits(2^23)
};

// The SIMD row kernels work on chunks of this many output pixels (column transforms of the
// chunk in a stack buffer, then the horizontal pass); a multiple of every vector width.
constexpr int32_t kSimdChunk = 256;

}  // namespace cns_math
}  // namespace rvk

#endif  // RVK_KERNELS_COMMON_CNS_H
