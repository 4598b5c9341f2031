// The HCL colourfulness look-up table family (SPEC §2): the kernel signatures every ISA
// implements, the build context the ABI layer prepares, and the exact scalar formulas the
// portable path is written in.
#ifndef RVK_KERNELS_COMMON_HCL_H
#define RVK_KERNELS_COMMON_HCL_H

#include <cmath>
#include <cstdint>

#include "kernels/dispatch/dispatch.h"

namespace rvk {

// Cells of the UV plane (one Y value) are computed in vectors of at most this many cells; the
// per-(U, V) arrays of HclBuildCtx are padded to a multiple of it so vector loads stay inside.
constexpr int32_t kHclBuildBlock = 64;

// A validated class set in the form the kernels test it: for class k (in evaluation order),
// cell (h, c, l) matches iff ((h - h_min) mod 256) <= h_width and c_min <= c <= c_max and
// l_min <= l <= l_max. h_width = (h_max - h_min) mod 256 folds the wrapping hue range into one
// unsigned comparison (SPEC §2, "wrapping when min > max").
struct HclClassSet {
  int32_t count;  // 0 ... 15
  uint8_t id[15], h_min[15], h_width[15], c_min[15], c_max[15], l_min[15], l_max[15];
};

// Everything a build kernel needs for one table: the class set and, for every cell k of the
// UV plane (k = (ui << bv) | vi, the low bu + bv bits of a table index), the exact RGB offsets
// of SPEC §2 so that R = clamp(Y + dr[k]), G = clamp(Y + dg[k]), B = clamp(Y + db[k]).
// The arrays hold uv_padded >= uv_cells entries (a multiple of kHclBuildBlock, tail zeros).
struct HclBuildCtx {
  HclClassSet classes;
  int32_t bits_y;
  int32_t uv_cells;   // 1 << (bu + bv)
  int32_t uv_padded;  // max(uv_cells, kHclBuildBlock)
  const int16_t* dr;
  const int16_t* dg;
  const int16_t* db;
};

// Fills the uv_cells cells of one Y slab (table index (yi << (bu + bv)) + k, k < uv_cells) for
// the channel value y (the cell centre of yi). Writes exactly uv_cells bytes at out.
using HclBuildSlabFn = void (*)(const HclBuildCtx& ctx, int32_t y, uint8_t* out);

// Table look-up parameters of one apply call (validated by the ABI layer).
struct HclApplyParams {
  int32_t format;  // RVK_FORMAT_YUYV or RVK_FORMAT_UYVY
  int32_t bits_y, bits_u, bits_v;
  const uint8_t* table;  // 1 << (bits_y + bits_u + bits_v) bytes
};

// One row: width (even, >= 2) pixels of 4:2:2 at src -> width class bytes at dst.
using HclApplyRowFn = void (*)(const uint8_t* src, int32_t width, const HclApplyParams& p,
                               uint8_t* dst);

// One row: width (even) pixels of 4:2:2 -> H, C, L bytes; each output may be null.
using HclPlanesRowFn = void (*)(const uint8_t* src, int32_t width, int32_t format, uint8_t* h,
                                uint8_t* c, uint8_t* l);

RVK_DECLARE_ALL_ISAS(void hcl_build_slab(const HclBuildCtx& ctx, int32_t y, uint8_t* out))
RVK_DECLARE_ALL_ISAS(void hcl_apply_row(const uint8_t* src, int32_t width, const HclApplyParams& p,
                                        uint8_t* dst))
namespace portable {
void hcl_planes_row(const uint8_t* src, int32_t width, int32_t format, uint8_t* h, uint8_t* c,
                    uint8_t* l);
}

namespace hcl_math {

// Floor shift of a possibly negative value (>> on negative int is arithmetic in C++20 and on
// every compiler we support; spelled out to make the rounding explicit).
inline int32_t floor_shift16(int32_t x) { return x >= 0 ? x >> 16 : -((-x + 65535) >> 16); }
inline int32_t clamp255(int32_t x) { return x < 0 ? 0 : (x > 255 ? 255 : x); }

// SPEC §2 YUV -> RGB offsets (full-range BT.601 / JFIF, exact integer): X = clamp(Y + dX).
inline int32_t offset_r(int32_t u, int32_t v) { return (void)u, floor_shift16(91881 * v + 32768); }
inline int32_t offset_g(int32_t u, int32_t v) {
  return floor_shift16(-22554 * u - 46802 * v + 32768);
}
inline int32_t offset_b(int32_t u, int32_t v) { return (void)v, floor_shift16(116130 * u + 32768); }

struct Hcl {
  uint8_t h, c, l;
};

// H, C, L of one RGB triple, exactly as SPEC §2.
inline Hcl hcl_from_rgb(int32_t r, int32_t g, int32_t b) {
  const int32_t mx = r > g ? (r > b ? r : b) : (g > b ? g : b);
  const int32_t mn = r < g ? (r < b ? r : b) : (g < b ? g : b);
  const int32_t d = mx - mn;
  Hcl out;
  out.l = static_cast<uint8_t>((mx + mn + 1) >> 1);
  // C = round(sqrt(arg)) with arg = R^2+G^2+B^2-RG-GB-BR = a^2 + ab + b^2 (a = R-G, b = G-B),
  // an integer in [0, 65025]. The double root is correctly rounded and lies at least
  // 1/(4 * 2 * 256) away from any half-integer (arg - (k + 1/2)^2 is an integer minus 1/4),
  // so adding 0.5 and truncating is exact.
  const int32_t a = r - g, bb = g - b;
  const int32_t arg = a * a + a * bb + bb * bb;
  out.c = static_cast<uint8_t>(static_cast<int32_t>(std::sqrt(static_cast<double>(arg)) + 0.5));
  if (d == 0) {
    out.h = 0;
  } else {
    int32_t t;
    if (mx == r) t = g - b;
    else if (mx == g) t = 2 * d + (b - r);
    else t = 4 * d + (r - g);
    if (t < 0) t += 6 * d;
    out.h = static_cast<uint8_t>(((256 * t + 3 * d) / (6 * d)) & 255);
  }
  return out;
}

// The class of (h, c, l): the id of the first matching class, 0 if none.
inline uint8_t classify(const HclClassSet& s, int32_t h, int32_t c, int32_t l) {
  for (int32_t k = 0; k < s.count; ++k) {
    if (static_cast<uint8_t>(h - s.h_min[k]) <= s.h_width[k] && c >= s.c_min[k] &&
        c <= s.c_max[k] && l >= s.l_min[k] && l <= s.l_max[k])
      return s.id[k];
  }
  return 0;
}

// Channel value of the centre of cell i on a b-bit axis.
inline int32_t cell_centre(int32_t i, int32_t b) { return (i << (8 - b)) + ((1 << (8 - b)) >> 1); }

}  // namespace hcl_math
}  // namespace rvk

#endif  // RVK_KERNELS_COMMON_HCL_H
