// AVX2 YUV 4:2:2 split (SPEC §1), bit-identical to the portable path. One block is 64 input
// bytes = 32 pixels = 16 pixel pairs; the last partial block is staged through
// stack buffers (the row loop, shared with the SSSE3 path, is kernels/common/split_row_loop.inc).
//
// The method and the exactness arguments are those of kernels/ssse3/split.cc (see its top
// comment), with 256-bit vectors: per pair, hue and Q come from split_math::kPairTable, here
// with two vpgatherdd per block; the saturation uses rcp_nr like the SSSE3 path (vdivps, one
// per 8 pixels, made the row divider-bound: about 12 % slower here).
#include "kernels/common/split.h"

#include <cstring>

#include "kernels/avx2/simd.h"

namespace rvk {
namespace avx2 {
namespace {

using namespace simd;

constexpr int kBlockBytes = 64;  // input bytes per block (32 pixels)

// pshufb masks for the 16 input bytes (4 pairs) of each 128-bit lane, per format, stored for
// both lanes (32 bytes) so that vpshufb reads them as memory operands. 0x80 (-128) bytes give
// zero.
struct alignas(32) Masks {
  int8_t y[32];        // Y of pixels 0-7 into bytes 0-7
  int8_t idx[32];      // the table index U | V << 8 of pairs 0-3 as 32-bit lanes
  int8_t y256_0[32];   // 256 Y0 of pairs 0-3 as 32-bit lanes (Y0 into byte 1 of each lane)
  int8_t y256_1[32];   // likewise Y1
};

// iy0, iu, iy1, iv: byte positions of Y0, U, Y1, V inside a 4-byte pair.
constexpr Masks make_masks(int iy0, int iu, int iy1, int iv) {
  Masks m{};
  for (int i = 0; i < 32; ++i) m.y[i] = m.idx[i] = m.y256_0[i] = m.y256_1[i] = -128;
  for (int lane = 0; lane < 32; lane += 16) {
    for (int px = 0; px < 8; ++px) {
      const int at = 4 * (px / 2) + ((px & 1) ? iy1 : iy0);
      m.y[lane + px] = static_cast<int8_t>(at);
      ((px & 1) ? m.y256_1 : m.y256_0)[lane + 4 * (px / 2) + 1] = static_cast<int8_t>(at);
    }
    for (int k = 0; k < 4; ++k) {
      m.idx[lane + 4 * k] = static_cast<int8_t>(4 * k + iu);
      m.idx[lane + 4 * k + 1] = static_cast<int8_t>(4 * k + iv);
    }
  }
  return m;
}

constexpr Masks kYuyvMasks = make_masks(0, 1, 2, 3);
constexpr Masks kUyvyMasks = make_masks(1, 0, 3, 2);

// Byte b of each 32-bit lane of 4 pairs, twice (to both pixels of the pair), into bytes 0-7
// (lo) or 8-15 (hi) of each 128-bit lane: b = 3 is the hue of a table entry, b = 0 a small
// integer lane.
struct alignas(32) PairBytes {
  int8_t lo[32], hi[32];
};
constexpr PairBytes make_pair_bytes(int b) {
  PairBytes m{};
  for (int i = 0; i < 32; ++i) m.lo[i] = m.hi[i] = -128;
  for (int lane = 0; lane < 32; lane += 16)
    for (int i = 0; i < 8; ++i)
      m.lo[lane + i] = m.hi[lane + 8 + i] = static_cast<int8_t>(4 * (i / 2) + b);
  return m;
}
constexpr PairBytes kHueBytes = make_pair_bytes(3);
constexpr PairBytes kLowBytes = make_pair_bytes(0);

// In each 128-bit lane, bytes 0-7 and 8-15 interleaved: (pixel 0 of 8 pairs, pixel 1 of the
// same pairs) to pixel order.
alignas(32) constexpr int8_t kInterleave[32] = {
    0, 8, 1, 9, 2, 10, 3, 11, 4, 12, 5, 13, 6, 14, 7, 15,   // low lane
    0, 8, 1, 9, 2, 10, 3, 11, 4, 12, 5, 13, 6, 14, 7, 15};  // high lane

// The constants of a row: the format's masks stay in memory (vpshufb reads them as
// operands), so a row sets up only what its parameters decide.
struct Consts {
  const Masks* m;
  F m_factor;  // split_math::colour_m_factor(T), see kernels/ssse3/split.cc
  V sat_tm1, sat_keep, bw_dm1, bw_keep, hue_min, hue_width;
};

template <bool kSat, bool kHue, bool kCls>
Consts make_consts(const SplitRowParams& p) {
  Consts c{};
  c.m = p.format == RVK_FORMAT_YUYV ? &kYuyvMasks : &kUyvyMasks;
  if (!kSat && !kHue && !kCls) return c;
  const int t = p.max_non_color_saturation, d = p.black_white_delimiter;
  c.m_factor = _mm256_set1_ps(split_math::colour_m_factor(t));
  // s < T  <=>  s <= T - 1; T = 0: sat_keep = 0 (nothing uncoloured).
  c.sat_tm1 = _mm256_set1_epi8(static_cast<char>(t > 0 ? t - 1 : 0));
  c.sat_keep = _mm256_set1_epi8(static_cast<char>(t > 0 ? -1 : 0));
  // Y < D  <=>  Y <= D - 1 (nothing is below D = 0).
  c.bw_dm1 = _mm256_set1_epi8(static_cast<char>(d > 0 ? d - 1 : 0));
  c.bw_keep = _mm256_set1_epi8(static_cast<char>(d > 0 ? -1 : 0));
  // hue in [min, max], wrapping or not  <=>  (hue - min) mod 256 <= (max - min) mod 256.
  c.hue_min = _mm256_set1_epi8(static_cast<char>(p.field_hue_min));
  c.hue_width = _mm256_set1_epi8(static_cast<char>((p.field_hue_max - p.field_hue_min) & 255));
  return c;
}

// The table entries of the eight pairs whose indices U | V << 8 are the 32-bit lanes of idx.
inline V lookup(V idx) {
  return _mm256_i32gather_epi32(reinterpret_cast<const int*>(split_math::kPairTable.e), idx, 4);
}

// floor(Q / 2Y + 1/2) = floor((Q + Y) / 2Y) per pixel from q128 = 128 Q (float, exact) and
// y256 = 256 Y (int32 lanes); Y = 0 gives INT32_MIN (see kernels/ssse3/split.cc).
inline V saturation(F q128, V y256) {
  const F x = _mm256_mul_ps(q128, rcp_nr(_mm256_cvtepi32_ps(y256)));
  return _mm256_cvttps_epi32(_mm256_add_ps(x, _mm256_set1_ps(0.5f + 0x1p-10f)));
}

// m = min(255, floor(Q / (2T - 1))) per pair from q128 = 128 Q (see kernels/ssse3/split.cc).
inline V colour_m(F q128, const Consts& c) {
  const F x = _mm256_mul_ps(q128, c.m_factor);
  return _mm256_cvttps_epi32(_mm256_min_ps(x, _mm256_set1_ps(255.0f)));
}

struct Out {
  uint8_t* gray;
  uint8_t* cls;
  uint8_t* sat;
  uint8_t* hue;
};

// One block: every requested output of 32 pixels. The 128-bit lanes of a hold input bytes
// 0-15 and 32-47, those of b 16-31 and 48-63, so that every per-lane unpack and pack below
// yields bytes in memory order without a cross-lane permute. kSat, kHue, kCls:
// the saturation, hue and class planes are wanted (their pointers are then non-null). With
// none of them this is the gray-only shuffle-and-store.
template <bool kSat, bool kHue, bool kCls>
inline void block(const uint8_t* in, const Consts& c, const Out& o) {
  const Masks& m = *c.m;
  const V a = load_2x128(in, in + 32), b = load_2x128(in + 16, in + 48);
  const V shuf_y = load_table(m.y);
  const V y = _mm256_unpacklo_epi64(_mm256_shuffle_epi8(a, shuf_y), _mm256_shuffle_epi8(b, shuf_y));
  // Gray only: gray is non-null (split_row), no test.
  constexpr bool kGrayOnly = !kSat && !kHue && !kCls;
  if (kGrayOnly || o.gray) store(o.gray, y);
  if (kGrayOnly) return;
  // Table entries, pairs 0-3 | 8-11 and 4-7 | 12-15.
  const V idx = load_table(m.idx);
  const V ea = lookup(_mm256_shuffle_epi8(a, idx)), eb = lookup(_mm256_shuffle_epi8(b, idx));
  // The hue of each pixel (its pair's).
  const V h = _mm256_or_si256(_mm256_shuffle_epi8(ea, load_table(kHueBytes.lo)),
                              _mm256_shuffle_epi8(eb, load_table(kHueBytes.hi)));
  if (kHue) store(o.hue, h);
  if (!kSat && !kCls) return;
  const V q_bits = _mm256_set1_epi32(0x00FFFFFF);
  const F qa = _mm256_cvtepi32_ps(_mm256_and_si256(ea, q_bits));  // 128 Q
  const F qb = _mm256_cvtepi32_ps(_mm256_and_si256(eb, q_bits));
  V uncoloured;
  if (kSat) {
    // Per pair (pairs 0-7 | 8-15) the saturation of its pixel 0 and of its pixel 1, then
    // pixel order.
    const V y0 = load_table(m.y256_0), y1 = load_table(m.y256_1);
    const V s0 = _mm256_packs_epi32(saturation(qa, _mm256_shuffle_epi8(a, y0)),
                                    saturation(qb, _mm256_shuffle_epi8(b, y0)));
    const V s1 = _mm256_packs_epi32(saturation(qa, _mm256_shuffle_epi8(a, y1)),
                                    saturation(qb, _mm256_shuffle_epi8(b, y1)));
    const V sat = _mm256_shuffle_epi8(_mm256_packus_epi16(s0, s1), load_table(kInterleave));
    store(o.sat, sat);
    if (!kCls) return;
    uncoloured = le_u8(sat, c.sat_tm1);
  } else {
    const V m_px = _mm256_or_si256(_mm256_shuffle_epi8(colour_m(qa, c), load_table(kLowBytes.lo)),
                                   _mm256_shuffle_epi8(colour_m(qb, c), load_table(kLowBytes.hi)));
    uncoloured = le_u8(m_px, _mm256_sub_epi8(y, _mm256_set1_epi8(1)));
  }
  uncoloured = _mm256_and_si256(uncoloured, c.sat_keep);
  const V black = _mm256_and_si256(le_u8(y, c.bw_dm1), c.bw_keep);
  const V field = le_u8(_mm256_sub_epi8(h, c.hue_min), c.hue_width);
  const V white_black = _mm256_sub_epi8(_mm256_set1_epi8(RVK_CLASS_WHITE), black);  // 1 or 2
  const V field_none = _mm256_and_si256(field, _mm256_set1_epi8(RVK_CLASS_FIELD));  // 3 or 0
  store(o.cls, select(uncoloured, white_black, field_none));
}

}  // namespace

#include "kernels/common/split_row_loop.inc"

}  // namespace avx2
}  // namespace rvk
