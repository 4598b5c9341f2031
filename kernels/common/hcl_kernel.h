// The x86 HCL kernels (SPEC §2), written once as templates over an ISA's primitive struct S
// (rvk::ssse3::Simd, rvk::avx2::Simd, rvk::avx512::Simd; the members used are those of the
// "hcl" section of kernels/<isa>/simd.h). Each ISA's hcl.cc instantiates them:
//   void hcl_build_slab(...) { hcl_build_slab_t<Simd>(...); }
// S::kBytes is the vector width in bytes (16, 32, 64): the build computes kBytes cells per step
// (two halves of kBytes / 2 16-bit lanes for RGB, H, C, L; bytes for the class tests), apply
// computes kBytes table indices per step in SIMD and loads the cells with scalar loads.
// NEON has its own kernels (kernels/neon/hcl.cc): its build works in byte lanes and its apply
// de-interleaves with vld4q, a different block shape from these 16-bit-lane, pshufb-fed ones.
//
// Everything here is a template or in an unnamed namespace (each ISA's object keeps its own
// copy, compiled with its own flags).
#ifndef RVK_KERNELS_COMMON_HCL_KERNEL_H
#define RVK_KERNELS_COMMON_HCL_KERNEL_H

#include <cstdint>
#include <cstring>

#include "kernels/common/hcl.h"
#include "rvk/rvk.h"

namespace rvk {
namespace {

// H, C, L (16-bit lanes, 0 ... 255) of kBytes / 2 RGB triples in 16-bit lanes (0 ... 255),
// exactly SPEC §2 (see hcl_math::hcl_from_rgb; checked on all 2^24 colours per ISA).
template <class S>
inline void hcl_lanes(typename S::V r, typename S::V g, typename S::V b, typename S::V* h,
                      typename S::V* c, typename S::V* l) {
  using V = typename S::V;
  using M = typename S::M16;
  const V mx = S::max16(S::max16(r, g), b);
  const V mn = S::min16(S::min16(r, g), b);
  const V d = S::sub16(mx, mn);
  *l = S::avg_u16(mx, mn);  // (mx + mn + 1) >> 1
  // a^2 + ab + b^2 (a = R - G, b = G - B) is in [0, 65025]: exact modulo 2^16 as unsigned.
  const V a = S::sub16(r, g), bb = S::sub16(g, b);
  const V arg = S::add16(S::add16(S::mullo16(a, a), S::mullo16(a, bb)), S::mullo16(bb, bb));
  *c = S::packs32(S::round_sqrt32(S::zext_lo16(arg)), S::round_sqrt32(S::zext_hi16(arg)));
  // t by the sector of the maximum (R first, then G, else B); only the R sector goes negative.
  const M is_r = S::eq16(mx, r);
  const M is_g = S::andnot_m16(is_r, S::eq16(mx, g));
  const V d2 = S::add16(d, d), d4 = S::add16(d2, d2);
  V t = S::add16(d4, S::sub16(r, g));
  t = S::select16(is_g, S::add16(d2, S::sub16(b, r)), t);
  t = S::select16(is_r, bb, t);
  t = S::add16_where(S::lt0_16(t), t, S::add16(d4, d2));  // t < 0: t + 6d
  // n = 256 t + 3 d in 32 bits (pmaddwd of (t, d) pairs); m = 6 max(d, 1) (d = 0 gives t = 0,
  // so n / m = 0 as SPEC's H = 0).
  const V k = S::set1_32(256 | (3 << 16));
  const V m = S::mullo16(S::max16(d, S::set1_16(1)), S::set1_16(6));
  const V qlo = S::floor_div32(S::madd16(S::unpacklo16(t, d), k), S::zext_lo16(m));
  const V qhi = S::floor_div32(S::madd16(S::unpackhi16(t, d), k), S::zext_hi16(m));
  // The quotient reaches 256 (t close to 6d with d >= 171): SPEC's mod 256 makes that 0.
  *h = S::and_(S::packs32(qlo, qhi), S::set1_16(255));
}

// clamp(Y + offset) of kBytes / 2 cells.
template <class S>
inline typename S::V hcl_channel(typename S::V y, const int16_t* offset) {
  const typename S::V x = S::add16(y, S::loadu(offset));
  return S::min16(S::max16(x, S::zero()), S::set1_16(255));
}

// x in [lo, lo + width] modulo 256, per byte: zero where inside.
template <class S>
inline typename S::V hcl_outside(typename S::V x, typename S::V lo, typename S::V width) {
  return S::subs_u8(S::sub8(x, lo), width);
}

template <class S>
void hcl_build_slab_t(const HclBuildCtx& ctx, int32_t y, uint8_t* out) {
  using V = typename S::V;
  constexpr int32_t kCells = S::kBytes;
  static_assert(kHclBuildBlock % kCells == 0, "the offset arrays are padded to kHclBuildBlock");
  const HclClassSet& s = ctx.classes;
  // Per class: (min, width) of H, C and L, broadcast to bytes, and the id (one struct: one
  // base register for the class loop).
  struct {
    V lo[15][3], width[15][3], id[15];
  } cv;
  for (int32_t k = 0; k < s.count; ++k) {
    const uint8_t lo8[3] = {s.h_min[k], s.c_min[k], s.l_min[k]};
    const uint8_t w8[3] = {s.h_width[k], static_cast<uint8_t>(s.c_max[k] - s.c_min[k]),
                           static_cast<uint8_t>(s.l_max[k] - s.l_min[k])};
    for (int i = 0; i < 3; ++i) {
      cv.lo[k][i] = S::set1_8(lo8[i]);
      cv.width[k][i] = S::set1_8(w8[i]);
    }
    cv.id[k] = S::set1_8(s.id[k]);
  }
  const V vy = S::set1_16(static_cast<int16_t>(y));
  for (int32_t k = 0; k < ctx.uv_cells; k += kCells) {
    V h[2], c[2], l[2];
    for (int half = 0; half < 2; ++half) {
      const int32_t j = k + kCells / 2 * half;
      hcl_lanes<S>(hcl_channel<S>(vy, ctx.dr + j), hcl_channel<S>(vy, ctx.dg + j),
                   hcl_channel<S>(vy, ctx.db + j), &h[half], &c[half], &l[half]);
    }
    // In-lane packs: bytes in S::pack_order's order, fixed by S::cell_order after classifying.
    const V ch[3] = {S::packus16(h[0], h[1]), S::packus16(c[0], c[1]), S::packus16(l[0], l[1])};
    // Last class first, so that the first matching class is the one left standing.
    V cls = S::zero();
    for (int32_t q = s.count - 1; q >= 0; --q) {
      const V miss = S::or_(S::or_(hcl_outside<S>(ch[0], cv.lo[q][0], cv.width[q][0]),
                                   hcl_outside<S>(ch[1], cv.lo[q][1], cv.width[q][1])),
                            hcl_outside<S>(ch[2], cv.lo[q][2], cv.width[q][2]));
      cls = S::select8_where_zero(miss, cv.id[q], cls);
    }
    cls = S::cell_order(cls);
    if (k + kCells <= ctx.uv_cells) {
      S::storeu(out + k, cls);
    } else {  // a UV plane of fewer than kCells cells: the arrays are padded, the table is not
      alignas(64) uint8_t tmp[kCells];
      S::storeu(tmp, cls);
      std::memcpy(out + k, tmp, static_cast<size_t>(ctx.uv_cells - k));
    }
  }
}

// Per-128-bit-lane shuffles of 16 source bytes (8 pixels) into 16-bit lanes: Y, U << 8 and V
// of every pixel, and the byte mask that keeps the top bits of each channel.
struct HclApplyPattern {
  uint8_t mask[16], shuf_y[16], shuf_u[16], shuf_v[16];
};

inline HclApplyPattern hcl_apply_pattern(const HclApplyParams& p) {
  const bool yuyv = p.format == RVK_FORMAT_YUYV;
  const int py0 = yuyv ? 0 : 1, pu = yuyv ? 1 : 0, py1 = yuyv ? 2 : 3, pv = yuyv ? 3 : 2;
  const uint8_t my = static_cast<uint8_t>(0xFF << (8 - p.bits_y));
  const uint8_t mu = static_cast<uint8_t>(0xFF << (8 - p.bits_u));
  const uint8_t mv = static_cast<uint8_t>(0xFF << (8 - p.bits_v));
  HclApplyPattern t;
  for (int i = 0; i < 16; ++i) {
    const int e = i & 3;
    t.mask[i] = e == pu ? mu : (e == pv ? mv : my);
    const int pix = i >> 1, pair = pix >> 1, hi_byte = i & 1;
    const int ypos = 4 * pair + ((pix & 1) ? py1 : py0);
    t.shuf_y[i] = hi_byte ? 0x80 : static_cast<uint8_t>(ypos);
    t.shuf_u[i] = hi_byte ? static_cast<uint8_t>(4 * pair + pu) : 0x80;
    t.shuf_v[i] = hi_byte ? 0x80 : static_cast<uint8_t>(4 * pair + pv);
  }
  return t;
}

template <class S>
struct HclApplyConsts {
  typename S::V mask, shuf_y, shuf_u, shuf_v;
  typename S::Count cnt_y, cnt_v, cnt_i;
};

template <class S>
inline HclApplyConsts<S> hcl_apply_consts(const HclApplyParams& p) {
  const HclApplyPattern t = hcl_apply_pattern(p);
  HclApplyConsts<S> c;
  c.mask = S::broadcast_lane(t.mask);
  c.shuf_y = S::broadcast_lane(t.shuf_y);
  c.shuf_u = S::broadcast_lane(t.shuf_u);
  c.shuf_v = S::broadcast_lane(t.shuf_v);
  c.cnt_y = S::count(8 - p.bits_y);
  c.cnt_v = S::count(8 - p.bits_u);
  c.cnt_i = S::count(16 - p.bits_u - p.bits_v);
  return c;
}

// kBytes / 2 pixels (kBytes source bytes) -> their table indices (32-bit lanes, in-lane unpack
// order: per 128-bit lane of 8 pixels, *i0 holds pixels 0-3 and *i1 pixels 4-7). The index of
// a pixel is ((Yq << 16) | (U & mu) << 8 | (V & mv) << (8 - bu)) >> (16 - bu - bv), which is
// SPEC §2's (Yq << (bu + bv)) | (Uq << bv) | Vq with every shift exact.
template <class S>
inline void hcl_indices(const uint8_t* src, const HclApplyConsts<S>& c, typename S::V* i0,
                        typename S::V* i1) {
  using V = typename S::V;
  const V x = S::and_(S::loadu(src), c.mask);
  const V yq = S::srl16(S::shuffle8(x, c.shuf_y), c.cnt_y);
  const V uv = S::or_(S::shuffle8(x, c.shuf_u), S::sll16(S::shuffle8(x, c.shuf_v), c.cnt_v));
  *i0 = S::srl32(S::unpacklo16(uv, yq), c.cnt_i);
  *i1 = S::srl32(S::unpackhi16(uv, yq), c.cnt_i);
}

// kBytes pixels (2 kBytes source bytes) -> kBytes class bytes.
// kGather (AVX-512, S::kGatherCells): the cells come from gathers of the aligned 4-byte words
// that hold them, which stay inside [table, table + table_bytes) only when the table is 4-byte
// aligned (its size, 2^(bits_y+bits_u+bits_v) >= 8, is a multiple of 4); hcl_apply_row_t uses
// them only then, so no byte outside the caller's table is ever read.
template <class S, bool kGather>
inline void hcl_apply_block(const uint8_t* src, const HclApplyConsts<S>& c, const uint8_t* table,
                            uint8_t* dst) {
  constexpr int kPixels = S::kBytes;
  if constexpr (kGather) {  // AVX-512: gathers
    for (int h = 0; h < 2; ++h) {
      typename S::V i0, i1;
      hcl_indices<S>(src + S::kBytes * h, c, &i0, &i1);
      S::gather_cells(table, i0, i1, dst + kPixels / 2 * h);
    }
  } else {  // indices stored, cells read with scalar loads
    alignas(64) uint32_t idx[kPixels];
    for (int h = 0; h < 2; ++h) {
      typename S::V i0, i1;
      hcl_indices<S>(src + S::kBytes * h, c, &i0, &i1);
      S::store_indices(idx + kPixels / 2 * h, i0, i1);  // pixel order
    }
#pragma GCC unroll 64
    for (int i = 0; i < kPixels; ++i) dst[i] = table[idx[i]];
  }
}

template <class S, bool kGather>
void hcl_apply_row_g(const uint8_t* src, int32_t width, const HclApplyParams& p, uint8_t* dst) {
  constexpr int32_t kPixels = S::kBytes;
  const HclApplyConsts<S> c = hcl_apply_consts<S>(p);
  int32_t x = 0;
  for (; x + kPixels <= width; x += kPixels)
    hcl_apply_block<S, kGather>(src + 2 * x, c, p.table, dst + x);
  if (x < width) {  // stage the last partial block (zero pixels index cell 0: harmless)
    alignas(64) uint8_t in[2 * kPixels] = {0};
    alignas(64) uint8_t outb[kPixels];
    const int32_t n = width - x;
    std::memcpy(in, src + 2 * x, static_cast<size_t>(2 * n));
    hcl_apply_block<S, kGather>(in, c, p.table, outb);
    std::memcpy(dst + x, outb, static_cast<size_t>(n));
  }
}

template <class S>
void hcl_apply_row_t(const uint8_t* src, int32_t width, const HclApplyParams& p, uint8_t* dst) {
  if constexpr (S::kGatherCells) {
    if ((reinterpret_cast<uintptr_t>(p.table) & 3) == 0)
      return hcl_apply_row_g<S, true>(src, width, p, dst);
  }
  hcl_apply_row_g<S, false>(src, width, p, dst);
}

}  // namespace
}  // namespace rvk

#endif  // RVK_KERNELS_COMMON_HCL_KERNEL_H
