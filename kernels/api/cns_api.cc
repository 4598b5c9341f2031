// rvk_cns, rvk_cns_rois: validate, pick the ISA once, fill borders, run the rows kernel over the
// frame's interior or over each clipped rectangle's (the same kernel on a row and column range,
// so a rectangle gets exactly the full-image bytes).
#include <cstring>

#include "kernels/api/error_detail.h"
#include "kernels/api/validate.h"
#include "kernels/common/cns.h"

namespace rvk {

const IsaTable<CnsRowsFn>& cns_table() {
  static const IsaTable<CnsRowsFn> table = RVK_ISA_TABLE(cns_rows);
  return table;
}

uint32_t cns_isa_paths() { return cns_table().paths(); }

namespace {

constexpr uint8_t kBorder = 128;

rvk_cns_params cns_defaults() {
  rvk_cns_params p;
  p.struct_size = sizeof p;
  p.min_contrast = 10;  // SPEC §3
  return p;
}

// Checks everything both entry points share; fills *rp on success.
int32_t check_frame(const uint8_t* src, int64_t src_stride, int32_t width, int32_t height,
                    const rvk_cns_params* params, uint8_t* dst, int64_t dst_stride,
                    CnsRowParams* rp) {
  static const char* const names[2] = {"src", "dst"};
  if (!src || !dst) return fail(RVK_ERR_NULL_POINTER, "%s is NULL", src ? "dst" : "src");
  int32_t st = check_size_named(width, height);
  if (st != RVK_OK) return st;
  const PlaneRef planes[2] = {{src, src_stride, width, height, 1},
                              {dst, dst_stride, width, height, 2}};
  if ((st = check_planes_named(planes, names, 2)) != RVK_OK) return st;
  rvk_cns_params p = cns_defaults();
  if ((st = read_params_named(params, &p, "params")) != RVK_OK) return st;
  if (!in_range(p.min_contrast, 0, 255))
    return fail(RVK_ERR_BAD_PARAM, "params->min_contrast = %d, allowed 0 ... 255", p.min_contrast);
  if ((st = check_no_overlap_named(planes, names, 2)) != RVK_OK) return st;
  rp->bias = 256 * p.min_contrast * p.min_contrast;
  rp->read_end = width;  // every input row holds width bytes
  return RVK_OK;
}

// Output rows [y0, y1), pixels [x0, x1) (already clipped to the frame): borders and interior.
void cns_region(const uint8_t* src, int64_t src_stride, int32_t width, int32_t height, int32_t y0,
                int32_t y1, int32_t x0, int32_t x1, CnsRowsFn rows, const CnsRowParams& rp,
                uint8_t* dst, int64_t dst_stride) {
  const size_t span = 2 * static_cast<size_t>(x1 - x0);
  // interior rows: [iy0, iy1); the rest are border rows
  const int32_t iy0 = width < 3 ? y1 : (y0 > 1 ? y0 : 1);
  const int32_t iy1 = width < 3 ? y1 : (y1 < height - 1 ? y1 : height - 1);
  for (int32_t y = y0; y < y1; ++y) {
    uint8_t* out = dst + y * dst_stride;
    if (y < iy0 || y >= iy1) {
      std::memset(out + 2 * static_cast<int64_t>(x0), kBorder, span);
      continue;
    }
    if (x0 == 0) out[0] = out[1] = kBorder;
    if (x1 == width) out[2 * (width - 1)] = out[2 * (width - 1) + 1] = kBorder;
  }
  const int32_t i0 = x0 > 1 ? x0 : 1, i1 = x1 < width - 1 ? x1 : width - 1;
  if (i0 < i1 && iy0 < iy1) rows(src, src_stride, iy0, iy1, i0, i1, rp, dst, dst_stride);
}

}  // namespace
}  // namespace rvk

extern "C" {

RVK_API int32_t rvk_cns_params_default(rvk_cns_params* params) {
  return rvk::write_defaults_named("rvk_cns_params_default", rvk::cns_defaults(), params, "params");
}

RVK_API int32_t rvk_cns(const uint8_t* src, int64_t src_stride, int32_t width, int32_t height,
                        const rvk_cns_params* params, uint8_t* dst, int64_t dst_stride) {
  using namespace rvk;
  detail_begin("rvk_cns");
  CnsRowParams rp;
  const int32_t st = check_frame(src, src_stride, width, height, params, dst, dst_stride, &rp);
  if (st != RVK_OK) return st;
  const CnsRowsFn rows = cns_table().select();
  ScopedDefaultFloatEnv fenv;
  cns_region(src, src_stride, width, height, 0, height, 0, width, rows, rp, dst, dst_stride);
  return RVK_OK;
}

RVK_API int32_t rvk_cns_rois(const uint8_t* src, int64_t src_stride, int32_t width, int32_t height,
                             const rvk_cns_params* params, const rvk_rect* rects,
                             int32_t rect_count, uint8_t* dst, int64_t dst_stride) {
  using namespace rvk;
  detail_begin("rvk_cns_rois");
  if (!src || !dst || (!rects && rect_count > 0))
    return fail(RVK_ERR_NULL_POINTER, "%s is NULL",
                !src   ? "src"
                : !dst ? "dst"
                       : "rects (with rect_count > 0)");
  if (rect_count < 0) return fail(RVK_ERR_BAD_SIZE, "rect_count = %d, allowed >= 0", rect_count);
  CnsRowParams rp;
  int32_t st = check_frame(src, src_stride, width, height, params, dst, dst_stride, &rp);
  if (st != RVK_OK) return st;
  for (int32_t i = 0; i < rect_count; ++i)
    if (rects[i].width < 0 || rects[i].height < 0)
      return fail(RVK_ERR_BAD_PARAM,
                  "rects[%d] = {x %d, y %d, width %d, height %d}: width and height allowed >= 0", i,
                  rects[i].x, rects[i].y, rects[i].width, rects[i].height);
  if (rect_count > 0) {
    const PlaneRef planes[2] = {{rects, 0, rect_count, 1, static_cast<int32_t>(sizeof(rvk_rect))},
                                {dst, dst_stride, width, height, 2}};
    static const char* const roi_names[2] = {"rects", "dst"};
    if (plane_span(planes[0]) < 0)
      return fail(RVK_ERR_SIZE_OVERFLOW,
                  "rects: %d rectangles run past the end of the address space", rect_count);
    if ((st = check_no_overlap_named(planes, roi_names, 2)) != RVK_OK) return st;
  }
  const CnsRowsFn rows = cns_table().select();
  ScopedDefaultFloatEnv fenv;
  for (int32_t i = 0; i < rect_count; ++i) {
    const rvk_rect r = rects[i];
    // Clip in 64 bits: x + width may exceed int32.
    const int64_t x0 = r.x > 0 ? r.x : 0, y0 = r.y > 0 ? r.y : 0;
    const int64_t xe = static_cast<int64_t>(r.x) + r.width,
                  ye = static_cast<int64_t>(r.y) + r.height;
    const int64_t x1 = xe < width ? xe : width, y1 = ye < height ? ye : height;
    if (x0 >= x1 || y0 >= y1) continue;
    cns_region(src, src_stride, width, height, static_cast<int32_t>(y0), static_cast<int32_t>(y1),
               static_cast<int32_t>(x0), static_cast<int32_t>(x1), rows, rp, dst, dst_stride);
  }
  return RVK_OK;
}

}  // extern "C"
