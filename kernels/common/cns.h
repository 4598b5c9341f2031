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
  // Input bytes [x0-1, max(x1+1, read_end)) of each row may be read (the frame function passes
  // the frame width: a rectangle's last block then loads straight from the frame instead of
  // being staged through the stack). 0: exactly [x0-1, x1+1).
  int32_t read_end = 0;
};

// One output row y (1 <= y <= H-2): r0, r1, r2 are input rows y-1, y, y+1 (pixel 0 of each);
// computes the interior output pixels x in [x0, x1), 1 <= x0 <= x1 <= W-1, into dst (pixel 0
// of the output row, 2 bytes per pixel). Reads only bytes [x0-1, max(x1+1, p.read_end)) of
// each input row and writes exactly bytes [2*x0, 2*x1) of dst. Borders are the frame
// function's business.
using CnsRowFn = void (*)(const uint8_t* r0, const uint8_t* r1, const uint8_t* r2, int32_t x0,
                          int32_t x1, const CnsRowParams& p, uint8_t* dst);

RVK_DECLARE_ALL_ISAS(void cns_row(const uint8_t* r0, const uint8_t* r1, const uint8_t* r2,
                                  int32_t x0, int32_t x1, const CnsRowParams& p, uint8_t* dst))

// Output rows y in [y0, y1) (1 <= y0 <= y1 <= H-1), interior pixels [x0, x1) as cns_row, of the
// frame whose input row y starts at src + y * src_stride and output row y at dst + y *
// dst_stride (pixel 0 of each). Reads bytes [x0-1, max(x1+1, p.read_end)) of input rows y0-1
// ... y1 and writes exactly bytes [2*x0, 2*x1) of output rows y0 ... y1-1. The SIMD paths keep
// per-row intermediate sums across rows (cns_kernel.h); the result is cns_row's, row by row.
using CnsRowsFn = void (*)(const uint8_t* src, int64_t src_stride, int32_t y0, int32_t y1,
                           int32_t x0, int32_t x1, const CnsRowParams& p, uint8_t* dst,
                           int64_t dst_stride);

RVK_DECLARE_ALL_ISAS(void cns_rows(const uint8_t* src, int64_t src_stride, int32_t y0, int32_t y1,
                                   int32_t x0, int32_t x1, const CnsRowParams& p, uint8_t* dst,
                                   int64_t dst_stride))

// cns_rows from a one-row kernel (the paths whose rows are independent). In an unnamed
// namespace, as cns_math::g: each object compiled with its own ISA flags keeps its own copy.
namespace {
inline void cns_rows_by_row(CnsRowFn row, const uint8_t* src, int64_t src_stride, int32_t y0,
                            int32_t y1, int32_t x0, int32_t x1, const CnsRowParams& p, uint8_t* dst,
                            int64_t dst_stride) {
  for (int32_t y = y0; y < y1; ++y) {
    const uint8_t* r1 = src + y * src_stride;
    row(r1 - src_stride, r1, r1 + src_stride, x0, x1, p, dst + y * dst_stride);
  }
}
}  // namespace

// Test hook: g(s[i], v[i]) for i < n, n a multiple of 16 (the x86 paths stage a partial block
// of their own width, AVX-512's 32), |s| <= 1020, 2 s^2 <= v <= kMaxV (every pair the sums give: V - bias >= 2 sx^2 and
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
namespace {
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
}  // namespace

// The x86 SIMD paths (ssse3, avx2, avx512; kernels/common/cns_kernel.h) compute the sums
// separably and g in float, then correct g exactly where the float could be on the wrong side
// of a rounding boundary.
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
// g, with J fraction bits (G<J> below: J = 8 on SSSE3, J = 11 on AVX2 and AVX-512), per pixel for both
// s = sx and s = sy (one 32-bit lane per pixel):
//   vf = float(max(v, 1));  y0 = rsqrt_approx(vf);  y1 = y0 * (3 - vf * y0 * y0)  (one
//   Newton step without its 1/2, folded into kRScale);  f = y1 * kRScale (~ 2^(J-22) sqrt(32768/v))
//   P = float(|s|) * f;  u = bits(P + kMagic) - bits(2.0f)  (kMagic = 2 + 2^(J-23): the add
//   rounds to the float grid of [2, 4), steps of 2^-22, so u = round_to_nearest_even(2^22 P) +
//   2^(J-1) in the low mantissa bits; no conversion instruction, no saturation)
//   m = u >> J;  ambiguous = (u & (2^J - 1)) == 0
//   if ambiguous and (131072*s^2 - (2m-1)^2 * v) mod 2^32, read as int32, is < 0:  m -= 1
//   g = v == 0 ? 0 : sign(s) * min(m, 127)    (the min is the int16 -> int8 saturation)
// y is converted from the lane's high half as it stands, float(|sy| * 2^16), and added to
// kMagicY of [2^17, 2^18): scaling by 2^16 commutes with the rounding of the product, so its
// mantissa holds u_y exactly as x's holds u_x (exponent bits 0x48 in the top byte). The
// exponent bits of 2.0f are 0x4000 in the high half and none below bit 30, so
//  * J = 8 (SSSE3): u_x and u_y share the pixel's lane as u_x + u_y * 2^16 (m in bytes 1 and 3):
//    kMagicY has 0xC000 more steps, and the y bits shifted up by 16 add (0xC000 + u_y) * 2^16
//    to the x bits' high half 0x4000: 0x4000 + 0xC000 = 2^16 wraps away, leaving u_y;
//  * J = 11 (AVX2, AVX-512): x bits >> 11 is m_x in the low half (bit 30 lands on bit 19), y bits
//    << 5 has m_y alone in the high half and frac_y << 5 alone in the low half (AVX-512 tests
//    the fractions, the low J bits of each float's bits, into opmasks instead).
//
// Why this is exact. Let t = |s| sqrt(32768/v), k = floor(t + 1/2) (the SPEC's k before the
// clamp) and t' = 2^(22-J) P the value the float arithmetic represents. rsqrtps has |relative
// error| <= 1.5 * 2^-12 on every x86 CPU (Intel SDM; AMD meets the same bound; AVX-512's
// vrsqrt14ps, used on that path, is within 2^-14), so after the Newton step the relative
// error is <= 1.5 * (1.5 * 2^-12)^2 ~ 2.0e-7; float(v) (v < 2^25) and
// the five float multiplies and subtraction < 6e-7 (P included). t <= 128 (V - bias >= 2 s^2 by
// the Parseval form above), so |t' - t| = e < 1e-4. The magic add is exact but for its
// rounding to the grid: P + kMagic is in [2, 4) (2^22 P <= 2^(J+7) + 1), so u = round(X),
// X = 2^J (t' + 1/2), |u - X| <= 1/2 (ties either way), and u < 2^(J+7) + 2^J (< 2^16 for
// J = 8, < 2^19 for J = 11: the layouts above hold). Likewise for y in [2^17, 2^18).
//  * not ambiguous, u in [2^J m + 1, 2^J (m+1) - 1]: t' + 1/2 in [m + 2^-(J+1), m + 1 -
//    2^-(J+1)], so t + 1/2 in (m, m + 1) as e < 2^-12 <= 2^-(J+1): k = m.
//  * ambiguous, u = 2^J m: t + 1/2 in (m - 2^-(J+1) - e, m + 2^-(J+1) + e): k is m or m - 1,
//    and k = m iff (2m-1)^2 v <= 131072 s^2, i.e. iff R = 131072 s^2 - (2m-1)^2 v >= 0. There
//    |2t - (2m-1)| < 2^-8 + 2e < 0.0042 and 2t + 2m - 1 < 512, so |R| = v * |2t-(2m-1)| *
//    (2t+2m-1) < 2.1e7 * 0.0042 * 512 < 4.6e7 < 2^31: the wrapped 32-bit difference has the
//    right sign. m >= 1 there (u >= 2^(J-1)), so (2m-1)^2 <= 255^2 < 2^16 and m - 1 >= 0
//    leaves the lane's other half alone.
//  * m = 128 (t >= 127.5 - 2^-(J+1) - e) gives k >= 127 either way: the saturation makes it 127.
// tests/cns_exact_test.cc sweeps every |s| against every v from 2 s^2 to 2 s^2 + 2^16 and
// every v within 3 of each rounding boundary v = 131072 s^2 / (2k-1)^2 for every ISA, and runs
// this scheme in scalar (both J) with y0 at both ends (and inside) of the rsqrt error bound.
template <int J>
struct G {
  static_assert(J == 8 || J == 11, "the two lane layouts above");
  static constexpr int kJ = J;
  // sqrt(32768)/2 * 2^(J-22)
  static constexpr float kRScale = 0.5f * 181.01933598375617f / (1 << (22 - J));
  static constexpr float kMagic = 2.0f + 1.0f / (1 << (23 - J));
  // y is converted as float(|sy| * 2^16) (no shift), so its grid is that of [2^17, 2^18);
  // J = 8 adds 0xC000 for the lane sharing
  static constexpr float kMagicY = 131072.0f + ((1 << (J - 1)) + (J == 8 ? 0xC000 : 0)) / 64.0f;
  static constexpr int32_t kExpBits = 0x40000000;   // bits(2.0f)
  static constexpr int32_t kExpBitsY = 0x48000000;  // bits(131072.0f)
  static constexpr int32_t kFracMask = (1 << J) - 1;
};

// The SIMD row kernels work on chunks of this many output pixels (column transforms of the
// chunk in a stack buffer, then the horizontal pass); a multiple of every vector width.
constexpr int32_t kSimdChunk = 256;

}  // namespace cns_math
}  // namespace rvk

#endif  // RVK_KERNELS_COMMON_CNS_H
