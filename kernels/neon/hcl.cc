// NEON HCL table (SPEC §2), bit-identical to the portable path. The build computes 16 cells per
// step (RGB, max, min, L, sector and class tests in byte lanes; see simd_hcl.h); apply
// de-interleaves 32 pixels with vld4q, computes their 32 table indices in SIMD and loads the
// cells with scalar loads (NEON has no gather; its table look-ups reach 64 bytes at most).
// Not the x86 templates of kernels/common/hcl_kernel.h: their block shape is 16-bit lanes for
// the HCL math and pshufb + in-lane unpacks for the apply indices; NEON's saturating narrows,
// byte-lane sector tests and vld4q de-interleave give it a different block shape.
#include <cstring>

#include "kernels/common/hcl.h"
#include "kernels/neon/simd_hcl.h"

namespace rvk {
namespace neon {

using namespace hcl_simd;

namespace {

// clamp(Y + offset) of 16 cells: the saturating narrow is the clamp to [0, 255].
inline uint8x16_t channel(int16x8_t y, const int16_t* offset) {
  return vcombine_u8(vqmovun_s16(vaddq_s16(y, vld1q_s16(offset))),
                     vqmovun_s16(vaddq_s16(y, vld1q_s16(offset + 8))));
}

// Per class: (min, width) of H, C and L, and the id, broadcast to bytes.
struct ClassVectors {
  uint8x16_t lo[15][3], width[15][3], id[15];
};

}  // namespace

void hcl_build_slab(const HclBuildCtx& ctx, int32_t y, uint8_t* out) {
  const HclClassSet& s = ctx.classes;
  ClassVectors cv;
  for (int32_t k = 0; k < s.count; ++k) {
    const uint8_t lo[3] = {s.h_min[k], s.c_min[k], s.l_min[k]};
    const uint8_t w[3] = {s.h_width[k], static_cast<uint8_t>(s.c_max[k] - s.c_min[k]),
                          static_cast<uint8_t>(s.l_max[k] - s.l_min[k])};
    for (int i = 0; i < 3; ++i) {
      cv.lo[k][i] = vdupq_n_u8(lo[i]);
      cv.width[k][i] = vdupq_n_u8(w[i]);
    }
    cv.id[k] = vdupq_n_u8(s.id[k]);
  }
  const int16x8_t vy = vdupq_n_s16(static_cast<int16_t>(y));
  // Blocks of 16 cells; the offset arrays hold at least 64 entries (kHclBuildBlock).
  for (int32_t k = 0; k < ctx.uv_cells; k += 16) {
    const Hcl16 v =
        hcl16(channel(vy, ctx.dr + k), channel(vy, ctx.dg + k), channel(vy, ctx.db + k));
    // Last class first, so that the first matching class is the one left standing.
    uint8x16_t cls = vdupq_n_u8(0);
    for (int32_t q = s.count - 1; q >= 0; --q) {
      const uint8x16_t miss = vorrq_u8(vorrq_u8(outside(v.h, cv.lo[q][0], cv.width[q][0]),
                                                outside(v.c, cv.lo[q][1], cv.width[q][1])),
                                       outside(v.l, cv.lo[q][2], cv.width[q][2]));
      cls = vbslq_u8(vceqzq_u8(miss), cv.id[q], cls);
    }
    if (k + 16 <= ctx.uv_cells) {
      vst1q_u8(out + k, cls);
    } else {  // a UV plane of fewer than 16 cells: the arrays are padded, the table is not
      uint8_t tmp[16];
      vst1q_u8(tmp, cls);
      std::memcpy(out + k, tmp, static_cast<size_t>(ctx.uv_cells - k));
    }
  }
}

namespace {

// A pixel's table index times 2^(16 - bu - bv) is (Yq << 16) | (U & mu) << 8 | (V & mv) << (8 - bu)
// (Yq = Y >> (8 - by), mu, mv the top bu, bv bits): SPEC §2's (Yq << (bu + bv)) | (Uq << bv) | Vq
// with every field in place and no bits lost, shifted right once at the end.
struct ApplyConsts {
  bool yuyv;
  uint8x16_t mu, mv;
  int8x16_t y_shift;    // -(8 - by): vshl by a negative count shifts right
  int16x8_t v_shift;    // 8 - bu
  int32x4_t idx_shift;  // -(16 - bu - bv)
};

ApplyConsts apply_consts(const HclApplyParams& p) {
  ApplyConsts c;
  c.yuyv = p.format == RVK_FORMAT_YUYV;
  c.mu = vdupq_n_u8(static_cast<uint8_t>(0xFF << (8 - p.bits_u)));
  c.mv = vdupq_n_u8(static_cast<uint8_t>(0xFF << (8 - p.bits_v)));
  c.y_shift = vdupq_n_s8(static_cast<int8_t>(p.bits_y - 8));
  c.v_shift = vdupq_n_s16(static_cast<int16_t>(8 - p.bits_u));
  c.idx_shift = vdupq_n_s32(p.bits_u + p.bits_v - 16);
  return c;
}

// 32 pixels (64 source bytes, 16 pairs) -> 32 class bytes.
inline void apply_block(const uint8_t* src, const ApplyConsts& c, const uint8_t* table,
                        uint8_t* dst) {
  const uint8x16x4_t q = vld4q_u8(src);  // YUYV: Y0 U Y1 V; UYVY: U Y0 V Y1
  const uint8x16_t y0 = vshlq_u8(c.yuyv ? q.val[0] : q.val[1], c.y_shift);
  const uint8x16_t y1 = vshlq_u8(c.yuyv ? q.val[2] : q.val[3], c.y_shift);
  const uint8x16_t u = vandq_u8(c.yuyv ? q.val[1] : q.val[0], c.mu);
  const uint8x16_t v = vandq_u8(c.yuyv ? q.val[3] : q.val[2], c.mv);
  alignas(16) uint32_t idx[32];  // pixel order
  for (int h = 0; h < 2; ++h) {  // pairs 0-7, 8-15
    const uint16x8_t uv =
        vorrq_u16(vshll_n_u8(half(u, h), 8), vshlq_u16(vmovl_u8(half(v, h)), c.v_shift));
    const uint16x8_t a = vmovl_u8(half(y0, h)), b = vmovl_u8(half(y1, h));
    // zip puts uv in the low and Yq in the high 16 bits of each 32-bit lane
    const uint32x4x2_t lo = {{vshlq_u32(vreinterpretq_u32_u16(vzip1q_u16(uv, a)), c.idx_shift),
                              vshlq_u32(vreinterpretq_u32_u16(vzip1q_u16(uv, b)), c.idx_shift)}};
    const uint32x4x2_t hi = {{vshlq_u32(vreinterpretq_u32_u16(vzip2q_u16(uv, a)), c.idx_shift),
                              vshlq_u32(vreinterpretq_u32_u16(vzip2q_u16(uv, b)), c.idx_shift)}};
    vst2q_u32(idx + 16 * h, lo);  // interleaves the pair's two pixels
    vst2q_u32(idx + 16 * h + 8, hi);
  }
#pragma GCC unroll 32
  for (int i = 0; i < 32; ++i) dst[i] = table[idx[i]];
}

}  // namespace

void hcl_apply_row(const uint8_t* src, int32_t width, const HclApplyParams& p, uint8_t* dst) {
  const ApplyConsts c = apply_consts(p);
  int32_t x = 0;
  for (; x + 32 <= width; x += 32) apply_block(src + 2 * x, c, p.table, dst + x);
  if (x < width) {  // stage the last partial block (zero pixels index cell 0: harmless)
    uint8_t in[64] = {0};
    uint8_t outb[32];
    const int32_t n = width - x;
    std::memcpy(in, src + 2 * x, static_cast<size_t>(2 * n));
    apply_block(in, c, p.table, outb);
    std::memcpy(dst + x, outb, static_cast<size_t>(n));
  }
}

}  // namespace neon
}  // namespace rvk
