// rvk_yuv422_split: validate, pick the ISA once, loop the row kernel over the frame.
#include "kernels/api/validate.h"
#include "kernels/common/split.h"

namespace rvk {

const IsaTable<SplitRowFn>& split_table() {
  static const IsaTable<SplitRowFn> table = RVK_ISA_TABLE(split_row);
  return table;
}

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
  if (!params) return RVK_ERR_NULL_POINTER;
  return rvk::write_struct(rvk::split_defaults(), params);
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
  if (!src) return RVK_ERR_NULL_POINTER;
  if (!gray && !cls && !saturation && !hue) return RVK_ERR_NO_OUTPUT;
  if (width <= 0 || height <= 0) return RVK_ERR_BAD_SIZE;
  if (width & 1) return RVK_ERR_ODD_WIDTH;
  int32_t st = check_planes(planes, 5);
  if (st != RVK_OK) return st;
  if (format != RVK_FORMAT_YUYV && format != RVK_FORMAT_UYVY) return RVK_ERR_BAD_FORMAT;
  rvk_split_params p = split_defaults();
  if ((st = read_params(params, &p)) != RVK_OK) return st;
  if (!in_range(p.max_non_color_saturation, 0, 256) || !in_range(p.black_white_delimiter, 0, 256) ||
      !in_range(p.field_hue_min, 0, 255) || !in_range(p.field_hue_max, 0, 255))
    return RVK_ERR_BAD_PARAM;
  if ((st = check_no_overlap(planes, 5)) != RVK_OK) return st;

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
