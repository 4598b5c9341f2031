// The split demo (SPEC §1): the input as RGB, the four split planes as PNGs, the class
// histogram, and timings of the three usual output sets per ISA. The class picture (none in
// mid grey, as the HCL picture's "no class") and the hue picture carry a legend strip (demo.h
// with_legend): the class colours; the hue wheel and what this hue is (the U/V angle, where the
// field is blue, not an RGB hue).
#include <algorithm>
#include <cstdio>

#include "tools/rvk-demo/demo.h"

namespace {

using namespace rvk_demo;

// The split's hue is the angle of (U, V), not an RGB (HSL) hue: the field lies at 197 ... 302
// degrees there and is drawn blue.
constexpr const char* kSplitHueText =
    "hue = angle of (u, v) from +u, not hsl: field is blue; dark = unsaturated";

int run_split(const DemoInput& in, const DemoOptions& opt) {
  const int32_t w = in.width, h = in.height;
  const size_t n = static_cast<size_t>(w) * h;
  const uint8_t* src = in.yuyv.data();
  const int64_t ss = 2 * static_cast<int64_t>(w);
  std::vector<uint8_t> gray(n), cls(n), sat(n), hue(n);

  int32_t st = rvk_yuv422_split(src, ss, w, h, RVK_FORMAT_YUYV, nullptr, gray.data(), w, cls.data(),
                                w, sat.data(), w, hue.data(), w);
  if (st != RVK_OK) return st;

  size_t count[4] = {0, 0, 0, 0};
  for (uint8_t c : cls) ++count[c & 3];
  std::printf(
      "  default parameters; classes: FIELD %.1f%%  WHITE %.1f%%  BLACK %.1f%%  NONE %.1f%%\n",
      100.0 * count[RVK_CLASS_FIELD] / n, 100.0 * count[RVK_CLASS_WHITE] / n,
      100.0 * count[RVK_CLASS_BLACK] / n, 100.0 * count[RVK_CLASS_NONE] / n);

  // Hue as a rainbow whose brightness is the saturation (x2, clamped): uncoloured pixels, whose
  // hue means little, stay dark.
  std::vector<uint8_t> hue_rgb(3 * n);
  for (size_t i = 0; i < n; ++i) {
    const Rgb8 c = hsv_to_rgb(hue[i], 255, std::min(255, 2 * sat[i]));
    hue_rgb[3 * i] = c.r;
    hue_rgb[3 * i + 1] = c.g;
    hue_rgb[3 * i + 2] = c.b;
  }
  if ((st = save_rgb(opt, in, "input", yuyv_to_rgb(src, w, h), w, h)) != RVK_OK ||
      (st = save_gray(opt, in, "gray", gray, w, h)) != RVK_OK ||
      (st = save_rgb(opt, in, "class", colourise(cls, w, h, class_colour), w, h, class_legend())) !=
          RVK_OK ||
      (st = save_gray(opt, in, "saturation", sat, w, h)) != RVK_OK ||
      (st = save_rgb(opt, in, "hue", hue_rgb, w, h, hue_legend(kSplitHueText))) != RVK_OK)
    return st;

  print_timing_header();
  auto split = [&](bool with_cls, bool with_sat_hue) {
    return [=, &gray, &cls, &sat, &hue]() {
      return rvk_yuv422_split(
          src, ss, w, h, RVK_FORMAT_YUYV, nullptr, gray.data(), w, with_cls ? cls.data() : nullptr,
          w, with_sat_hue ? sat.data() : nullptr, w, with_sat_hue ? hue.data() : nullptr, w);
    };
  };
  if ((st = time_per_isa("split gray", RVK_KERNEL_SPLIT, opt.repeat, split(false, false))) !=
          RVK_OK ||
      (st = time_per_isa("split gray+class", RVK_KERNEL_SPLIT, opt.repeat, split(true, false))) !=
          RVK_OK ||
      (st = time_per_isa("split gray+class+sat+hue", RVK_KERNEL_SPLIT, opt.repeat,
                         split(true, true))) != RVK_OK)
    return st;
  return RVK_OK;
}

DemoRegistrar split_demo("split", 10, run_split);

}  // namespace
