// NEON YUV 4:2:2 split (SPEC §1), bit-identical to the portable path. One block is 64 input
// bytes = 32 pixels = 16 pairs: vld4q de-interleaves Y0, U, Y1, V (YUYV) or U, Y0, V, Y1 (UYVY)
// into four registers at once, and vst2q interleaves the two pixels of each pair on the way out.
// The exact math is that of kernels/ssse3/split.cc (see its top comment for the proofs):
//  * Q = isqrt(524288 r) from a float root corrected by an exact 32-bit residual;
//  * saturation = min(255, trunc((Q + Y) / 2Y)), Y = 0 masked to 0;
//  * hue = trunc(atan polynomial mirrored into the octant + 0.5) & 255, the same polynomial.
// The last partial block goes through stack buffers (never a byte outside the row).
#include <cstring>

#include "kernels/common/split.h"
#include "kernels/neon/simd.h"

namespace rvk {
namespace neon {
namespace {

using namespace simd;

constexpr int kBlockBytes = 64;  // input bytes per block (32 pixels)

// atan(a) * 128/pi ~= a * P(a^2) on [0, 1]: the coefficients of kernels/ssse3/split.cc.
constexpr float kAtanPoly[8] = {40.74363708496094f,  -13.57980728149414f, 8.126961708068848f,
                                -5.666884899139404f, 3.928581476211548f,  -2.278067111968994f,
                                0.8907721042633057f, -0.16519638895988464f};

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

// Q = floor(sqrt(524288 r)) from r = u^2 + v^2.
inline int32x4_t saturation_root(int32x4_t r) {
  const int32x4_t m = vshlq_n_s32(r, 1);
  const int32x4_t q = vcvtq_s32_f32(vmulq_f32(vsqrtq_f32(vcvtq_f32_s32(m)), vdupq_n_f32(512.0f)));
  const int32x4_t e = vsubq_s32(vshlq_n_s32(m, 18), vmulq_s32(q, q));  // exact mod 2^32
  const int32x4_t too_big = vreinterpretq_s32_u32(vcltzq_s32(e));          // q^2 > 2r * 2^18
  const int32x4_t too_small = vreinterpretq_s32_u32(vcgtq_s32(e, vaddq_s32(q, q)));
  return vsubq_s32(vaddq_s32(q, too_big), too_small);  // masks are -1
}

// min(255, floor((Q + Y) / 2Y)), 0 for Y = 0, as int32 lanes (saturated later by pack_u8).
inline int32x4_t saturation(int32x4_t q, int32x4_t y) {
  const int32x4_t s = div_trunc(vcvtq_f32_s32(vaddq_s32(q, y)), vcvtq_f32_s32(vaddq_s32(y, y)));
  return vandq_s32(s, vreinterpretq_s32_u32(vtstq_s32(y, y)));
}

inline int32x4_t hue_of(int32x4_t u, int32x4_t v) {
  const float32x4_t ax = vcvtq_f32_s32(vabsq_s32(u)), ay = vcvtq_f32_s32(vabsq_s32(v));
  const float32x4_t mx = vmaxq_f32(ax, ay);
  // u = v = 0 (mx = 0): a = 0 instead of 0/0; no mirror applies, so the hue is 0.
  const uint32x4_t nonzero = vcgtq_f32(mx, vdupq_n_f32(0.0f));
  const float32x4_t a = vreinterpretq_f32_u32(
      vandq_u32(vreinterpretq_u32_f32(vdivq_f32(vminq_f32(ax, ay), mx)), nonzero));
  const float32x4_t t = vmulq_f32(a, a);
  float32x4_t p = vdupq_n_f32(kAtanPoly[7]);
  for (int k = 6; k >= 0; --k) p = vaddq_f32(vmulq_f32(p, t), vdupq_n_f32(kAtanPoly[k]));
  p = vmulq_f32(p, a);
  p = reflect(p, vcgtq_f32(ay, ax), 64.0f);
  p = reflect(p, vcltzq_s32(u), 128.0f);
  p = reflect(p, vcltzq_s32(v), 256.0f);
  return vandq_s32(vcvtq_s32_f32(vaddq_f32(p, vdupq_n_f32(0.5f))), vdupq_n_s32(255));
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
  const uint8x16_t white_black = vsubq_u8(vdupq_n_u8(RVK_CLASS_WHITE), black);  // 1 or 2 (black = 0xFF)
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
  const U8x16As32 u32 = widen_u8(U), v32 = widen_u8(V), y0_32 = widen_u8(y0), y1_32 = widen_u8(y1);
  int32x4_t s0[4], s1[4], h[4];
  for (int k = 0; k < 4; ++k) {
    const int32x4_t u = vsubq_s32(u32.v[k], vdupq_n_s32(128)), v = vsubq_s32(v32.v[k], vdupq_n_s32(128));
    const int32x4_t Q = saturation_root(vaddq_s32(vmulq_s32(u, u), vmulq_s32(v, v)));
    s0[k] = saturation(Q, y0_32.v[k]);
    s1[k] = saturation(Q, y1_32.v[k]);
    h[k] = hue_of(u, v);
  }
  const uint8x16_t sat0 = pack_u8(s0[0], s0[1], s0[2], s0[3]), sat1 = pack_u8(s1[0], s1[1], s1[2], s1[3]);
  const uint8x16_t hue = pack_u8(h[0], h[1], h[2], h[3]);
  if (o.sat) vst2q_u8(o.sat, (uint8x16x2_t{{sat0, sat1}}));
  if (o.hue) vst2q_u8(o.hue, (uint8x16x2_t{{hue, hue}}));
  if (o.cls) vst2q_u8(o.cls, (uint8x16x2_t{{classify(y0, sat0, hue, c), classify(y1, sat1, hue, c)}}));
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
