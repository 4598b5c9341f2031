// CNS regions of interest: tiles of random rectangles reproduce the full-image output; bytes
// outside every rectangle are never touched; clipping, empty, outside and overlapping
// rectangles; several rectangles in one call; every ISA.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "tests/cns_test_util.h"
#include "tests/support/isa.h"

namespace {

using namespace cns_test;

class CnsRoi : public rvk_test::IsaTest {};

std::vector<uint8_t> full(const std::vector<uint8_t>& img, int w, int h) {
  std::vector<uint8_t> out(2 * img.size());
  EXPECT_EQ(rvk_cns(img.data(), w, w, h, nullptr, out.data(), 2 * w), RVK_OK);
  return out;
}

// Random tilings (a random grid of column and row cuts): every pixel is in exactly one tile;
// the union, written one call per tile or all tiles in one call, equals the full image.
TEST_P(CnsRoi, RandomTilingsReproduceTheFullImage) {
  rvk_test::ScopedIsa scoped(isa());
  std::mt19937 rng(11);
  for (auto wh : {std::pair<int, int>{640, 480}, {37, 23}, {3, 3}, {1, 5}, {97, 2}}) {
    const int w = wh.first, h = wh.second;
    std::vector<uint8_t> img(static_cast<size_t>(w) * h);
    fill(img.data(), w, w, h, kRandom, 5);
    const auto ref = full(img, w, h);
    ASSERT_EQ(ref, spec_cns(img.data(), w, w, h, 10));
    for (int rep = 0; rep < 6; ++rep) {
      std::vector<int> xs = {0, w}, ys = {0, h};
      for (int i = 0; i < 1 + static_cast<int>(rng() % 12); ++i)
        xs.push_back(static_cast<int>(rng() % static_cast<uint64_t>(w)));
      for (int i = 0; i < 1 + static_cast<int>(rng() % 9); ++i)
        ys.push_back(static_cast<int>(rng() % static_cast<uint64_t>(h)));
      std::sort(xs.begin(), xs.end());
      std::sort(ys.begin(), ys.end());
      std::vector<rvk_rect> tiles;
      for (size_t j = 0; j + 1 < ys.size(); ++j)
        for (size_t i = 0; i + 1 < xs.size(); ++i)
          tiles.push_back({xs[i], ys[j], xs[i + 1] - xs[i], ys[j + 1] - ys[j]});
      std::vector<uint8_t> one(ref.size(), 0x5A), many(ref.size(), 0x5A);
      for (const rvk_rect& t : tiles)
        ASSERT_EQ(rvk_cns_rois(img.data(), w, w, h, nullptr, &t, 1, one.data(), 2 * w), RVK_OK);
      ASSERT_EQ(rvk_cns_rois(img.data(), w, w, h, nullptr, tiles.data(),
                             static_cast<int32_t>(tiles.size()), many.data(), 2 * w),
                RVK_OK);
      ASSERT_EQ(one, ref) << w << "x" << h;
      ASSERT_EQ(many, ref) << w << "x" << h;
    }
  }
}

// Random rectangles (also partly or wholly outside, empty, overlapping): inside the clipped
// union the bytes are the full-image ones, everywhere else the canary survives (also in the
// row padding).
TEST_P(CnsRoi, OnlyInsideTheClippedRectanglesIsWritten) {
  rvk_test::ScopedIsa scoped(isa());
  std::mt19937 rng(3);
  const int w = 131, h = 47;
  const int64_t ds = 2 * w + 9;
  std::vector<uint8_t> img(static_cast<size_t>(w) * h);
  fill(img.data(), w, w, h, kNoisyRamp, 8);
  const auto ref = full(img, w, h);
  for (int rep = 0; rep < 200; ++rep) {
    std::vector<rvk_rect> rects(rng() % 6);
    for (auto& r : rects) {
      r.x = static_cast<int>(rng() % (w + 40)) - 20;
      r.y = static_cast<int>(rng() % (h + 40)) - 20;
      r.width = static_cast<int>(rng() % 70);
      r.height = static_cast<int>(rng() % 30);
    }
    if (rep == 0) rects.push_back({INT32_MAX - 5, 3, INT32_MAX, 10});  // x + width overflows
    if (rep == 1) rects.push_back({-5, -7, INT32_MAX, INT32_MAX});     // the whole image
    std::vector<uint8_t> out(ds * h, 0xC3);
    ASSERT_EQ(rvk_cns_rois(img.data(), w, w, h, nullptr, rects.data(),
                           static_cast<int32_t>(rects.size()), out.data(), ds),
              RVK_OK);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        bool inside = false;
        for (const auto& r : rects)
          inside |= x >= r.x && y >= r.y && int64_t(x) < int64_t(r.x) + r.width &&
                    int64_t(y) < int64_t(r.y) + r.height;
        for (int c = 0; c < 2; ++c)
          ASSERT_EQ(out[y * ds + 2 * x + c], inside ? ref[2 * (y * w + x) + c] : 0xC3)
              << "rep " << rep << " x=" << x << " y=" << y;
      }
    for (int y = 0; y < h; ++y)
      for (int64_t x = 2 * w; x < ds; ++x) ASSERT_EQ(out[y * ds + x], 0xC3);
  }
}

// The typical candidate load: 20 boxes of 64x64 on a real-sized frame.
TEST_P(CnsRoi, TwentyCandidateBoxes) {
  rvk_test::ScopedIsa scoped(isa());
  const int w = 640, h = 480;
  std::vector<uint8_t> img(w * h);
  fill(img.data(), w, w, h, kRandom, 21);
  const auto ref = full(img, w, h);
  std::vector<rvk_rect> rects;
  for (int i = 0; i < 20; ++i)
    rects.push_back({(i * 97) % (w - 32) - 16, (i * 61) % (h - 32) - 8, 64, 64});
  std::vector<uint8_t> out(ref.size(), 0);
  ASSERT_EQ(rvk_cns_rois(img.data(), w, w, h, nullptr, rects.data(), 20, out.data(), 2 * w),
            RVK_OK);
  for (const auto& r : rects)
    for (int y = std::max(0, r.y); y < std::min(h, r.y + r.height); ++y)
      ASSERT_EQ(
          0, std::memcmp(&out[2 * (y * w + std::max(0, r.x))], &ref[2 * (y * w + std::max(0, r.x))],
                         2 * (std::min(w, r.x + r.width) - std::max(0, r.x))));
}

RVK_INSTANTIATE_FOR_ALL_ISAS(CnsRoi, RVK_KERNEL_CNS);

}  // namespace
