// rvk_cns, rvk_cns_rois: validate, pick the ISA once, fill borders, loop the row kernel over
// the frame or over each clipped rectangle (same row kernel on a column range, so a rectangle
// gets exactly the full-image bytes).
#include <cstring>

#include "kernels/api/error_detail.h"
#include "kernels/api/validate.h"
#include "kernels/common/cns.h"

namespace rvk {

const IsaTable<CnsRowFn>& cns_table() {
  static const IsaTable<CnsRowFn> table = RVK_ISA_TABLE(cns_row);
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

// Output row y, pixels [x0, x1) (already clipped to the frame): borders and interior.
void cns_span(const uint8_t* src, int64_t src_stride, int32_t width, int32_t height, int32_t y,
              int32_t x0, int32_t x1, CnsRowFn row, const CnsRowParams& rp, uint8_t* out) {
  if (y == 0 || y == height - 1 || width < 3) {
    std::memset(out + 2 * static_cast<int64_t>(x0), kBorder, 2 * static_cast<size_t>(x1 - x0));
    return;
  }
  if (x0 == 0) out[0] = out[1] = kBorder;
  if (x1 == width) out[2 * (width - 1)] = out[2 * (width - 1) + 1] = kBorder;
  const int32_t i0 = x0 > 1 ? x0 : 1, i1 = x1 < width - 1 ? x1 : width - 1;
  if (i0 < i1) {
    const uint8_t* r1 = src + y * src_stride;
    row(r1 - src_stride, r1, r1 + src_stride, i0, i1, rp, out);
  }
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
  const CnsRowFn row = cns_table().select();
  ScopedDefaultFloatEnv fenv;
  for (int32_t y = 0; y < height; ++y)
    cns_span(src, src_stride, width, height, y, 0, width, row, rp, dst + y * dst_stride);
  return RVK_OK;
}

RVK_API int32_t rvk_cns_rois(const uint8_t* src, int64_t src_stride, int32_t width, int32_t height,
                             const rvk_cns_params* params, const rvk_rect* rects,
                             int32_t rect_count, uint8_t* dst, int64_t dst_stride) {
  using namespace rvk;
  detail_begin("rvk_cns_rois");
  if (!src || !dst || (!rects && rect_count > 0))
    return fail(RVK_ERR_NULL_POINTER, "%s is NULL", !src ? "src" : !dst ? "dst" : "rects (with rect_count > 0)");
  if (rect_count < 0) return fail(RVK_ERR_BAD_SIZE, "rect_count = %d, allowed >= 0", rect_count);
  CnsRowParams rp;
  int32_t st = check_frame(src, src_stride, width, height, params, dst, dst_stride, &rp);
  if (st != RVK_OK) return st;
  for (int32_t i = 0; i < rect_count; ++i)
    if (rects[i].width < 0 || rects[i].height < 0)
      return fail(RVK_ERR_BAD_PARAM, "rects[%d] = {x %d, y %d, width %d, height %d}: width and height allowed >= 0",
                  i, rects[i].x, rects[i].y, rects[i].width, rects[i].height);
  if (rect_count > 0) {
    const PlaneRef planes[2] = {{rects, 0, rect_count, 1, static_cast<int32_t>(sizeof(rvk_rect))},
                                {dst, dst_stride, width, height, 2}};
    static const char* const roi_names[2] = {"rects", "dst"};
    if (plane_span(planes[0]) < 0)
      return fail(RVK_ERR_SIZE_OVERFLOW, "rects: %d rectangles run past the end of the address space", rect_count);
    if ((st = check_no_overlap_named(planes, roi_names, 2)) != RVK_OK) return st;
  }
  const CnsRowFn row = cns_table().select();
  ScopedDefaultFloatEnv fenv;
  for (int32_t i = 0; i < rect_count; ++i) {
    const rvk_rect r = rects[i];
    // Clip in 64 bits: x + width may exceed int32.
    const int64_t x0 = r.x > 0 ? r.x : 0, y0 = r.y > 0 ? r.y : 0;
    const int64_t xe = static_cast<int64_t>(r.x) + r.width,
                  ye = static_cast<int64_t>(r.y) + r.height;
    const int64_t x1 = xe < width ? xe : width, y1 = ye < height ? ye : height;
    if (x0 >= x1 || y0 >= y1) continue;
    for (int64_t y = y0; y < y1; ++y)
      cns_span(src, src_stride, width, height, static_cast<int32_t>(y), static_cast<int32_t>(x0),
               static_cast<int32_t>(x1), row, rp, dst + y * dst_stride);
  }
  return RVK_OK;
}

}  // extern "C"
