// rvk_yuv422_split: validate, pick the ISA once, loop the row kernel over the frame.
#include "kernels/api/error_detail.h"
#include "kernels/api/validate.h"
#include "kernels/common/split.h"

namespace rvk {

const IsaTable<SplitRowFn>& split_table() {
  static const IsaTable<SplitRowFn> table = RVK_ISA_TABLE(split_row);
  return table;
}
uint32_t split_isa_paths() { return split_table().paths(); }

namespace {

// The defaults of rvk.h (B-Human's YHS2 settings).
rvk_split_params split_defaults() {
  rvk_split_params p;
  p.struct_size = sizeof p;
  p.max_non_color_saturation = 40;
  p.black_white_delimiter = 110;
  p.field_hue_min = 140;
  p.field_hue_max = 215;
  return p;
}

}  // namespace
}  // namespace rvk

extern "C" {

RVK_API int32_t rvk_split_params_default(rvk_split_params* params) {
  return rvk::write_defaults_named("rvk_split_params_default", rvk::split_defaults(), params,
                                   "params");
}

RVK_API int32_t rvk_yuv422_split(const uint8_t* src, int64_t src_stride, int32_t width,
                                 int32_t height, int32_t format, const rvk_split_params* params,
                                 uint8_t* gray, int64_t gray_stride, uint8_t* cls,
                                 int64_t cls_stride, uint8_t* saturation, int64_t saturation_stride,
                                 uint8_t* hue, int64_t hue_stride) {
  using namespace rvk;
  const PlaneRef planes[5] = {{src, src_stride, width, height, 2},
                              {gray, gray_stride, width, height, 1},
                              {cls, cls_stride, width, height, 1},
                              {saturation, saturation_stride, width, height, 1},
                              {hue, hue_stride, width, height, 1}};
  static const char* const names[5] = {"src", "gray", "cls", "saturation", "hue"};
  detail_begin("rvk_yuv422_split");
  if (!src) return fail(RVK_ERR_NULL_POINTER, "src is NULL");
  if (!gray && !cls && !saturation && !hue)
    return fail(RVK_ERR_NO_OUTPUT,
                "every output (gray, cls, saturation, hue) is NULL: give at least one");
  int32_t st = check_size_named(width, height);
  if (st != RVK_OK) return st;
  if ((st = check_even_width(width)) != RVK_OK) return st;
  if ((st = check_planes_named(planes, names, 5)) != RVK_OK) return st;
  if ((st = check_format_named(format)) != RVK_OK) return st;
  rvk_split_params p = split_defaults();
  if ((st = read_params_named(params, &p, "params")) != RVK_OK) return st;
  if (!in_range(p.max_non_color_saturation, 0, 256))
    return fail(RVK_ERR_BAD_PARAM, "params->max_non_color_saturation = %d, allowed 0 ... 256",
                p.max_non_color_saturation);
  if (!in_range(p.black_white_delimiter, 0, 256))
    return fail(RVK_ERR_BAD_PARAM, "params->black_white_delimiter = %d, allowed 0 ... 256",
                p.black_white_delimiter);
  if (!in_range(p.field_hue_min, 0, 255))
    return fail(RVK_ERR_BAD_PARAM, "params->field_hue_min = %d, allowed 0 ... 255",
                p.field_hue_min);
  if (!in_range(p.field_hue_max, 0, 255))
    return fail(RVK_ERR_BAD_PARAM, "params->field_hue_max = %d, allowed 0 ... 255",
                p.field_hue_max);
  if ((st = check_no_overlap_named(planes, names, 5)) != RVK_OK) return st;

  const SplitRowParams rp{format, p.max_non_color_saturation, p.black_white_delimiter,
                          p.field_hue_min, p.field_hue_max};
  const SplitRowFn row = split_table().select();
  ScopedDefaultFloatEnv fenv;
  for (int32_t y = 0; y < height; ++y) {
    row(src + y * src_stride, width, rp, gray ? gray + y * gray_stride : nullptr,
        cls ? cls + y * cls_stride : nullptr,
        saturation ? saturation + y * saturation_stride : nullptr,
        hue ? hue + y * hue_stride : nullptr);
  }
  return RVK_OK;
}

}  // extern "C"
