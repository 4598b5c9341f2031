// NEON YUV 4:2:2 split (SPEC §1), bit-identical to the portable path. One block is 64 input
// bytes = 32 pixels = 16 pairs: vld4q de-interleaves Y0, U, Y1, V (YUYV) or U, Y0, V, Y1 (UYVY)
// into four registers at once, and vst2q interleaves the two pixels of each pair on the way out.
// Per pair, hue and Q come from split_math::kPairTable (as in kernels/ssse3/split.cc; sixteen
// scalar loads per block, NEON has no gather). No path evaluates a polynomial any more (older
// versions approximated atan with 8 terms here and 6 on x86): every SIMD path reads the exact
// hue and Q from that table.
//  * hue: the entries' top bytes (one vqtbl4q);
//  * saturation = min(255, trunc(fl(fl(Q/2 / Y) + 1/2))), Q/2 = 128 Q / 256 exact, with the
//    correctly rounded vdivq: for x = (Q + Y) / 2Y <= 257 the quotient is within 2^-24 * 256.5
//    of Q/2Y and the sum (< 512) rounds by at most 2^-16, together < 3.1e-5; an integer x is
//    computed exactly (x - 1/2 and x are floats), and a non-integer x is at least 1/510 from
//    both neighbouring integers, so the truncation is floor(x); x > 257 gives more than 256,
//    saturated to 255 by the pack. Y = 0 is masked to 0 (NEON's conversion saturates instead of
//    giving INT32_MIN).
//  * class: byte compares of the saturation and hue.
// The last partial block goes through stack buffers (never a byte outside the row).
//
// Why not the x86 template (kernels/common/split_kernel.h): its block shape is the x86 one, two
// registers of 128-bit lanes whose pairs are picked by per-lane pshufb masks, a table index in
// 32-bit lanes for a gather, rcp + Newton and the x86 conversion's INT32_MIN for Y = 0. NEON's
// natural block is vld4q's four de-interleaved planes of 16 pairs with vst2q on the way out,
// scalar lane loads instead of a gather, the correctly rounded vdivq and a saturating
// conversion: forcing it through the x86 primitives would add shuffles and lose the exactness
// argument above.
#include <cstring>

#include "kernels/common/split.h"
#include "kernels/neon/simd.h"

namespace rvk {
namespace neon {
namespace {

using namespace simd;

constexpr int kBlockBytes = 64;  // input bytes per block (32 pixels)

// Byte 3 (the hue) of each of the 16 table entries of a block, from four registers.
constexpr uint8_t kHueBytes[16] = {3, 7, 11, 15, 19, 23, 27, 31, 35, 39, 43, 47, 51, 55, 59, 63};

struct Consts {
  bool yuyv;
  uint8x16_t sat_tm1, sat_keep, bw_dm1, bw_keep, hue_min, hue_width;
};

Consts make_consts(const SplitRowParams& p) {
  Consts c;
  c.yuyv = p.format == RVK_FORMAT_YUYV;
  // s < T <=> s <= T - 1 (nothing is below T = 0); Y < D likewise.
  const int t = p.max_non_color_saturation, d = p.black_white_delimiter;
  c.sat_tm1 = vdupq_n_u8(static_cast<uint8_t>(t > 0 ? t - 1 : 0));
  c.sat_keep = vdupq_n_u8(t > 0 ? 0xFF : 0);
  c.bw_dm1 = vdupq_n_u8(static_cast<uint8_t>(d > 0 ? d - 1 : 0));
  c.bw_keep = vdupq_n_u8(d > 0 ? 0xFF : 0);
  // hue in [min, max] (wrapping or not) <=> (hue - min) mod 256 <= (max - min) mod 256.
  c.hue_min = vdupq_n_u8(static_cast<uint8_t>(p.field_hue_min));
  c.hue_width = vdupq_n_u8(static_cast<uint8_t>((p.field_hue_max - p.field_hue_min) & 255));
  return c;
}

// The table entries of the four pairs whose indices U | V << 8 are idx[0 ... 3].
inline uint32x4_t lookup(const uint16_t* idx) {
  const uint32_t* t = split_math::kPairTable.e;
  uint32x4_t e = vdupq_n_u32(0);
  e = vld1q_lane_u32(t + idx[0], e, 0);
  e = vld1q_lane_u32(t + idx[1], e, 1);
  e = vld1q_lane_u32(t + idx[2], e, 2);
  return vld1q_lane_u32(t + idx[3], e, 3);
}

// min(255, floor(Q/2 / Y + 1/2)) = min(255, floor((Q + Y) / 2Y)), 0 for Y = 0, as int32 lanes
// (saturated later by pack_u8), from qh = Q / 2 (float, exact).
inline int32x4_t saturation(float32x4_t qh, int32x4_t y) {
  const float32x4_t t = vdivq_f32(qh, vcvtq_f32_s32(y));
  const int32x4_t s = vcvtq_s32_f32(vaddq_f32(t, vdupq_n_f32(0.5f)));
  return vandq_s32(s, vreinterpretq_s32_u32(vtstq_s32(y, y)));
}

struct Out {
  uint8_t* gray;
  uint8_t* cls;
  uint8_t* sat;
  uint8_t* hue;
};

inline uint8x16_t classify(uint8x16_t y, uint8x16_t s, uint8x16_t h, const Consts& c) {
  const uint8x16_t uncoloured = vandq_u8(vcleq_u8(s, c.sat_tm1), c.sat_keep);
  const uint8x16_t black = vandq_u8(vcleq_u8(y, c.bw_dm1), c.bw_keep);
  const uint8x16_t field = vcleq_u8(vsubq_u8(h, c.hue_min), c.hue_width);
  const uint8x16_t white_black =
      vsubq_u8(vdupq_n_u8(RVK_CLASS_WHITE), black);  // 1 or 2 (black = 0xFF)
  const uint8x16_t field_none = vandq_u8(field, vdupq_n_u8(RVK_CLASS_FIELD));
  return vbslq_u8(uncoloured, white_black, field_none);
}

template <bool kColour>
inline void block(const uint8_t* in, const Consts& c, const Out& o) {
  const uint8x16x4_t q = vld4q_u8(in);  // 16 pairs
  const uint8x16_t y0 = c.yuyv ? q.val[0] : q.val[1], y1 = c.yuyv ? q.val[2] : q.val[3];
  const uint8x16_t U = c.yuyv ? q.val[1] : q.val[0], V = c.yuyv ? q.val[3] : q.val[2];
  if (o.gray) vst2q_u8(o.gray, (uint8x16x2_t{{y0, y1}}));
  if (!kColour) return;
  alignas(16) uint16_t idx[16];  // U | V << 8 per pair
  vst1q_u8(reinterpret_cast<uint8_t*>(idx), vzip1q_u8(U, V));
  vst1q_u8(reinterpret_cast<uint8_t*>(idx + 8), vzip2q_u8(U, V));
  uint32x4_t e[4];
  for (int k = 0; k < 4; ++k) e[k] = lookup(idx + 4 * k);
  const uint8x16x4_t entries = {{vreinterpretq_u8_u32(e[0]), vreinterpretq_u8_u32(e[1]),
                                 vreinterpretq_u8_u32(e[2]), vreinterpretq_u8_u32(e[3])}};
  const uint8x16_t hue = vqtbl4q_u8(entries, vld1q_u8(kHueBytes));
  const U8x16As32 y0_32 = widen_u8(y0), y1_32 = widen_u8(y1);
  int32x4_t s0[4], s1[4];
  for (int k = 0; k < 4; ++k) {
    // 128 Q (the entry's low 24 bits) / 256 = Q / 2, exact.
    const float32x4_t qh = vmulq_f32(vcvtq_f32_u32(vandq_u32(e[k], vdupq_n_u32(0x00FFFFFF))),
                                     vdupq_n_f32(1.0f / 256.0f));
    s0[k] = saturation(qh, y0_32.v[k]);
    s1[k] = saturation(qh, y1_32.v[k]);
  }
  const uint8x16_t sat0 = pack_u8(s0[0], s0[1], s0[2], s0[3]),
                   sat1 = pack_u8(s1[0], s1[1], s1[2], s1[3]);
  if (o.sat) vst2q_u8(o.sat, (uint8x16x2_t{{sat0, sat1}}));
  if (o.hue) vst2q_u8(o.hue, (uint8x16x2_t{{hue, hue}}));
  if (o.cls)
    vst2q_u8(o.cls, (uint8x16x2_t{{classify(y0, sat0, hue, c), classify(y1, sat1, hue, c)}}));
}

template <bool kColour>
void row(const uint8_t* src, int32_t width, const Consts& c, Out o) {
  const int64_t bytes = 2 * static_cast<int64_t>(width);
  int64_t i = 0;
  for (; i + kBlockBytes <= bytes; i += kBlockBytes) {
    block<kColour>(src + i, c, o);
    if (o.gray) o.gray += kBlockBytes / 2;
    if (o.cls) o.cls += kBlockBytes / 2;
    if (o.sat) o.sat += kBlockBytes / 2;
    if (o.hue) o.hue += kBlockBytes / 2;
  }
  if (i == bytes) return;
  // Tail: the same body on a zero-padded copy, then exactly the needed output bytes.
  const size_t rest = static_cast<size_t>(bytes - i), px = rest / 2;
  alignas(16) uint8_t in[kBlockBytes] = {};
  alignas(16) uint8_t tmp[4][kBlockBytes / 2];
  std::memcpy(in, src + i, rest);
  const Out t{o.gray ? tmp[0] : nullptr, o.cls ? tmp[1] : nullptr, o.sat ? tmp[2] : nullptr,
              o.hue ? tmp[3] : nullptr};
  block<kColour>(in, c, t);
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
  if (cls || sat || hue) return row<true>(src, width, c, o);
  row<false>(src, width, c, o);  // gray only: nothing but de-interleave and store
}

}  // namespace neon
}  // namespace rvk
