// The split block math and row loop of the x86 SIMD paths (SSSE3, AVX2, AVX-512), written once
// as templates over an ISA's primitive struct S (kernels/<isa>/simd.h, section "split").
// Each ISA's kernels/<isa>/split.cc defines split_row as one line, split_row_impl<Simd>.
//
// Block shape: S::V holds S::kLanes 128-bit lanes. One block is 32 * kLanes input bytes =
// 16 * kLanes pixels = 8 * kLanes pixel pairs. S::load_block puts input bytes 32k ... 32k + 15
// into lane k of a and 32k + 16 ... 32k + 31 into lane k of b, so that every per-lane shuffle,
// unpack and pack below yields bytes in memory order without a cross-lane permute.
//
// The method and its exactness proofs (kernels/ssse3/split.cc has the full argument):
//  * per pair, the hue and Q = floor(sqrt(524288 r)) come from split_math::kPairTable (entry =
//    hue << 24 | min(Q, 131071) << 7), through S::lookup (SSSE3: pextrw + scalar loads; AVX2
//    and AVX-512: vpgatherdd);
//  * saturation = trunc(fl(128 Q * S::rcp_nr(256 Y)) + (1/2 + 2^-10)), saturated by the packs;
//    the proof needs rcp_nr's relative error below 5.3 * 2^-24 (documented with each rcp_nr);
//  * class without the saturation plane: uncoloured iff Y - 1 >= m (bytes, mod 256),
//    m = trunc(min(255, fl(128 Q * colour_m_factor(T))));
//  * field: (hue - min) mod 256 <= (max - min) mod 256.
// The operation order here is the one those proofs are about; do not reassociate.
//
// Everything here is a template over S (distinct per ISA namespace) or in an unnamed namespace,
// so no symbol compiled with one ISA's flags can be merged with another ISA's copy.
#ifndef RVK_KERNELS_COMMON_SPLIT_KERNEL_H
#define RVK_KERNELS_COMMON_SPLIT_KERNEL_H

#include <cstdint>
#include <cstring>

#include "kernels/common/split.h"

// The block is forced inline into the row loop (the row's constants then stay in registers):
// GCC otherwise keeps the largest instantiations as calls, which costs up to ~10 %.
#if defined(__GNUC__)
#define RVK_SPLIT_INLINE inline __attribute__((always_inline))
#else
#define RVK_SPLIT_INLINE inline
#endif

namespace rvk {
namespace split_kernel {
namespace {

// pshufb masks for the 16 input bytes (4 pairs) of each 128-bit lane, per format, stored for
// every lane (16 * kLanes bytes) so that the shuffles read them as aligned memory operands.
// 0x80 (-128) bytes give zero.
template <int kLanes>
struct alignas(16 * kLanes) Masks {
  int8_t y[16 * kLanes];       // Y of pixels 0-7 of the lane into bytes 0-7
  int8_t idx[16 * kLanes];     // the table index U | V << 8 of pairs 0-3 as 32-bit lanes
  int8_t y256_0[16 * kLanes];  // 256 Y0 of pairs 0-3 as 32-bit lanes (Y0 into byte 1 of each)
  int8_t y256_1[16 * kLanes];  // likewise Y1
};

// iy0, iu, iy1, iv: byte positions of Y0, U, Y1, V inside a 4-byte pair.
template <int kLanes>
constexpr Masks<kLanes> make_masks(int iy0, int iu, int iy1, int iv) {
  Masks<kLanes> m{};
  for (int i = 0; i < 16 * kLanes; ++i) m.y[i] = m.idx[i] = m.y256_0[i] = m.y256_1[i] = -128;
  for (int lane = 0; lane < 16 * kLanes; lane += 16) {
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

template <int kLanes>
constexpr Masks<kLanes> kYuyvMasks = make_masks<kLanes>(0, 1, 2, 3);
template <int kLanes>
constexpr Masks<kLanes> kUyvyMasks = make_masks<kLanes>(1, 0, 3, 2);

// Byte b of each 32-bit lane of 4 pairs, twice (to both pixels of the pair), into bytes 0-7
// (lo) or 8-15 (hi) of each 128-bit lane: b = 3 is the hue of a table entry, b = 0 a small
// integer lane.
template <int kLanes>
struct alignas(16 * kLanes) PairBytes {
  int8_t lo[16 * kLanes], hi[16 * kLanes];
};
template <int kLanes>
constexpr PairBytes<kLanes> make_pair_bytes(int b) {
  PairBytes<kLanes> m{};
  for (int i = 0; i < 16 * kLanes; ++i) m.lo[i] = m.hi[i] = -128;
  for (int lane = 0; lane < 16 * kLanes; lane += 16)
    for (int i = 0; i < 8; ++i)
      m.lo[lane + i] = m.hi[lane + 8 + i] = static_cast<int8_t>(4 * (i / 2) + b);
  return m;
}
template <int kLanes>
constexpr PairBytes<kLanes> kHueBytes = make_pair_bytes<kLanes>(3);
template <int kLanes>
constexpr PairBytes<kLanes> kLowBytes = make_pair_bytes<kLanes>(0);

// In each 128-bit lane, bytes 0-7 and 8-15 interleaved: (pixel 0 of 8 pairs, pixel 1 of the
// same pairs) to pixel order.
template <int kLanes>
struct alignas(16 * kLanes) Interleave {
  int8_t b[16 * kLanes];
};
template <int kLanes>
constexpr Interleave<kLanes> make_interleave() {
  Interleave<kLanes> m{};
  for (int lane = 0; lane < 16 * kLanes; lane += 16)
    for (int i = 0; i < 8; ++i) {
      m.b[lane + 2 * i] = static_cast<int8_t>(i);
      m.b[lane + 2 * i + 1] = static_cast<int8_t>(8 + i);
    }
  return m;
}
template <int kLanes>
constexpr Interleave<kLanes> kInterleave = make_interleave<kLanes>();

// The constants of a row: the format's masks stay in memory (the shuffles read them as
// operands), so a row sets up only what its parameters decide.
template <class S>
struct Consts {
  const Masks<S::kLanes>* m;
  typename S::F m_factor;  // split_math::colour_m_factor(T)
  typename S::V sat_tm1, bw_dm1, hue_min, hue_width;
  typename S::M sat_keep, bw_keep;
};

template <class S, bool kSat, bool kHue, bool kCls>
Consts<S> make_consts(const SplitRowParams& p) {
  Consts<S> c{};
  c.m = p.format == RVK_FORMAT_YUYV ? &kYuyvMasks<S::kLanes> : &kUyvyMasks<S::kLanes>;
  if (!kSat && !kHue && !kCls) return c;
  const int t = p.max_non_color_saturation, d = p.black_white_delimiter;
  c.m_factor = S::set1_f32(split_math::colour_m_factor(t));
  // s < T  <=>  s <= T - 1; T = 0: sat_keep = none (nothing uncoloured).
  c.sat_tm1 = S::set1_8(static_cast<uint8_t>(t > 0 ? t - 1 : 0));
  c.sat_keep = S::mask_all(t > 0);
  // Y < D  <=>  Y <= D - 1 (nothing is below D = 0).
  c.bw_dm1 = S::set1_8(static_cast<uint8_t>(d > 0 ? d - 1 : 0));
  c.bw_keep = S::mask_all(d > 0);
  // hue in [min, max], wrapping or not  <=>  (hue - min) mod 256 <= (max - min) mod 256.
  c.hue_min = S::set1_8(static_cast<uint8_t>(p.field_hue_min));
  c.hue_width = S::set1_8(static_cast<uint8_t>((p.field_hue_max - p.field_hue_min) & 255));
  return c;
}

// floor(Q / 2Y + 1/2) = floor((Q + Y) / 2Y) per pixel from q128 = 128 Q (float, exact) and
// y256 = 256 Y (int32 lanes); Y = 0 gives INT32_MIN (rcp_nr(0) * Q is NaN or 0 * inf), which
// the saturating packs turn into 0.
template <class S>
RVK_SPLIT_INLINE typename S::V saturation(typename S::F q128, typename S::V y256) {
  const typename S::F x = S::mul_f32(q128, S::rcp_nr(S::cvt_i32_f32(y256)));
  return S::cvtt_f32_i32(S::add_f32(x, S::set1_f32(0.5f + 0x1p-10f)));
}

// m = min(255, floor(Q / (2T - 1))) per pair from q128 = 128 Q.
template <class S>
RVK_SPLIT_INLINE typename S::V colour_m(typename S::F q128, const Consts<S>& c) {
  return S::cvtt_f32_i32(S::min_f32(S::mul_f32(q128, c.m_factor), S::set1_f32(255.0f)));
}

struct Out {
  uint8_t* gray;
  uint8_t* cls;
  uint8_t* sat;
  uint8_t* hue;
};

// One block: every requested output of 16 * kLanes pixels. kSat, kHue, kCls: the saturation,
// hue and class planes are wanted (their pointers are then non-null). With none of them this is
// the gray-only shuffle-and-store.
template <class S, bool kSat, bool kHue, bool kCls>
RVK_SPLIT_INLINE void block(const uint8_t* in, const Consts<S>& c, const Out& o) {
  using V = typename S::V;
  using F = typename S::F;
  constexpr int L = S::kLanes;
  const Masks<L>& m = *c.m;
  // Gray only: gray is non-null (split_row), no test; the ISA's cheapest way to the Y bytes.
  if constexpr (!kSat && !kHue && !kCls) {
    S::storeu(o.gray, S::gray_of_block(in, S::load_table(m.y)));
    return;
  }
  V a, b;
  S::load_block(in, a, b);
  const V shuf_y = S::load_table(m.y);
  const V y = S::unpacklo_u64(S::shuffle8(a, shuf_y), S::shuffle8(b, shuf_y));
  if (o.gray) S::storeu(o.gray, y);
  // Table entries: a's pairs and b's pairs.
  const V idx = S::load_table(m.idx);
  const uint32_t* const table = split_math::kPairTable.e;
  const V ea = S::lookup(table, S::shuffle8(a, idx));
  const V eb = S::lookup(table, S::shuffle8(b, idx));
  // The hue of each pixel (its pair's).
  const V h = S::or_(S::shuffle8(ea, S::load_table(kHueBytes<L>.lo)),
                     S::shuffle8(eb, S::load_table(kHueBytes<L>.hi)));
  if (kHue) S::storeu(o.hue, h);
  if (!kSat && !kCls) return;
  const V q_bits = S::set1_32(static_cast<int32_t>(0x00FFFFFFu));
  const F qa = S::cvt_i32_f32(S::and_(ea, q_bits));  // 128 Q, a's pairs
  const F qb = S::cvt_i32_f32(S::and_(eb, q_bits));  // b's pairs
  typename S::M uncoloured;
  if (kSat) {
    // Per pair the saturation of its pixel 0 and of its pixel 1, then pixel order.
    const V y0 = S::load_table(m.y256_0), y1 = S::load_table(m.y256_1);
    const V s0 =
        S::packs32(saturation<S>(qa, S::shuffle8(a, y0)), saturation<S>(qb, S::shuffle8(b, y0)));
    const V s1 =
        S::packs32(saturation<S>(qa, S::shuffle8(a, y1)), saturation<S>(qb, S::shuffle8(b, y1)));
    const V sat = S::shuffle8(S::packus16(s0, s1), S::load_table(kInterleave<L>.b));
    S::storeu(o.sat, sat);
    if (!kCls) return;
    uncoloured = S::le_u8(sat, c.sat_tm1);
  } else {
    const V m_px = S::or_(S::shuffle8(colour_m<S>(qa, c), S::load_table(kLowBytes<L>.lo)),
                          S::shuffle8(colour_m<S>(qb, c), S::load_table(kLowBytes<L>.hi)));
    uncoloured = S::le_u8(m_px, S::sub8(y, S::set1_8(1)));
  }
  uncoloured = S::mask_and(uncoloured, c.sat_keep);
  const typename S::M black = S::mask_and(S::le_u8(y, c.bw_dm1), c.bw_keep);
  const typename S::M field = S::le_u8(S::sub8(h, c.hue_min), c.hue_width);
  S::storeu(o.cls, S::split_classes(uncoloured, black, field));
}

// Whole blocks straight from the row, the last partial block through a zero-padded stack copy
// (exactly the needed output bytes are copied out).
template <class S, bool kSat, bool kHue, bool kCls>
void row(const uint8_t* src, int32_t width, const SplitRowParams& p, Out o) {
  constexpr int kBlockBytes = 32 * S::kLanes;
  const Consts<S> c = make_consts<S, kSat, kHue, kCls>(p);
  const int64_t bytes = 2 * static_cast<int64_t>(width);
  int64_t i = 0;
  for (; i + kBlockBytes <= bytes; i += kBlockBytes) {
    block<S, kSat, kHue, kCls>(src + i, c, o);
    if ((!kSat && !kHue && !kCls) || o.gray) o.gray += kBlockBytes / 2;
    if (kCls) o.cls += kBlockBytes / 2;
    if (kSat) o.sat += kBlockBytes / 2;
    if (kHue) o.hue += kBlockBytes / 2;
  }
  if (i == bytes) return;
  // Tail: the same body on a zero-padded copy, then exactly the needed output bytes.
  const size_t rest = static_cast<size_t>(bytes - i), px = rest / 2;
  alignas(16 * S::kLanes) uint8_t in[kBlockBytes] = {};
  alignas(16 * S::kLanes) uint8_t tmp[4][kBlockBytes / 2];
  std::memcpy(in, src + i, rest);
  const Out t{o.gray ? tmp[0] : nullptr, o.cls ? tmp[1] : nullptr, o.sat ? tmp[2] : nullptr,
              o.hue ? tmp[3] : nullptr};
  block<S, kSat, kHue, kCls>(in, c, t);
  if (o.gray) std::memcpy(o.gray, tmp[0], px);
  if (o.cls) std::memcpy(o.cls, tmp[1], px);
  if (o.sat) std::memcpy(o.sat, tmp[2], px);
  if (o.hue) std::memcpy(o.hue, tmp[3], px);
}

// split_row of ISA S: picks the block's instantiation from the wanted planes once per row.
template <class S>
void split_row_impl(const uint8_t* src, int32_t width, const SplitRowParams& p, uint8_t* gray,
                    uint8_t* cls, uint8_t* sat, uint8_t* hue) {
  const Out o{gray, cls, sat, hue};
  // The output set is tested once per row; gray only runs nothing but the shuffle-and-store.
  // kHue only when the hue plane is wanted (the class reads the hue without storing it).
  if (cls && sat)
    return hue ? row<S, true, true, true>(src, width, p, o)
               : row<S, true, false, true>(src, width, p, o);
  if (cls)
    return hue ? row<S, false, true, true>(src, width, p, o)
               : row<S, false, false, true>(src, width, p, o);
  if (sat)
    return hue ? row<S, true, true, false>(src, width, p, o)
               : row<S, true, false, false>(src, width, p, o);
  if (hue) return row<S, false, true, false>(src, width, p, o);
  if (gray) row<S, false, false, false>(src, width, p, o);
}

}  // namespace
}  // namespace split_kernel
}  // namespace rvk

#undef RVK_SPLIT_INLINE

#endif  // RVK_KERNELS_COMMON_SPLIT_KERNEL_H
