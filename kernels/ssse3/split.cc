// SSSE3 YUV 4:2:2 split (SPEC §1), bit-identical to the portable path. One block is 32 input
// bytes = 16 pixels = 8 pixel pairs; the last partial block is staged through stack buffers.
//
// Exact math (same operation sequence as kernels/avx2/split.cc):
//  * Q = floor(sqrt(524288 r)) per pair: q0 = trunc(512 * sqrtps(2r)) is within 1 of Q (the
//    float root is correctly rounded, 512 * 256 * 2^-24 < 1); the integer residual
//    e = (2r << 18) - q0^2, computed mod 2^32 (its true value is within +-2^19), moves q0 to Q.
//  * saturation = min(255, floor((Q + Y) / 2Y)) (kernels/common/split.h): Q + Y < 2^24 and 2Y
//    are exact floats; a non-integer quotient below 256 is at least 1/510 below the next
//    integer, far more than the division's rounding error (< 256 * 2^-24), so truncating
//    divps is the floor, and a quotient >= 256 stays >= 256. Y = 0 gives NaN/inf, converted
//    to INT32_MIN, which the saturating pack turns into 0.
//  * hue: k = round(atan(min/max) * 128/pi), the polynomial evaluated in float, then the
//    octant, half quadrant and half plane of (u, v) applied in integers (mirror_octant). The
//    float error is below 1.6e-5 units and no exact value lies within 2e-4 of a half-integer
//    (SPEC §1), so k is exact; tests/split_parity_test.cc checks all 65536 (U, V) pairs.
//  * class: coloured iff s >= T; without the saturation plane, iff Y >= 1 and
//    Y <= floor(Q / (2T - 1)) (see colour_limit): one division per pair, not per pixel, and
//    the rest is byte compares. Without the hue plane, "hue in the field range" is an exact
//    test of (u, v) against the two boundary directions of the range (field_of), cheaper than
//    the hue itself.
#include "kernels/common/split.h"

#include <cmath>
#include <cstring>

#include "kernels/ssse3/simd.h"

namespace rvk {
namespace ssse3 {
namespace {

using namespace simd;

constexpr int kBlockBytes = 32;  // input bytes per block (16 pixels)

// atan(a) * 128/pi ~= a * P(a^2) on [0, 1], P's coefficients from the constant term up (the
// same numbers as in kernels/avx2/split.cc). Found by an iteratively reweighted least-squares
// fit (towards minimax) of a * P(a^2) to atan on Chebyshev nodes of [0, 1], rounded to float;
// evaluated in float as in hue_of, the error stays below 1.6e-5 units on [0, 1].
constexpr int kAtanTerms = 7;
constexpr float kAtanPoly[kAtanTerms] = {
    40.743507385253906f, -13.574716567993164f, 8.070429801940918f,  -5.39174747467041f,
    3.244157314300537f,  -1.3691562414169312f, 0.27753642201423645f};

// pshufb masks for 16 input bytes (4 pairs), per format. 0x80 (-128) bytes give zero.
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

// Bytes 0-7 / 8-15 each twice: per-pair bytes to the two pixels of the pair.
alignas(16) constexpr int8_t kDupLo[16] = {0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7};
alignas(16) constexpr int8_t kDupHi[16] = {8,  8,  9,  9,  10, 10, 11, 11,
                                           12, 12, 13, 13, 14, 14, 15, 15};

struct Consts {
  V shuf_y, shuf_uv, shuf_y32_lo, shuf_y32_hi, dup_lo, dup_hi;
  F colour_div;  // 2T - 1 (see colour_limit)
  V sat_tm1, sat_keep, bw_dm1, bw_keep, hue_min, hue_width;
  F lo_cos, lo_sin, hi_cos, hi_sin;  // field arc boundaries (see field_of)
  V wide_arc, zero_hue_field;        // int32 masks: arc > 180 degrees; hue 0 is field
};

// Unit vectors at hue (i - 1/2) * 360/256 degrees, i = 0 ... 255, as floats: the boundaries
// between hue i - 1 and hue i. Computed once (thread-safe static initialisation).
struct HueBoundaries {
  float cos[256], sin[256];
};

const HueBoundaries& hue_boundaries() {
  static const HueBoundaries b = [] {
    HueBoundaries t{};
    for (int i = 0; i < 256; ++i) {
      const double a = (i - 0.5) * M_PI / 128.0;
      t.cos[i] = static_cast<float>(std::cos(a));
      t.sin[i] = static_cast<float>(std::sin(a));
    }
    return t;
  }();
  return b;
}

Consts make_consts(const SplitRowParams& p) {
  const Masks& m = p.format == RVK_FORMAT_YUYV ? kYuyvMasks : kUyvyMasks;
  Consts c;
  c.shuf_y = load_table(m.y);
  c.shuf_uv = load_table(m.uv);
  c.shuf_y32_lo = load_table(m.y32_lo);
  c.shuf_y32_hi = load_table(m.y32_hi);
  c.dup_lo = load_table(kDupLo);
  c.dup_hi = load_table(kDupHi);
  const int t = p.max_non_color_saturation, d = p.black_white_delimiter;
  // T = 256: a divisor so large that the limit is 0 (nothing coloured); T = 0: sat_keep = 0
  // (nothing uncoloured).
  c.colour_div = _mm_set1_ps(t == 256 ? 1073741824.0f : static_cast<float>(t > 0 ? 2 * t - 1 : 1));
  // With the saturation at hand: s < T  <=>  s <= T - 1 (nothing is below T = 0).
  c.sat_tm1 = _mm_set1_epi8(static_cast<char>(t > 0 ? t - 1 : 0));
  c.sat_keep = _mm_set1_epi8(static_cast<char>(t > 0 ? -1 : 0));
  // Y < D  <=>  Y <= D - 1 (nothing is below D = 0).
  c.bw_dm1 = _mm_set1_epi8(static_cast<char>(d > 0 ? d - 1 : 0));
  c.bw_keep = _mm_set1_epi8(static_cast<char>(d > 0 ? -1 : 0));
  // hue in [min, max], wrapping or not  <=>  (hue - min) mod 256 <= (max - min) mod 256.
  c.hue_min = _mm_set1_epi8(static_cast<char>(p.field_hue_min));
  c.hue_width = _mm_set1_epi8(static_cast<char>((p.field_hue_max - p.field_hue_min) & 255));
  // The field arc runs counter-clockwise from boundary min to boundary max + 1; it spans
  // width + 1 hue units.
  const HueBoundaries& hb = hue_boundaries();
  const int lo = p.field_hue_min, hi = (p.field_hue_max + 1) & 255;
  c.lo_cos = _mm_set1_ps(hb.cos[lo]);
  c.lo_sin = _mm_set1_ps(hb.sin[lo]);
  c.hi_cos = _mm_set1_ps(hb.cos[hi]);
  c.hi_sin = _mm_set1_ps(hb.sin[hi]);
  c.wide_arc = _mm_set1_epi32(((p.field_hue_max - p.field_hue_min) & 255) + 1 > 128 ? -1 : 0);
  c.zero_hue_field = _mm_set1_epi32(split_math::hue_in_field(0, p) ? -1 : 0);
  return c;
}

// Q = floor(sqrt(524288 r)) from r = u^2 + v^2 (int32 lanes).
inline V saturation_root(V r) {
  const V m = _mm_slli_epi32(r, 1);
  const V q = _mm_cvttps_epi32(_mm_mul_ps(_mm_sqrt_ps(_mm_cvtepi32_ps(m)), _mm_set1_ps(512.0f)));
  const V e = _mm_sub_epi32(_mm_slli_epi32(m, 18), mullo32(q, q));
  const V too_big = sign_mask32(e);                             // q^2 > 2r * 2^18
  const V too_small = _mm_cmpgt_epi32(e, _mm_add_epi32(q, q));  // (q + 1)^2 <= 2r * 2^18
  return _mm_sub_epi32(_mm_add_epi32(q, too_big), too_small);
}

// floor((Q + Y) / 2Y) per pixel (int32 lanes; Y = 0 gives INT32_MIN, see the top comment).
inline V saturation(V q, V y) {
  return div_trunc(_mm_cvtepi32_ps(_mm_add_epi32(q, y)), _mm_cvtepi32_ps(_mm_add_epi32(y, y)));
}

// Per pair, the largest Y that is still coloured: for 1 <= T <= 255, saturation >= T  <=>
// Y >= 1 and (Q + Y) >= 2YT  <=>  Y >= 1 and Y <= floor(Q / (2T - 1)). The quotient is exact
// like the saturation's (Q < 2^24, 2T - 1 <= 509); values >= 256 saturate to 255 in the pack.
inline V colour_limit(V q, F div) { return div_trunc(_mm_cvtepi32_ps(q), div); }

// Per pair, 255 if the hue is in the field range, else 0, without computing the hue: the hues
// in [min, max] are exactly the directions in the open arc from boundary lo (hue min - 1/2) to
// boundary hi (hue max + 1/2). With A = "(u, v) is less than 180 degrees counter-clockwise of
// lo" (cross(lo, P) > 0) and B = "less than 180 degrees clockwise of hi" (cross(P, hi) > 0),
// the arc is A & B when it spans <= 180 degrees, else A | B (the complement of the shorter
// arc). Exact: no (u, v) != 0 lies within 2e-4 hue units (4.9e-6 rad) of a boundary (SPEC
// §1), so |cross| >= 4.9e-6 |P|, while the float error of the cross products, boundaries
// rounded to float included, is below 4e-7 |P|. u = v = 0 has hue 0.
inline V field_of(V uv, V r, const Consts& c) {
  const F u = _mm_cvtepi32_ps(lo16_to_32(uv)), v = _mm_cvtepi32_ps(hi16_to_32(uv));
  const F cross_lo = _mm_sub_ps(_mm_mul_ps(c.lo_cos, v), _mm_mul_ps(c.lo_sin, u));
  const F cross_hi = _mm_sub_ps(_mm_mul_ps(c.hi_sin, u), _mm_mul_ps(c.hi_cos, v));
  const V a = _mm_castps_si128(_mm_cmpgt_ps(cross_lo, _mm_setzero_ps())),
          b = _mm_castps_si128(_mm_cmpgt_ps(cross_hi, _mm_setzero_ps()));
  const V in_arc = _mm_or_si128(_mm_and_si128(a, b), _mm_and_si128(_mm_or_si128(a, b), c.wide_arc));
  const V zero = _mm_cmpeq_epi32(r, _mm_setzero_si128());
  return _mm_srli_epi32(select(zero, c.zero_hue_field, in_arc), 24);
}

// The hue from k = round(atan(min(|u|, |v|) / max(|u|, |v|)) * 128/pi) in 0 ... 32 and the
// octant masks (all ones: |v| > |u|, u < 0, v < 0). Exactly, mod 256, as the rounding commutes
// with the mirrors (no tie): steep gives 64 - k, then u < 0 gives 128 - that, then v < 0 its
// negation; composed, +-k plus 64 * steep + 128 * (u_neg ^ (steep & (u_neg ^ v_neg))), with
// the sign negative iff an odd number of mirrors apply.
inline V mirror_octant(V k, V steep, V u_neg, V v_neg) {
  const V odd_uv = _mm_xor_si128(u_neg, v_neg);
  const V negate = _mm_xor_si128(steep, odd_uv);
  const V c = _mm_or_si128(
      _mm_and_si128(steep, _mm_set1_epi32(64)),
      _mm_and_si128(_mm_xor_si128(u_neg, _mm_and_si128(steep, odd_uv)), _mm_set1_epi32(128)));
  const V signed_k = _mm_sub_epi32(_mm_xor_si128(k, negate), negate);
  return _mm_and_si128(_mm_add_epi32(signed_k, c), _mm_set1_epi32(255));
}

// Hue per pair from (u, v) as int16 pairs in each 32-bit lane, in 0 ... 255.
inline V hue_of(V uv) {
  const V u = lo16_to_32(uv), v = hi16_to_32(uv);
  const F ax = _mm_cvtepi32_ps(abs32(u)), ay = _mm_cvtepi32_ps(abs32(v));
  // u = v = 0: dividing by 0.5 instead of 0 gives a = 0, k = 0 and no mirror: the hue is 0.
  const F mx = _mm_max_ps(_mm_max_ps(ax, ay), _mm_set1_ps(0.5f));
  const F a = _mm_div_ps(_mm_min_ps(ax, ay), mx);
  // a * P(a^2) by Estrin's scheme (a short dependency chain); the float error bound above is
  // for exactly this operation order.
  const F t = _mm_mul_ps(a, a), t2 = _mm_mul_ps(t, t), t4 = _mm_mul_ps(t2, t2);
  auto lin = [t](float c0, float c1) {
    return _mm_add_ps(_mm_set1_ps(c0), _mm_mul_ps(_mm_set1_ps(c1), t));
  };
  const F e0 = lin(kAtanPoly[0], kAtanPoly[1]), e1 = lin(kAtanPoly[2], kAtanPoly[3]);
  const F e2 = lin(kAtanPoly[4], kAtanPoly[5]);
  const F f0 = _mm_add_ps(e0, _mm_mul_ps(e1, t2));
  const F f1 = _mm_add_ps(e2, _mm_mul_ps(_mm_set1_ps(kAtanPoly[6]), t2));
  const F p = _mm_mul_ps(_mm_add_ps(f0, _mm_mul_ps(f1, t4)), a);
  // p >= 0: trunc = floor.
  const V k = _mm_cvttps_epi32(_mm_add_ps(p, _mm_set1_ps(0.5f)));
  return mirror_octant(k, _mm_castps_si128(_mm_cmpgt_ps(ay, ax)), sign_mask32(u), sign_mask32(v));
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
  if (o.gray) store(o.gray, y);
  if (!kSat && !kHue && !kCls) return;
  const V bias = _mm_set1_epi16(128);
  const V uv_a = _mm_sub_epi16(_mm_shuffle_epi8(a, c.shuf_uv), bias);  // pairs 0-3
  const V uv_b = _mm_sub_epi16(_mm_shuffle_epi8(b, c.shuf_uv), bias);  // pairs 4-7
  V r_a = _mm_setzero_si128(), r_b = r_a, q_a = r_a, q_b = r_a;
  if (kSat || kCls) {
    r_a = _mm_madd_epi16(uv_a, uv_a);
    r_b = _mm_madd_epi16(uv_b, uv_b);
    q_a = saturation_root(r_a);
    q_b = saturation_root(r_b);
  }
  V sat = _mm_setzero_si128();
  if (kSat) {
    sat = pack_u8(saturation(dup_lo32(q_a), _mm_shuffle_epi8(a, c.shuf_y32_lo)),
                  saturation(dup_hi32(q_a), _mm_shuffle_epi8(a, c.shuf_y32_hi)),
                  saturation(dup_lo32(q_b), _mm_shuffle_epi8(b, c.shuf_y32_lo)),
                  saturation(dup_hi32(q_b), _mm_shuffle_epi8(b, c.shuf_y32_hi)));
    store(o.sat, sat);
  }
  if (!kHue && !kCls) return;
  // Per-pair bytes: colour limits of pairs 0-7 (class without saturation), then their
  // hues or, without the hue plane, their field masks; then each byte to its two pixels.
  const V limit = kCls && !kSat ? _mm_packs_epi32(colour_limit(q_a, c.colour_div),
                                                  colour_limit(q_b, c.colour_div))
                                : _mm_setzero_si128();
  const V second = kHue ? _mm_packs_epi32(hue_of(uv_a), hue_of(uv_b))
                        : _mm_packs_epi32(field_of(uv_a, r_a, c), field_of(uv_b, r_b, c));
  const V pairs = _mm_packus_epi16(limit, second);
  const V h = _mm_shuffle_epi8(pairs, c.dup_hi);  // hue, or field mask
  if (kHue) store(o.hue, h);
  if (!kCls) return;
  // Uncoloured: s < T, or without s at hand Y = 0 or Y > limit  <=>  limit <= (Y - 1) mod 256.
  const V uncoloured = _mm_and_si128(
      kSat ? le_u8(sat, c.sat_tm1)
           : le_u8(_mm_shuffle_epi8(pairs, c.dup_lo), _mm_sub_epi8(y, _mm_set1_epi8(1))),
      c.sat_keep);
  const V black = _mm_and_si128(le_u8(y, c.bw_dm1), c.bw_keep);
  const V field = kHue ? le_u8(_mm_sub_epi8(h, c.hue_min), c.hue_width) : h;
  const V white_black = _mm_sub_epi8(_mm_set1_epi8(RVK_CLASS_WHITE), black);  // 1 or 2
  const V field_none = _mm_and_si128(field, _mm_set1_epi8(RVK_CLASS_FIELD));  // 3 or 0
  store(o.cls, select(uncoloured, white_black, field_none));
}

template <bool kSat, bool kHue, bool kCls>
void row(const uint8_t* src, int32_t width, const Consts& c, Out o) {
  const int64_t bytes = 2 * static_cast<int64_t>(width);
  int64_t i = 0;
  for (; i + kBlockBytes <= bytes; i += kBlockBytes) {
    block<kSat, kHue, kCls>(src + i, c, o);
    if (o.gray) o.gray += kBlockBytes / 2;
    if (kCls) o.cls += kBlockBytes / 2;
    if (kSat) o.sat += kBlockBytes / 2;
    if (kHue) o.hue += kBlockBytes / 2;
  }
  if (i == bytes) return;
  // Tail: the same body on a zero-padded copy, then exactly the needed output bytes.
  const size_t rest = static_cast<size_t>(bytes - i), px = rest / 2;
  alignas(16) uint8_t in[kBlockBytes] = {};
  alignas(16) uint8_t tmp[4][kBlockBytes / 2];
  std::memcpy(in, src + i, rest);
  const Out t{o.gray ? tmp[0] : nullptr, o.cls ? tmp[1] : nullptr, o.sat ? tmp[2] : nullptr,
              o.hue ? tmp[3] : nullptr};
  block<kSat, kHue, kCls>(in, c, t);
  if (o.gray) std::memcpy(o.gray, tmp[0], px);
  if (o.cls) std::memcpy(o.cls, tmp[1], px);
  if (o.sat) std::memcpy(o.sat, tmp[2], px);
  if (o.hue) std::memcpy(o.hue, tmp[3], px);
}

}  // namespace

void split_row(const uint8_t* src, int32_t width, const SplitRowParams& p, uint8_t* gray,
               uint8_t* cls, uint8_t* sat, uint8_t* hue) {
  const Consts c = make_consts(p);
  const Out o{gray, cls, sat, hue};
  // The output set is tested once per row; gray only runs nothing but the shuffle-and-store.
  // kHue only when the hue plane is wanted: the class alone tests the field arc directly.
  if (cls && sat)
    return hue ? row<true, true, true>(src, width, c, o) : row<true, false, true>(src, width, c, o);
  if (cls)
    return hue ? row<false, true, true>(src, width, c, o)
               : row<false, false, true>(src, width, c, o);
  if (sat)
    return hue ? row<true, true, false>(src, width, c, o)
               : row<true, false, false>(src, width, c, o);
  if (hue) return row<false, true, false>(src, width, c, o);
  row<false, false, false>(src, width, c, o);
}

}  // namespace ssse3
}  // namespace rvk
