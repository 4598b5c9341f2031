// SSSE3 YUV 4:2:2 split (SPEC §1), bit-identical to the portable path. One block is 32 input
// bytes = 16 pixels = 8 pixel pairs; the last partial block is staged through
// stack buffers (the row loop, shared with the AVX2 path, is kernels/common/split_row_loop.inc).
// SSSE3 only (no SSE4.1): no packusdw, pminsd, pblendvb, pinsrd; 16-bit and float SSE2 ops.
//
// Per pair, hue and Q = floor(sqrt(524288 r)) depend on (U, V) alone: they come from the
// per-pair table split_math::kPairTable (exact, generated at compile time; entry = hue << 24 |
// min(Q, 131071) << 7). SSSE3 has no gather: per block eight pextrw, eight scalar loads and six
// unpacks. No division and no square root (divps costs ~37-70 cycles per vector on the NAO's
// Atom, rcpps a few):
//  * hue: the entry's top byte.
//  * saturation = min(255, floor(x)), x = (Q + Y) / 2Y = Q / 2Y + 1/2 (kernels/common/split.h),
//    as trunc(fl(128 Q * rcp_nr(256 Y)) + (1/2 + 2^-10)): 128 Q (the entry masked) and 256 Y (a
//    byte shuffle) are exact floats, rcp_nr's relative error is below 5.3 * 2^-24 (simd.h), the
//    product adds one rounding, so for x <= 257 the quotient is within 6.3 * 2^-24 * 256.5 <
//    9.7e-5 of Q/2Y; the sum (< 512) rounds by at most 2^-15: x'' lies in [x + 8.5e-4,
//    x + 1.2e-3]. A non-integer x (denominator 2Y <= 510) is at least 1/510 = 1.96e-3 below the
//    next integer, so trunc(x'') = floor(x); x > 257 gives x'' > 256, which saturates to 255
//    like floor(x). Y = 0: rcp_nr(0) = 0 * inf = NaN, converted to INT32_MIN, which the
//    saturating pack turns into 0.
//  * class: coloured iff s >= T. With the saturation plane at hand, a byte compare. Without
//    it, for 1 <= T <= 255 and D = 2T - 1: s >= T iff Y >= 1 and ((2T - 1) Y)^2 <= 524288 r,
//    iff Y >= 1 and D Y <= Q (Q is the integer root), iff Y >= 1 and Y <= m, m = min(255,
//    floor(Q / D)) per pair, so "uncoloured" is the byte test Y - 1 >= m (mod 256; Y = 0 wraps
//    to 255 >= every m). m = trunc(min(255, fl(128 Q * c))) with c = colour_m_factor(T) in
//    [1/128D, (1 + 2^-23)/128D] (kernels/common/split.h): an integer Q/D = k gives a product
//    >= k (rounding is monotone, k is a float); a non-integer Q/D is at least 1/D >= 1/509
//    below the next integer k + 1 <= 256, and the product exceeds Q/D by at most 256 * 2^-22 <
//    1/509; Q/D >= 256 gives >= 256, clamped to 255. T = 256: c = 0, m = 0, nothing coloured;
//    T = 0: everything coloured (sat_keep).
//  * field: the hue byte against the range, as in the portable path.
#include "kernels/common/split.h"

#include <cstring>

#include "kernels/ssse3/simd.h"

namespace rvk {
namespace ssse3 {
namespace {

using namespace simd;

constexpr int kBlockBytes = 32;  // input bytes per block (16 pixels)

// pshufb masks for 16 input bytes (4 pairs), per format. 0x80 (-128) bytes give zero.
struct alignas(16) Masks {
  int8_t y[16];         // Y of pixels 0-7 into bytes 0-7
  int8_t idx[16];       // the table index U | V << 8 of pairs 0-3 as 32-bit lanes
  int8_t y256_0[16];    // 256 Y0 of pairs 0-3 as 32-bit lanes (Y0 into byte 1 of each lane)
  int8_t y256_1[16];    // likewise Y1
};

// iy0, iu, iy1, iv: byte positions of Y0, U, Y1, V inside a 4-byte pair.
constexpr Masks make_masks(int iy0, int iu, int iy1, int iv) {
  Masks m{};
  for (int i = 0; i < 16; ++i)
    m.y[i] = m.idx[i] = m.y256_0[i] = m.y256_1[i] = -128;
  for (int px = 0; px < 8; ++px) {
    const int at = 4 * (px / 2) + ((px & 1) ? iy1 : iy0);
    m.y[px] = static_cast<int8_t>(at);
    ((px & 1) ? m.y256_1 : m.y256_0)[4 * (px / 2) + 1] = static_cast<int8_t>(at);
  }
  for (int k = 0; k < 4; ++k) {
    m.idx[4 * k] = static_cast<int8_t>(4 * k + iu);
    m.idx[4 * k + 1] = static_cast<int8_t>(4 * k + iv);
  }
  return m;
}

constexpr Masks kYuyvMasks = make_masks(0, 1, 2, 3);
constexpr Masks kUyvyMasks = make_masks(1, 0, 3, 2);

// Byte b of each 32-bit lane of 4 pairs, twice (to both pixels of the pair), into bytes 0-7
// (lo) or 8-15 (hi): b = 3 is the hue of a table entry, b = 0 a small integer lane.
struct alignas(16) PairBytes {
  int8_t lo[16], hi[16];
};
constexpr PairBytes make_pair_bytes(int b) {
  PairBytes m{};
  for (int i = 0; i < 16; ++i) m.lo[i] = m.hi[i] = -128;
  for (int i = 0; i < 8; ++i) m.lo[i] = m.hi[8 + i] = static_cast<int8_t>(4 * (i / 2) + b);
  return m;
}
constexpr PairBytes kHueBytes = make_pair_bytes(3);
constexpr PairBytes kLowBytes = make_pair_bytes(0);

// Bytes 0-7 and 8-15 interleaved: (pixel 0 of pairs 0-7, pixel 1 of pairs 0-7) to pixel order.
alignas(16) constexpr int8_t kInterleave[16] = {0, 8,  1, 9,  2, 10, 3, 11,
                                                4, 12, 5, 13, 6, 14, 7, 15};

// The constants of a row: the format's masks stay in memory (pshufb reads them as operands),
// so a row sets up only what its parameters decide.
struct Consts {
  const Masks* m;
  F m_factor;  // colour_m_factor(T), see the top comment
  V sat_tm1, sat_keep, bw_dm1, bw_keep, hue_min, hue_width;
};

template <bool kSat, bool kHue, bool kCls>
Consts make_consts(const SplitRowParams& p) {
  Consts c{};
  c.m = p.format == RVK_FORMAT_YUYV ? &kYuyvMasks : &kUyvyMasks;
  if (!kSat && !kHue && !kCls) return c;
  const int t = p.max_non_color_saturation, d = p.black_white_delimiter;
  c.m_factor = _mm_set1_ps(split_math::colour_m_factor(t));
  // s < T  <=>  s <= T - 1; T = 0: sat_keep = 0 (nothing uncoloured).
  c.sat_tm1 = _mm_set1_epi8(static_cast<char>(t > 0 ? t - 1 : 0));
  c.sat_keep = _mm_set1_epi8(static_cast<char>(t > 0 ? -1 : 0));
  // Y < D  <=>  Y <= D - 1 (nothing is below D = 0).
  c.bw_dm1 = _mm_set1_epi8(static_cast<char>(d > 0 ? d - 1 : 0));
  c.bw_keep = _mm_set1_epi8(static_cast<char>(d > 0 ? -1 : 0));
  // hue in [min, max], wrapping or not  <=>  (hue - min) mod 256 <= (max - min) mod 256.
  c.hue_min = _mm_set1_epi8(static_cast<char>(p.field_hue_min));
  c.hue_width = _mm_set1_epi8(static_cast<char>((p.field_hue_max - p.field_hue_min) & 255));
  return c;
}

// The table entries of the four pairs whose indices U | V << 8 are the 32-bit lanes of idx.
inline V lookup(V idx) {
  const uint32_t* t = split_math::kPairTable.e;
  auto at = [t](int i) { return _mm_cvtsi32_si128(static_cast<int>(t[i])); };
  const V e0 = at(_mm_extract_epi16(idx, 0)), e1 = at(_mm_extract_epi16(idx, 2));
  const V e2 = at(_mm_extract_epi16(idx, 4)), e3 = at(_mm_extract_epi16(idx, 6));
  return _mm_unpacklo_epi64(_mm_unpacklo_epi32(e0, e1), _mm_unpacklo_epi32(e2, e3));
}

// floor(Q / 2Y + 1/2) = floor((Q + Y) / 2Y) per pixel from q128 = 128 Q (float, exact) and
// y256 = 256 Y (int32 lanes); Y = 0 gives INT32_MIN (see the top comment).
inline V saturation(F q128, V y256) {
  const F x = _mm_mul_ps(q128, rcp_nr(_mm_cvtepi32_ps(y256)));
  return _mm_cvttps_epi32(_mm_add_ps(x, _mm_set1_ps(0.5f + 0x1p-10f)));
}

// m = min(255, floor(Q / (2T - 1))) per pair from q128 = 128 Q (see the top comment).
inline V colour_m(F q128, const Consts& c) {
  return _mm_cvttps_epi32(_mm_min_ps(_mm_mul_ps(q128, c.m_factor), _mm_set1_ps(255.0f)));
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
  const Masks& m = *c.m;
  const V a = load(in), b = load(in + 16);
  const V shuf_y = load_table(m.y);
  const V y = _mm_unpacklo_epi64(_mm_shuffle_epi8(a, shuf_y), _mm_shuffle_epi8(b, shuf_y));
  // Gray only: gray is non-null (split_row), no test.
  constexpr bool kGrayOnly = !kSat && !kHue && !kCls;
  if (kGrayOnly || o.gray) store(o.gray, y);
  if (kGrayOnly) return;
  // Table entries, pairs 0-3 and 4-7.
  const V idx = load_table(m.idx);
  const V ea = lookup(_mm_shuffle_epi8(a, idx)), eb = lookup(_mm_shuffle_epi8(b, idx));
  // The hue of each pixel (its pair's).
  const V h = _mm_or_si128(_mm_shuffle_epi8(ea, load_table(kHueBytes.lo)),
                           _mm_shuffle_epi8(eb, load_table(kHueBytes.hi)));
  if (kHue) store(o.hue, h);
  if (!kSat && !kCls) return;
  const V q_bits = _mm_set1_epi32(0x00FFFFFF);
  const F qa = _mm_cvtepi32_ps(_mm_and_si128(ea, q_bits));  // 128 Q, pairs 0-3
  const F qb = _mm_cvtepi32_ps(_mm_and_si128(eb, q_bits));  // pairs 4-7
  V uncoloured;
  if (kSat) {
    // Per pair (pairs 0-7) the saturation of its pixel 0 and of its pixel 1, then pixel order.
    const V y0 = load_table(m.y256_0), y1 = load_table(m.y256_1);
    const V s0 = _mm_packs_epi32(saturation(qa, _mm_shuffle_epi8(a, y0)),
                                 saturation(qb, _mm_shuffle_epi8(b, y0)));
    const V s1 = _mm_packs_epi32(saturation(qa, _mm_shuffle_epi8(a, y1)),
                                 saturation(qb, _mm_shuffle_epi8(b, y1)));
    const V sat = _mm_shuffle_epi8(_mm_packus_epi16(s0, s1), load_table(kInterleave));
    store(o.sat, sat);
    if (!kCls) return;
    uncoloured = le_u8(sat, c.sat_tm1);
  } else {
    const V m_px = _mm_or_si128(_mm_shuffle_epi8(colour_m(qa, c), load_table(kLowBytes.lo)),
                                _mm_shuffle_epi8(colour_m(qb, c), load_table(kLowBytes.hi)));
    uncoloured = le_u8(m_px, _mm_sub_epi8(y, _mm_set1_epi8(1)));
  }
  uncoloured = _mm_and_si128(uncoloured, c.sat_keep);
  const V black = _mm_and_si128(le_u8(y, c.bw_dm1), c.bw_keep);
  const V field = le_u8(_mm_sub_epi8(h, c.hue_min), c.hue_width);
  const V white_black = _mm_sub_epi8(_mm_set1_epi8(RVK_CLASS_WHITE), black);  // 1 or 2
  const V field_none = _mm_and_si128(field, _mm_set1_epi8(RVK_CLASS_FIELD));  // 3 or 0
  store(o.cls, select(uncoloured, white_black, field_none));
}

}  // namespace

#include "kernels/common/split_row_loop.inc"

}  // namespace ssse3
}  // namespace rvk
