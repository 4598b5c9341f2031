// The CNS demo (SPEC §3): the contrast-normalised Sobel of the frame's gray plane as a colour
// picture, gradient direction as hue and magnitude as brightness (as in B-Human's 2016 figure),
// for the whole frame and for a few rectangles (rvk_cns_rois), and timings per ISA.
//
// Pictures (bindings/python/rvk/demo.py writes the same pixels):
//   <name>_cns.png       every pixel: cns_colour(gx, gy) below.
//   <name>_cns_rois.png  the gray plane darkened to gray / 2; a 1-pixel white outline just
//                        outside each of cns_demo_rects(); then cns_colour of every pixel
//                        rvk_cns_rois wrote (into a zero-filled plane: a written pixel is never
//                        (0, 0), CNS bytes are 1 ... 255).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tools/rvk-demo/demo.h"

namespace {

using namespace rvk_demo;

constexpr double kPi = 3.14159265358979323846;

int isqrt(int n) {  // floor(sqrt(n)) for 0 <= n < 2^31, exact
  int r = static_cast<int>(std::sqrt(static_cast<double>(n)));
  while (r > 0 && r * r > n) --r;
  while ((r + 1) * (r + 1) <= n) ++r;
  return r;
}

// Colour of one output pixel (bytes b0 = gx + 128, b1 = gy + 128), an HSV colour with
//   hue   = floor(atan2(gy, gx) * 128 / pi + 0.5) mod 256 (256 = 360 degrees; 0 = red = brightness
//           growing rightwards, 64 = downwards, 128 = leftwards, 192 = upwards; never a tie
//           for integer gx, gy in -128 ... 127, so libm differences cannot change it)
//   value = min(255, floor(2 * sqrt(gx^2 + gy^2))) (a full-scale horizontal edge gives 254)
//   saturation 255; (128, 128), no gradient, is black.
Rgb8 cns_colour(int b0, int b1) {
  const int gx = b0 - 128, gy = b1 - 128;
  if (gx == 0 && gy == 0) return {0, 0, 0};
  const int hue = static_cast<int>(std::floor(std::atan2(gy, gx) * 128.0 / kPi + 0.5));
  const int value = std::min(255, isqrt(4 * (gx * gx + gy * gy)));
  return hsv_to_rgb(((hue % 256) + 256) % 256, 255, value);
}

// The rectangles of the _cns_rois picture. On a frame with known balls (the built-in frame, the
// README frames that show one): per ball, the rectangle rvk_ball_detect computes CNS of for that
// rough candidate with the default parameters (rvk_ball_detect_plan: the fit's window and radii
// around it, plus 15 columns for the vector lanes). Otherwise six fixed squares of side
// s = max(2, min(W, H) * 2 / 15) (64 at 640x480), centred at (W/2, H/2), (W/4, H/4),
// (3W/4, H/4), (W/4, 3H/4), (3W/4, 3H/4) and (0, H/2) (that one half outside the image, to
// show the clipping and the (128, 128) border). Integer division.
std::vector<rvk_rect> cns_demo_rects(const DemoInput& in) {
  std::vector<rvk_rect> r;
  for (const rvk_ball_candidate& c : demo_ball_candidates(in)) {
    rvk_rect rect;
    if (rvk_ball_detect_plan(&c, nullptr, nullptr, &rect) == RVK_OK) r.push_back(rect);
  }
  if (!r.empty()) return r;
  const int32_t w = in.width, h = in.height;
  const int32_t s = std::max(2, std::min(w, h) * 2 / 15);
  const int32_t centres[6][2] = {{w / 2, h / 2},     {w / 4, h / 4},         {3 * w / 4, h / 4},
                                 {w / 4, 3 * h / 4}, {3 * w / 4, 3 * h / 4}, {0, h / 2}};
  for (const auto& c : centres) r.push_back({c[0] - s / 2, c[1] - s / 2, s, s});
  return r;
}

// The timed ROI set: 20 rectangles of 64 x 64 on a 5 x 4 grid, centred at
// (W * (2i + 1) / 10, H * (2j + 1) / 8) (disjoint at 640x480; clipped on small frames).
std::vector<rvk_rect> timing_rects(int32_t w, int32_t h) {
  std::vector<rvk_rect> r;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 5; ++i)
      r.push_back({w * (2 * i + 1) / 10 - 32, h * (2 * j + 1) / 8 - 32, 64, 64});
  return r;
}

void put(std::vector<uint8_t>* rgb, size_t i, Rgb8 c) {
  (*rgb)[3 * i] = c.r;
  (*rgb)[3 * i + 1] = c.g;
  (*rgb)[3 * i + 2] = c.b;
}

int run_cns(const DemoInput& in, const DemoOptions& opt) {
  const int32_t w = in.width, h = in.height;
  const size_t n = static_cast<size_t>(w) * h;
  const int64_t ds = 2 * static_cast<int64_t>(w);
  std::vector<uint8_t> gray(n), grad(2 * n), roi(2 * n, 0);

  int32_t st = rvk_yuv422_split(in.yuyv.data(), 2 * static_cast<int64_t>(w), w, h, RVK_FORMAT_YUYV,
                                nullptr, gray.data(), w, nullptr, 0, nullptr, 0, nullptr, 0);
  if (st != RVK_OK) return st;
  if ((st = rvk_cns(gray.data(), w, w, h, nullptr, grad.data(), ds)) != RVK_OK) return st;
  const std::vector<rvk_rect> rects = cns_demo_rects(in);
  if ((st = rvk_cns_rois(gray.data(), w, w, h, nullptr, rects.data(),
                         static_cast<int32_t>(rects.size()), roi.data(), ds)) != RVK_OK)
    return st;

  std::vector<Rgb8> lut(65536);  // (b0 << 8) | b1 -> colour
  for (int i = 0; i < 65536; ++i) lut[i] = cns_colour(i >> 8, i & 255);

  std::vector<uint8_t> full(3 * n), rois(3 * n);
  size_t edges = 0;
  for (size_t i = 0; i < n; ++i) {
    put(&full, i, lut[(grad[2 * i] << 8) | grad[2 * i + 1]]);
    const uint8_t d = static_cast<uint8_t>(gray[i] / 2);
    put(&rois, i, {d, d, d});
    const int gx = grad[2 * i] - 128, gy = grad[2 * i + 1] - 128;
    if (gx * gx + gy * gy >= 32 * 32) ++edges;
  }
  for (const rvk_rect& r : rects) {  // outlines one pixel outside each rectangle, clipped
    for (int32_t y = r.y - 1; y <= r.y + r.height; ++y)
      for (int32_t x = r.x - 1; x <= r.x + r.width; ++x) {
        const bool edge = y == r.y - 1 || y == r.y + r.height || x == r.x - 1 || x == r.x + r.width;
        if (edge && x >= 0 && x < w && y >= 0 && y < h)
          put(&rois, static_cast<size_t>(y) * w + x, {255, 255, 255});
      }
  }
  for (size_t i = 0; i < n; ++i)
    if (roi[2 * i] | roi[2 * i + 1]) put(&rois, i, lut[(roi[2 * i] << 8) | roi[2 * i + 1]]);

  std::printf(
      "  min_contrast 10; pixels with |(gx, gy)| >= 32: %.1f%%; %zu rectangles of %dx%d%s\n",
      100.0 * edges / n, rects.size(), rects[0].width, rects[0].height,
      demo_ball_candidates(in).empty() ? "" : " (rvk_ball_detect's, around the ball candidates)");
  // The direction wheel: the colour of a full-scale gradient pointing each way.
  std::vector<LegendEntry> legend = {
      {true, cns_colour(255, 128), "brighter to the right"},
      {true, cns_colour(128, 255), "down"},
      {true, cns_colour(1, 128), "left"},
      {true, cns_colour(128, 1), "up"},
      {false, {0, 0, 0}, "brightness = edge strength, black = flat"}};
  std::vector<LegendEntry> rois_legend = legend;
  rois_legend.push_back({true, {255, 255, 255}, "rectangle (outline)"});
  if ((st = save_rgb(opt, in, "cns", full, w, h, legend)) != RVK_OK ||
      (st = save_rgb(opt, in, "cns_rois", rois, w, h, rois_legend)) != RVK_OK)
    return st;

  print_timing_header();
  const std::vector<rvk_rect> timed = timing_rects(w, h);
  if ((st = time_per_isa(
           "cns full frame", RVK_KERNEL_CNS, opt.repeat,
           [&]() { return rvk_cns(gray.data(), w, w, h, nullptr, grad.data(), ds); })) != RVK_OK ||
      (st = time_per_isa("cns 20 ROIs 64x64", RVK_KERNEL_CNS, opt.repeat, [&]() {
         return rvk_cns_rois(gray.data(), w, w, h, nullptr, timed.data(),
                             static_cast<int32_t>(timed.size()), roi.data(), ds);
       })) != RVK_OK)
    return st;
  return RVK_OK;
}

DemoRegistrar cns_demo("cns", 20, run_cns);

}  // namespace
