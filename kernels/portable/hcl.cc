// Portable reference of the HCL table (SPEC §2): one cell / one pixel at a time, exact integer
// (and correctly rounded double square root) arithmetic from kernels/common/hcl.h.
#include <cstring>

#include "kernels/common/hcl.h"

namespace rvk {
namespace portable {

void hcl_build_slab(const HclBuildCtx& ctx, int32_t y, uint8_t* out) {
  // Per-channel masks of the classes that accept a value: bit k of mh[h] & mc[c] & ml[l] is set
  // iff class k matches, so the lowest set bit is the first match.
  const HclClassSet& s = ctx.classes;
  uint16_t mh[256], mc[256], ml[256];
  for (int32_t x = 0; x < 256; ++x) {
    uint16_t h = 0, c = 0, l = 0;
    for (int32_t k = 0; k < s.count; ++k) {
      const uint16_t bit = static_cast<uint16_t>(1u << k);
      if (static_cast<uint8_t>(x - s.h_min[k]) <= s.h_width[k]) h |= bit;
      if (x >= s.c_min[k] && x <= s.c_max[k]) c |= bit;
      if (x >= s.l_min[k] && x <= s.l_max[k]) l |= bit;
    }
    mh[x] = h;
    mc[x] = c;
    ml[x] = l;
  }
  for (int32_t k = 0; k < ctx.uv_cells; ++k) {
    const hcl_math::Hcl v =
        hcl_math::hcl_from_rgb(hcl_math::clamp255(y + ctx.dr[k]), hcl_math::clamp255(y + ctx.dg[k]),
                               hcl_math::clamp255(y + ctx.db[k]));
    const uint32_t m = mh[v.h] & mc[v.c] & ml[v.l];
    out[k] = m ? s.id[__builtin_ctz(m)] : 0;
  }
}

void hcl_apply_row(const uint8_t* src, int32_t width, const HclApplyParams& p, uint8_t* dst) {
  const bool yuyv = p.format == RVK_FORMAT_YUYV;
  const int iy0 = yuyv ? 0 : 1, iu = yuyv ? 1 : 0, iy1 = yuyv ? 2 : 3, iv = yuyv ? 3 : 2;
  const int sy = 8 - p.bits_y, su = 8 - p.bits_u, sv = 8 - p.bits_v;
  const int shift_y = p.bits_u + p.bits_v;
  for (int32_t x = 0; x < width; x += 2, src += 4) {
    const uint32_t uv = (static_cast<uint32_t>(src[iu] >> su) << p.bits_v) | (src[iv] >> sv);
    dst[x] = p.table[(static_cast<uint32_t>(src[iy0] >> sy) << shift_y) | uv];
    dst[x + 1] = p.table[(static_cast<uint32_t>(src[iy1] >> sy) << shift_y) | uv];
  }
}

void hcl_planes_row(const uint8_t* src, int32_t width, int32_t format, uint8_t* h, uint8_t* c,
                    uint8_t* l) {
  const bool yuyv = format == RVK_FORMAT_YUYV;
  const int iy0 = yuyv ? 0 : 1, iu = yuyv ? 1 : 0, iy1 = yuyv ? 2 : 3, iv = yuyv ? 3 : 2;
  for (int32_t x = 0; x < width; x += 2, src += 4) {
    const int32_t u = src[iu] - 128, v = src[iv] - 128;
    const int32_t dr = hcl_math::offset_r(u, v), dg = hcl_math::offset_g(u, v),
                  db = hcl_math::offset_b(u, v);
    for (int i = 0; i < 2; ++i) {
      const int32_t y = src[i ? iy1 : iy0];
      const hcl_math::Hcl o = hcl_math::hcl_from_rgb(
          hcl_math::clamp255(y + dr), hcl_math::clamp255(y + dg), hcl_math::clamp255(y + db));
      if (h) h[x + i] = o.h;
      if (c) c[x + i] = o.c;
      if (l) l[x + i] = o.l;
    }
  }
}

}  // namespace portable
}  // namespace rvk
