// SSSE3 YUV 4:2:2 split (SPEC §1), bit-identical to the portable path. One block is 32 input
// bytes = 16 pixels = 8 pixel pairs; the last partial block is staged through
// stack buffers (the row loop, shared with the AVX2 path, is kernels/common/split_row_loop.inc).
// SSSE3 only (no SSE4.1): no packusdw, pminsd, pblendvb; 16-bit and double-precision SSE2 ops.
//
// Exact math (the same as kernels/avx2/split.cc except where noted): no division and no square
// root at all (divps / sqrtps cost ~37-70 cycles per vector on the NAO's Atom, rcpps / rsqrtps
// a few):
//  * Q = floor(sqrt(524288 r)) per pair (saturation plane only): q0 = trunc(z), z = 512 sqrt(2r)
//    by rsqrtps and one Newton step (saturation_root): rsqrtps' relative error is at most
//    1.5 * 2^-12 (Intel and AMD manuals), the exact Newton step leaves below 2.1e-7, its four
//    float roundings add below 4 * 2^-24: z is within 4.5e-7 * 131072 < 0.06 of the real root,
//    so q0 is within 1 of Q; the integer residual e = (2r << 18) - q0^2, computed mod 2^32
//    (its true value is within +-2^19), moves q0 to Q. r = 0: rsqrt(0) = inf, 0 * inf = NaN,
//    masked to q0 = 0.
//  * saturation = min(255, floor(x)), x = (Q + Y) / 2Y = Q/2 / Y + 1/2 (kernels/common/split.h),
//    as trunc(fl(Q/2 * rcp_nr(Y)) + (1/2 + 2^-10)): Q/2 is exact, rcp_nr's relative error is
//    below 5.3 * 2^-24 (simd.h), the product adds one rounding, so for x <= 257 the quotient is
//    within 6.3 * 2^-24 * 256.5 < 9.7e-5 of Q/2Y; the sum (< 512) rounds by at most 2^-15:
//    x'' lies in [x + 8.5e-4, x + 1.2e-3]. A non-integer x (denominator 2Y <= 510) is at least
//    1/510 = 1.96e-3 below the next integer, so trunc(x'') = floor(x); x > 257 gives x'' > 256,
//    which saturates to 255 like floor(x). Y = 0: rcp_nr(0) = 0 * inf = NaN, converted to
//    INT32_MIN, which the saturating pack turns into 0.
//  * hue: with x = u, y = v, atan2(y, x) = atan(y / x) (+ 180 degrees if x < 0) where |y| <= |x|,
//    and +-90 degrees - atan(x / y) (+ for y > 0) where |y| > |x| ("steep"): hue =
//    trunc(base + K atan(num / den)) & 255, K = 128/pi, |num / den| <= 1, base = 256.5 plus 0,
//    128, 64 or 192 (positive: trunc = floor; the 0.5 rounds). atan by a degree-11 odd polynomial
//    in float (Horner). Error budget in hue units: approximation below 6.8e-5 on [-1, 1]; the
//    quotient's relative error (num * rcp_nr(den): < 6.3 * 2^-24;
//    the AVX2 path's vdivps: 2^-24) moves atan by at most 40.75 * 6.3 * 2^-24 < 1.6e-5; the
//    polynomial's float evaluation adds below 1e-5 and the sum with base (< 512) at most
//    2^-16 < 1.6e-5. An emulation of this float sequence over all 65536 (u, v), with the
//    quotient perturbed by +-4e-7, stays below 9.3e-5 in total. No exact value lies within
//    2.0e-4 of a half-integer (SPEC §1; tests/split_exact_test.cc), so the hue is exact.
//    (0, 0): den = 0 makes the quotient NaN, converted to INT32_MIN, whose low byte is 0, the
//    hue of (0, 0).
//  * class: coloured iff s >= T. With the saturation plane at hand, a byte compare. Without it,
//    per pair W = min(65025, floor(524288 r / (2T - 1)^2)) in double with a rounded-up factor
//    (exact: split_math::colour_w_factor), and per pixel the exact 16-bit test Y^2 - 1 >= W
//    (mod 2^16) for "uncoloured": Y >= 1 and Y^2 > W, or Y = 0 (65535 >= every W).
//  * field without the hue plane: which side of the range's two boundaries (u, v) lies on, as
//    exact integer cross products with split_math::kHueBoundary (one pmaddwd each; see
//    field_mask).
#include "kernels/common/split.h"

#include <cstring>

#include "kernels/ssse3/simd.h"

namespace rvk {
namespace ssse3 {
namespace {

using namespace simd;

constexpr int kBlockBytes = 32;  // input bytes per block (16 pixels)

// atan(a) * 128/pi ~= a * P(a^2) on [0, 1], P's coefficients from the constant term up (the
// same numbers as in kernels/avx2/split.cc). Found by an iteratively reweighted least-squares
// fit (towards minimax) of a * P(a^2) to atan on Chebyshev nodes of [0, 1], rounded to float:
// approximation error below 6.8e-5 units on [0, 1] (see the top comment for the whole budget).
constexpr int kAtanTerms = 6;
constexpr float kAtanPoly[kAtanTerms] = {40.74273681640625f,  -13.55227279663086f,
                                         7.8855438232421875f, -4.7436394691467285f,
                                         2.1450438499450684f, -0.47747957706451416f};

// pshufb masks for 16 input bytes (4 pairs; applied to each 128-bit lane), per format.
// 0x80 (-128) bytes give zero.
struct alignas(16) Masks {
  int8_t y[16];       // Y of pixels 0-7 into bytes 0-7
  int8_t uv[16];      // (U, V) of pairs 0-3 as zero-extended 16-bit pairs
  int8_t y32_lo[16];  // Y of pixels 0-3 as zero-extended 32-bit lanes
  int8_t y32_hi[16];  // Y of pixels 4-7 likewise
};

// iy0, iu, iy1, iv: byte positions of Y0, U, Y1, V inside a 4-byte pair.
constexpr Masks make_masks(int iy0, int iu, int iy1, int iv) {
  Masks m{};
  for (int i = 0; i < 16; ++i) m.y[i] = m.uv[i] = m.y32_lo[i] = m.y32_hi[i] = -128;
  for (int px = 0; px < 8; ++px) {
    const int at = 4 * (px / 2) + ((px & 1) ? iy1 : iy0);
    m.y[px] = static_cast<int8_t>(at);
    if (px < 4)
      m.y32_lo[4 * px] = static_cast<int8_t>(at);
    else
      m.y32_hi[4 * (px - 4)] = static_cast<int8_t>(at);
  }
  for (int k = 0; k < 4; ++k) {
    m.uv[4 * k] = static_cast<int8_t>(4 * k + iu);
    m.uv[4 * k + 2] = static_cast<int8_t>(4 * k + iv);
  }
  return m;
}

constexpr Masks kYuyvMasks = make_masks(0, 1, 2, 3);
constexpr Masks kUyvyMasks = make_masks(1, 0, 3, 2);

// Bytes 0-7 each twice: per-pair bytes to the two pixels of the pair.
alignas(16) constexpr int8_t kDupLo[16] = {0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7};
// The low 16 bits of each 32-bit lane into bytes 0-7.
alignas(16) constexpr int8_t kLo16[16] = {0,    1,    4,    5,    8,    9,    12,   13,
                                          -128, -128, -128, -128, -128, -128, -128, -128};

struct Consts {
  V shuf_y, shuf_uv, shuf_y32_lo, shuf_y32_hi, dup_lo, lo16;
  __m128d w_factor, w_max;  // see colour_w
  V sat_tm1, sat_keep, bw_dm1, bw_keep, hue_min, hue_width;
  V arc_lo, arc_hi, arc_lo_t, arc_hi_t, arc_t;  // see field_mask
};

// The constants of a row; the gray-only path needs nothing but its shuffle.
template <bool kSat, bool kHue, bool kCls>
Consts make_consts(const SplitRowParams& p) {
  const Masks& m = p.format == RVK_FORMAT_YUYV ? kYuyvMasks : kUyvyMasks;
  Consts c{};
  c.shuf_y = load_table(m.y);
  if (!kSat && !kHue && !kCls) return c;
  c.shuf_uv = load_table(m.uv);
  c.shuf_y32_lo = load_table(m.y32_lo);
  c.shuf_y32_hi = load_table(m.y32_hi);
  c.dup_lo = load_table(kDupLo);
  c.lo16 = load_table(kLo16);
  const int t = p.max_non_color_saturation, d = p.black_white_delimiter;
  c.w_factor = _mm_set1_pd(split_math::colour_w_factor(t));
  c.w_max = _mm_set1_pd(65025.0);
  // s < T  <=>  s <= T - 1; T = 0: sat_keep = 0 (nothing uncoloured).
  c.sat_tm1 = _mm_set1_epi8(static_cast<char>(t > 0 ? t - 1 : 0));
  c.sat_keep = _mm_set1_epi8(static_cast<char>(t > 0 ? -1 : 0));
  // Y < D  <=>  Y <= D - 1 (nothing is below D = 0).
  c.bw_dm1 = _mm_set1_epi8(static_cast<char>(d > 0 ? d - 1 : 0));
  c.bw_keep = _mm_set1_epi8(static_cast<char>(d > 0 ? -1 : 0));
  // hue in [min, max], wrapping or not  <=>  (hue - min) mod 256 <= (max - min) mod 256.
  c.hue_min = _mm_set1_epi8(static_cast<char>(p.field_hue_min));
  c.hue_width = _mm_set1_epi8(static_cast<char>((p.field_hue_max - p.field_hue_min) & 255));
  // The field arc runs counter-clockwise from boundary min to boundary max + 1 (width + 1
  // units). Multipliers for pmaddwd on (u, v): cross(lo, P) = C v - S u -> (-S, C);
  // cross(P, hi) = S u - C v -> (S, -C).
  const int16_t* lo = split_math::kHueBoundary[p.field_hue_min];
  const int16_t* hi = split_math::kHueBoundary[(p.field_hue_max + 1) & 255];
  auto pair16 = [](int lo16, int hi16) {
    return _mm_set1_epi32(static_cast<int32_t>((static_cast<uint32_t>(hi16 & 0xFFFF) << 16) |
                                               static_cast<uint32_t>(lo16 & 0xFFFF)));
  };
  c.arc_lo = pair16(-lo[1], lo[0]);
  c.arc_hi = pair16(hi[1], -hi[0]);
  // (u, v) = 0 has hue 0, the hue of (1, 0): its cross products are 0, those of (1, 0) are
  // -S_lo and S_hi; comparing with -1 instead of 0 where those are positive gives (0, 0) the
  // side of (1, 0), and changes nothing else (no other cross product is 0).
  c.arc_lo_t = _mm_set1_epi16(static_cast<int16_t>(-lo[1] > 0 ? -1 : 0));
  c.arc_hi_t = _mm_set1_epi16(static_cast<int16_t>(hi[1] > 0 ? -1 : 0));
  c.arc_t = _mm_set1_epi16(
      static_cast<int16_t>(((p.field_hue_max - p.field_hue_min) & 255) + 1 > 128 ? 0 : -1));
  return c;
}

// Q = floor(sqrt(524288 r)) from r = u^2 + v^2 (int32 lanes).
inline V saturation_root(V r) {
  const V m = _mm_slli_epi32(r, 1);
  // 512 sqrt(m) = 256 t (3 - t y0) with y0 = rsqrt(m), t = m y0 (one Newton step); m = 0 gives
  // NaN (0 * inf), masked to q = 0.
  const F mf = _mm_cvtepi32_ps(m), y0 = _mm_rsqrt_ps(mf), t = _mm_mul_ps(mf, y0);
  const F z = _mm_mul_ps(_mm_mul_ps(t, _mm_set1_ps(256.0f)),
                         _mm_sub_ps(_mm_set1_ps(3.0f), _mm_mul_ps(t, y0)));
  const V q = _mm_andnot_si128(_mm_cmpeq_epi32(m, _mm_setzero_si128()), _mm_cvttps_epi32(z));
  const V e = _mm_sub_epi32(_mm_slli_epi32(m, 18), mullo32(q, q));
  const V too_big = sign_mask32(e);                             // q^2 > 2r * 2^18
  const V too_small = _mm_cmpgt_epi32(e, _mm_add_epi32(q, q));  // (q + 1)^2 <= 2r * 2^18
  return _mm_sub_epi32(_mm_add_epi32(q, too_big), too_small);
}

// floor(Q / 2Y + 1/2) = floor((Q + Y) / 2Y) per pixel from qh = Q / 2 (float, exact) and Y
// (int32 lanes); Y = 0 gives INT32_MIN (see the top comment).
inline V saturation(F qh, V y) {
  const F x = _mm_mul_ps(qh, rcp_nr(_mm_cvtepi32_ps(y)));
  return _mm_cvttps_epi32(_mm_add_ps(x, _mm_set1_ps(0.5f + 0x1p-10f)));
}

// Per pair (int32 lanes) W = min(65025, floor(524288 r / (2T - 1)^2)), exactly (see
// split_math::colour_w_factor); W >= 65025 = 255^2 already makes every Y >= 1 coloured.
inline V colour_w(V r, const Consts& c) {
  auto half = [&c](V x) {  // lanes 0 and 1 of x into lanes 0 and 1
    return _mm_cvttpd_epi32(_mm_min_pd(_mm_mul_pd(_mm_cvtepi32_pd(x), c.w_factor), c.w_max));
  };
  return _mm_unpacklo_epi64(half(r), half(_mm_shuffle_epi32(r, _MM_SHUFFLE(3, 2, 3, 2))));
}

// Per pixel, all ones where the pixel is uncoloured (s < T; T >= 1 assumed, the caller masks
// T = 0): Y^2 - 1 >= W in unsigned 16 bits, which is Y^2 > W for Y >= 1 and always true for
// Y = 0 (65535 >= W). r_a / r_b: pairs 0-3 and 4-7; y: pixels 0-15.
inline V uncoloured_of(V r_a, V r_b, V y, const Consts& c) {
  // W < 2^16: the low 16 bits of each lane are W (no packusdw before SSE4.1).
  const V w = _mm_unpacklo_epi64(_mm_shuffle_epi8(colour_w(r_a, c), c.lo16),
                                 _mm_shuffle_epi8(colour_w(r_b, c), c.lo16));  // pairs 0-7
  const V zero = _mm_setzero_si128(), one = _mm_set1_epi16(1);
  const V y_lo = _mm_unpacklo_epi8(y, zero), y_hi = _mm_unpackhi_epi8(y, zero);
  const V x_lo = _mm_sub_epi16(_mm_mullo_epi16(y_lo, y_lo), one);  // pixels 0-7
  const V x_hi = _mm_sub_epi16(_mm_mullo_epi16(y_hi, y_hi), one);  // pixels 8-15
  return _mm_packs_epi16(ge_u16(x_lo, _mm_unpacklo_epi16(w, w)),
                         ge_u16(x_hi, _mm_unpackhi_epi16(w, w)));
}

// Per pair (int16 lanes, pairs 0-7), all ones if the hue is in the field range, without
// computing the hue: the hues in [min, max] are exactly the directions in the open arc from
// boundary lo (hue min - 1/2) to boundary hi (hue max + 1/2). With A = "(u, v) is less than
// 180 degrees counter-clockwise of lo" (cross(lo, P) > 0) and B = "less than 180 degrees
// clockwise of hi" (cross(P, hi) > 0), the arc is A & B when it spans <= 180 degrees, else
// A | B (the complement of the shorter arc); with A, B = -1 / 0 that is A + B < -1, resp. < 0.
// The cross products are exact integers (kHueBoundary), never 0 but for (0, 0) (see
// make_consts); packing them to 16 bits saturates but keeps their signs.
inline V field_mask(V uv_a, V uv_b, const Consts& c) {
  const V lo = _mm_packs_epi32(_mm_madd_epi16(uv_a, c.arc_lo), _mm_madd_epi16(uv_b, c.arc_lo));
  const V hi = _mm_packs_epi32(_mm_madd_epi16(uv_a, c.arc_hi), _mm_madd_epi16(uv_b, c.arc_hi));
  const V a = _mm_cmpgt_epi16(lo, c.arc_lo_t), b = _mm_cmpgt_epi16(hi, c.arc_hi_t);
  return _mm_cmpgt_epi16(c.arc_t, _mm_add_epi16(a, b));
}

// Hue per pair from (u, v) as int16 pairs in each 32-bit lane, in 0 ... 255: with x = u, y = v,
// atan2(y, x) is atan(y / x) (+ 180 degrees if x < 0) where |y| <= |x|, and +-90 degrees -
// atan(x / y) (+ for y > 0) where |y| > |x| ("steep"); so hue = round(base + K atan(num / den))
// mod 256 with |num / den| <= 1, K = 128/pi, base 0, 128, 64 or 192, plus 256.5 to make the
// sum positive (trunc = floor) and to round. (0, 0): den = 0, rcp_nr(0) = NaN, so the sum is
// NaN, converted to INT32_MIN, whose low byte is 0: the hue of (0, 0).
inline V hue_of(V uv) {
  const V ui = lo16_to_32(uv), vi = hi16_to_32(uv);
  const F x = _mm_cvtepi32_ps(ui), y = _mm_cvtepi32_ps(vi), sign = _mm_set1_ps(-0.0f);
  const F steep = _mm_cmpgt_ps(_mm_andnot_ps(sign, y), _mm_andnot_ps(sign, x));
  const F num = select_ps(steep, _mm_xor_ps(x, sign), y);
  const F den = select_ps(steep, y, x);
  const F q = _mm_mul_ps(num, rcp_nr(den));
  // q * P(q^2) by Horner's scheme; the error budget (top comment) is for this operation order.
  const F t = _mm_mul_ps(q, q);
  F p = _mm_set1_ps(kAtanPoly[kAtanTerms - 1]);
  for (int j = kAtanTerms - 2; j >= 0; --j)
    p = _mm_add_ps(_mm_mul_ps(p, t), _mm_set1_ps(kAtanPoly[j]));
  p = _mm_mul_ps(p, q);
  const F c128 = _mm_set1_ps(128.0f);
  const F base = select_ps(
      steep, _mm_add_ps(_mm_set1_ps(320.5f), _mm_and_ps(_mm_castsi128_ps(sign_mask32(vi)), c128)),
      _mm_add_ps(_mm_set1_ps(256.5f), _mm_and_ps(_mm_castsi128_ps(sign_mask32(ui)), c128)));
  return _mm_and_si128(_mm_cvttps_epi32(_mm_add_ps(base, p)), _mm_set1_epi32(255));
}

struct Out {
  uint8_t* gray;
  uint8_t* cls;
  uint8_t* sat;
  uint8_t* hue;
};

// One block: every requested output of 16 pixels. kSat, kHue, kCls: the saturation, hue and
// class planes are wanted (their pointers are then non-null). With none of them this is the
// gray-only shuffle-and-store.
template <bool kSat, bool kHue, bool kCls>
inline void block(const uint8_t* in, const Consts& c, const Out& o) {
  const V a = load(in), b = load(in + 16);
  const V y = _mm_unpacklo_epi64(_mm_shuffle_epi8(a, c.shuf_y), _mm_shuffle_epi8(b, c.shuf_y));
  // Gray only: gray is non-null (split_row), no test.
  constexpr bool kGrayOnly = !kSat && !kHue && !kCls;
  if (kGrayOnly || o.gray) store(o.gray, y);
  if (kGrayOnly) return;
  const V bias = _mm_set1_epi16(128);
  const V uv_a = _mm_sub_epi16(_mm_shuffle_epi8(a, c.shuf_uv), bias);  // pairs 0-3
  const V uv_b = _mm_sub_epi16(_mm_shuffle_epi8(b, c.shuf_uv), bias);  // pairs 4-7
  V r_a = _mm_setzero_si128(), r_b = r_a;
  if (kSat || kCls) {
    r_a = _mm_madd_epi16(uv_a, uv_a);
    r_b = _mm_madd_epi16(uv_b, uv_b);
  }
  V sat = _mm_setzero_si128();
  if (kSat) {
    const F half = _mm_set1_ps(0.5f);
    const F qh_a = _mm_mul_ps(_mm_cvtepi32_ps(saturation_root(r_a)), half);
    const F qh_b = _mm_mul_ps(_mm_cvtepi32_ps(saturation_root(r_b)), half);
    sat = pack_u8(saturation(_mm_unpacklo_ps(qh_a, qh_a), _mm_shuffle_epi8(a, c.shuf_y32_lo)),
                  saturation(_mm_unpackhi_ps(qh_a, qh_a), _mm_shuffle_epi8(a, c.shuf_y32_hi)),
                  saturation(_mm_unpacklo_ps(qh_b, qh_b), _mm_shuffle_epi8(b, c.shuf_y32_lo)),
                  saturation(_mm_unpackhi_ps(qh_b, qh_b), _mm_shuffle_epi8(b, c.shuf_y32_hi)));
    store(o.sat, sat);
  }
  if (!kHue && !kCls) return;
  // Per pair (pairs 0-7): the hue, or without the hue plane the field mask;
  // then each byte to its two pixels.
  V h;
  if (kHue) {
    const V h16 = _mm_packs_epi32(hue_of(uv_a), hue_of(uv_b));
    h = _mm_shuffle_epi8(_mm_packus_epi16(h16, h16), c.dup_lo);
    store(o.hue, h);
  } else {
    const V f16 = field_mask(uv_a, uv_b, c);
    h = _mm_shuffle_epi8(_mm_packs_epi16(f16, f16), c.dup_lo);
  }
  if (!kCls) return;
  const V uncoloured =
      _mm_and_si128(kSat ? le_u8(sat, c.sat_tm1) : uncoloured_of(r_a, r_b, y, c), c.sat_keep);
  const V black = _mm_and_si128(le_u8(y, c.bw_dm1), c.bw_keep);
  const V field = kHue ? le_u8(_mm_sub_epi8(h, c.hue_min), c.hue_width) : h;
  const V white_black = _mm_sub_epi8(_mm_set1_epi8(RVK_CLASS_WHITE), black);  // 1 or 2
  const V field_none = _mm_and_si128(field, _mm_set1_epi8(RVK_CLASS_FIELD));  // 3 or 0
  store(o.cls, select(uncoloured, white_black, field_none));
}

}  // namespace

#include "kernels/common/split_row_loop.inc"

}  // namespace ssse3
}  // namespace rvk
