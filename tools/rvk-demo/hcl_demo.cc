// The HCL demo (SPEC §2): the default class set's 8/8/8 table (built once on every core, timed)
// applied to the frame, the per-pixel H, C, L planes, and timings of build and apply per ISA.
//
// Pictures (bindings/python/rvk/demo.py writes the same pixels):
//   <name>_hcl_class.png  each pixel the colour of its class id, hcl_class_colour() below:
//                         FIELD green, WHITE white, BLACK black, ORANGE orange, YELLOW yellow,
//                         0 (no class) mid grey, ids 6 ... 15 (custom sets) their own colours.
//   <name>_hcl_h.png      the hue as a rainbow whose brightness is min(255, 2 * C), as the split
//                         demo's hue picture: uncoloured pixels, whose hue means little, stay dark.
//   <name>_hcl_c.png      colourfulness C as 8-bit gray.
//   <name>_hcl_l.png      lightness L as 8-bit gray.
// The two colour pictures carry a legend strip (demo.h with_legend): the class colours, and the
// hue wheel with "the HCL hue is the RGB hue: the field is green".
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include "tools/rvk-demo/demo.h"

namespace {

using namespace rvk_demo;

// Colour of a class id (0 ... 15; larger values cannot come from a table, they get grey too).
Rgb8 hcl_class_colour(uint8_t id) {
  static const Rgb8 palette[16] = {
      {128, 128, 128},  // 0: no class
      {255, 255, 255},  // RVK_HCL_CLASS_WHITE
      {0, 0, 0},        // RVK_HCL_CLASS_BLACK
      {0, 160, 0},      // RVK_HCL_CLASS_FIELD (the split demo's field green)
      {255, 128, 0},    // RVK_HCL_CLASS_ORANGE
      {255, 255, 0},    // RVK_HCL_CLASS_YELLOW
      {255, 0, 0},     {0, 0, 255},  {0, 255, 255},   {255, 0, 255}, {128, 0, 255},
      {0, 128, 255},   {128, 64, 0}, {255, 128, 192}, {0, 255, 128}, {128, 128, 0},
  };
  return id < 16 ? palette[id] : palette[0];
}

int run_hcl(const DemoInput& in, const DemoOptions& opt) {
  using clock = std::chrono::steady_clock;
  const int32_t w = in.width, h = in.height;
  const size_t n = static_cast<size_t>(w) * h;
  const uint8_t* src = in.yuyv.data();
  const int64_t ss = 2 * static_cast<int64_t>(w);
  constexpr int32_t kBits = 8;

  rvk_hcl_classes cs;
  cs.struct_size = sizeof cs;
  int32_t st = rvk_hcl_classes_default(&cs);
  int64_t table_bytes = 0;
  if (st == RVK_OK) st = rvk_hcl_table_size(kBits, kBits, kBits, &table_bytes);
  if (st != RVK_OK) return st;
  std::vector<uint8_t> table(static_cast<size_t>(table_bytes));
  const auto t0 = clock::now();
  if ((st = rvk_hcl_table_build(&cs, kBits, kBits, kBits, 0, table.data(), table_bytes)) != RVK_OK)
    return st;
  const double build_ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count();

  std::vector<uint8_t> cls(n), hue(n), chroma(n), light(n);
  if ((st = rvk_hcl_apply(src, ss, w, h, RVK_FORMAT_YUYV, table.data(), table_bytes, kBits, kBits,
                          kBits, cls.data(), w)) != RVK_OK ||
      (st = rvk_hcl_planes(src, ss, w, h, RVK_FORMAT_YUYV, hue.data(), w, chroma.data(), w,
                           light.data(), w)) != RVK_OK)
    return st;

  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  std::printf("  default classes, 8/8/8 table (16 MiB) built in %.1f ms (%s, %u threads)\n",
              build_ms, rvk_isa_name(rvk_selected_isa(RVK_KERNEL_HCL_BUILD)), std::min(cores, 64u));
  size_t count[16] = {};
  for (uint8_t c : cls) ++count[c & 15];
  std::printf(
      "  classes: WHITE %.1f%%  BLACK %.1f%%  FIELD %.1f%%  ORANGE %.1f%%  YELLOW %.1f%%  none "
      "%.1f%%\n",
      100.0 * count[RVK_HCL_CLASS_WHITE] / n, 100.0 * count[RVK_HCL_CLASS_BLACK] / n,
      100.0 * count[RVK_HCL_CLASS_FIELD] / n, 100.0 * count[RVK_HCL_CLASS_ORANGE] / n,
      100.0 * count[RVK_HCL_CLASS_YELLOW] / n, 100.0 * count[0] / n);

  std::vector<uint8_t> hue_rgb(3 * n);
  for (size_t i = 0; i < n; ++i) {
    const Rgb8 c = hsv_to_rgb(hue[i], 255, std::min(255, 2 * chroma[i]));
    hue_rgb[3 * i] = c.r;
    hue_rgb[3 * i + 1] = c.g;
    hue_rgb[3 * i + 2] = c.b;
  }
  const std::vector<LegendEntry> class_legend = {
      {true, hcl_class_colour(RVK_HCL_CLASS_FIELD), "field"},
      {true, hcl_class_colour(RVK_HCL_CLASS_WHITE), "white"},
      {true, hcl_class_colour(RVK_HCL_CLASS_BLACK), "black"},
      {true, hcl_class_colour(RVK_HCL_CLASS_ORANGE), "orange"},
      {true, hcl_class_colour(RVK_HCL_CLASS_YELLOW), "yellow"},
      {true, hcl_class_colour(0), "none"}};
  if ((st = save_rgb(opt, in, "hcl_class", colourise(cls, w, h, hcl_class_colour), w, h,
                     class_legend)) != RVK_OK ||
      (st = save_rgb(opt, in, "hcl_h", hue_rgb, w, h,
                     hue_legend("hcl hue h (of rgb): field is green; dark = low c"))) != RVK_OK ||
      (st = save_gray(opt, in, "hcl_c", chroma, w, h)) != RVK_OK ||
      (st = save_gray(opt, in, "hcl_l", light, w, h)) != RVK_OK)
    return st;

  // A build is the work of ~16M colours: at most 5 timed repetitions per ISA.
  print_timing_header();
  if ((st = time_per_isa(
           "hcl build 8/8/8 (all cores)", RVK_KERNEL_HCL_BUILD, std::min(opt.repeat, 5),
           [&]() {
             return rvk_hcl_table_build(&cs, kBits, kBits, kBits, 0, table.data(), table_bytes);
           })) != RVK_OK ||
      (st = time_per_isa("hcl apply 8/8/8", RVK_KERNEL_HCL_APPLY, opt.repeat,
                         [&]() {
                           return rvk_hcl_apply(src, ss, w, h, RVK_FORMAT_YUYV, table.data(),
                                                table_bytes, kBits, kBits, kBits, cls.data(), w);
                         })) != RVK_OK ||
      (st = time_per_isa("hcl planes h+c+l", RVK_KERNEL_HCL_PLANES, opt.repeat, [&]() {
         return rvk_hcl_planes(src, ss, w, h, RVK_FORMAT_YUYV, hue.data(), w, chroma.data(), w,
                               light.data(), w);
       })) != RVK_OK)
    return st;
  return RVK_OK;
}

DemoRegistrar hcl_demo("hcl", 30, run_hcl);

}  // namespace
