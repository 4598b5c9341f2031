// rvk_histogram_with_scratch / rvk_otsu_plane_with_scratch: the pair-table path against a plain
// count and against rvk_histogram on every ISA (every width 1 ... 3 vectors + 2 on regions
// big enough for the table, odd widths, a last row that ends at an inaccessible page, padded
// and misaligned strides, frame sizes, all-equal planes of more than 2 * 65535 pixels, random
// and structured content, rectangles, scratch of any alignment and content), the small-region
// fallback, and every error.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "rvk/rvk.h"
#include "tests/support/gray_patterns.h"
#include "tests/support/isa.h"
#include "tests/support/page_buffer.h"

namespace {

using rvk_test::count_plainly;
using rvk_test::fill_gray;
using rvk_test::GuardedPlane;
using rvk_test::GuardedRow;
using rvk_test::ScopedIsa;

// Regions of at least this many pixels take the pair table (kernels/common/histogram.h).
constexpr int kPairMinPixels = 98304;

// A scratch buffer of the asked size at `misalign` bytes past a 64-byte boundary, filled with
// garbage (the functions must not depend on its content).
class Scratch {
 public:
  explicit Scratch(int misalign = 0, uint8_t garbage = 0xA5)
      : buf_(static_cast<size_t>(rvk_histogram_scratch_bytes()) + 128, garbage) {
    const uintptr_t a = reinterpret_cast<uintptr_t>(buf_.data());
    p_ = buf_.data() + ((64 - a % 64) % 64) + misalign;
  }
  void* data() { return p_; }
  int64_t size() const { return rvk_histogram_scratch_bytes(); }

 private:
  std::vector<uint8_t> buf_;
  uint8_t* p_;
};

std::vector<uint32_t> run_scratch(const uint8_t* p, int64_t stride, int w, int h,
                                  const rvk_rect* rect = nullptr, int misalign = 0) {
  Scratch s(misalign);
  std::vector<uint32_t> hist(256, 0xDEADBEEF);
  EXPECT_EQ(rvk_histogram_with_scratch(p, stride, w, h, rect, hist.data(), s.data(), s.size()),
            RVK_OK);
  return hist;
}

std::vector<uint32_t> run_banks(int32_t isa, const uint8_t* p, int64_t stride, int w, int h,
                                const rvk_rect* rect = nullptr) {
  ScopedIsa scope(isa);
  std::vector<uint32_t> hist(256, 0xDEADBEEF);
  EXPECT_EQ(rvk_histogram(p, stride, w, h, rect, hist.data()), RVK_OK);
  return hist;
}

TEST(HistogramScratch, SizeIsStable) {
  EXPECT_GE(rvk_histogram_scratch_bytes(), 65536 * 4);
  EXPECT_EQ(rvk_histogram_scratch_bytes(), rvk_histogram_scratch_bytes());
}

// Every width 1 ... 3 * 32 + 2 on a region just above the pair threshold, the last row ending
// at an inaccessible page (stride = width) or padded; each pattern.
TEST(HistogramScratch, AllWidthsPageEndEqualsPlainCount) {
  std::mt19937 rng(11);
  for (int w = 1; w <= 3 * 32 + 2; ++w) {
    const int h = (kPairMinPixels + w - 1) / w + (w % 3);
    const int pattern = w % rvk_test::kGrayPatterns;
    GuardedRow row(static_cast<size_t>(w) * h);
    fill_gray(row.data(), w, w, h, pattern, rng);
    EXPECT_EQ(run_scratch(row.data(), w, w, h), count_plainly(row.data(), w, w, h)) << w;
    const int64_t stride = w + 1 + w % 5;
    std::vector<uint8_t> buf(static_cast<size_t>(stride * h));
    fill_gray(buf.data(), stride, w, h, (pattern + 1) % rvk_test::kGrayPatterns, rng);
    EXPECT_EQ(run_scratch(buf.data(), stride, w, h, nullptr, w % 64),
              count_plainly(buf.data(), stride, w, h))
        << w;
  }
}

// Rows that each end at (or start after) an inaccessible page.
TEST(HistogramScratch, GuardedRows) {
  std::mt19937 rng(12);
  for (int w : {255, 256, 257, 333, 600})
    for (auto mode : {GuardedPlane::kEndAtPage, GuardedPlane::kStartAtPage}) {
      const int h = kPairMinPixels / w + 1;
      GuardedPlane plane(static_cast<size_t>(w), h, mode);
      fill_gray(plane.data(), plane.stride(), w, h, w % rvk_test::kGrayPatterns, rng);
      EXPECT_EQ(run_scratch(plane.data(), plane.stride(), w, h),
                count_plainly(plane.data(), plane.stride(), w, h))
          << w;
    }
}

// All-equal planes: one cell takes every pair (more than 2 * 65535 pixels; 1280 x 960 too).
TEST(HistogramScratch, AllEqualLargePlanes) {
  const int sizes[][2] = {{641, 480}, {1280, 960}, {1, 200000}, {3, 70001}};
  for (const auto& sz : sizes)
    for (int v : {0, 1, 128, 255}) {
      const int w = sz[0], h = sz[1];
      std::vector<uint8_t> buf(static_cast<size_t>(w) * h, static_cast<uint8_t>(v));
      const auto hist = run_scratch(buf.data(), w, w, h);
      for (int i = 0; i < 256; ++i)
        EXPECT_EQ(hist[i], i == v ? static_cast<uint32_t>(w) * h : 0u) << w << "x" << h;
    }
}

class HistogramScratchIsa : public rvk_test::IsaTest {};

// The scratch path equals rvk_histogram on the portable path and on this ISA, on frame sizes,
// padded strides, misaligned starts and scratch, and small regions (the bank fallback).
TEST_P(HistogramScratchIsa, EqualsBanksOnFramesStridesMisalignment) {
  std::mt19937 rng(13);
  const int sizes[][2] = {{320, 240}, {640, 480}, {1280, 960}, {333, 177}, {1, 99999}, {100, 7}};
  for (const auto& sz : sizes)
    for (int pad : {0, 1, 31})
      for (int misalign : {0, 1, 17}) {
        const int w = sz[0], h = sz[1];
        const int64_t stride = w + pad;
        std::vector<uint8_t> buf(static_cast<size_t>(stride * h + misalign));
        uint8_t* p = buf.data() + misalign;
        fill_gray(p, stride, w, h, (pad + misalign + w) % rvk_test::kGrayPatterns, rng);
        const auto ref = run_banks(RVK_ISA_PORTABLE, p, stride, w, h);
        EXPECT_EQ(run_banks(isa(), p, stride, w, h), ref);
        ScopedIsa scope(isa());
        EXPECT_EQ(run_scratch(p, stride, w, h, nullptr, misalign), ref) << w << "x" << h;
      }
}

TEST_P(HistogramScratchIsa, RectanglesAndOtsu) {
  std::mt19937 rng(14);
  const int w = 640, h = 480;
  std::vector<uint8_t> buf(static_cast<size_t>(w * h));
  for (int iter = 0; iter < 40; ++iter) {
    fill_gray(buf.data(), w, w, h, iter % rvk_test::kGrayPatterns, rng);
    rvk_rect r;
    r.x = static_cast<int32_t>(rng() % 200);
    r.y = static_cast<int32_t>(rng() % 100);
    r.width = static_cast<int32_t>(rng() % (w - r.x + 1));
    r.height = static_cast<int32_t>(rng() % (h - r.y + 1));
    if (iter % 4 == 0) r = rvk_rect{static_cast<int32_t>(iter), 1, w - iter, h - 1};
    ScopedIsa scope(isa());
    const auto ref = count_plainly(buf.data() + r.y * w + r.x, w, r.width, r.height);
    EXPECT_EQ(run_scratch(buf.data(), w, w, h, &r, iter % 64), ref);
    rvk_otsu_result a, b;
    std::memset(&a, 0, sizeof a);
    std::memset(&b, 0x7F, sizeof b);
    a.struct_size = b.struct_size = sizeof a;
    Scratch s(iter % 64, static_cast<uint8_t>(iter));
    ASSERT_EQ(rvk_otsu_plane(buf.data(), w, w, h, &r, &a), RVK_OK);
    ASSERT_EQ(rvk_otsu_plane_with_scratch(buf.data(), w, w, h, &r, &b, s.data(), s.size()), RVK_OK);
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << iter;
    ASSERT_EQ(rvk_otsu_plane_with_scratch(buf.data(), w, w, h, nullptr, &b, s.data(), s.size()),
              RVK_OK);
    ASSERT_EQ(rvk_otsu_plane(buf.data(), w, w, h, nullptr, &a), RVK_OK);
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << iter;
  }
}

RVK_INSTANTIATE_FOR_SIMD_ISAS(HistogramScratchIsa, RVK_KERNEL_HISTOGRAM);

TEST(HistogramScratchApi, Errors) {
  std::vector<uint8_t> img(640 * 480, 7);
  Scratch s;
  const int64_t n = s.size();
  uint32_t hist[256];
  std::memset(hist, 0x5A, sizeof hist);
  uint32_t untouched[256];
  std::memcpy(untouched, hist, sizeof hist);
  const uint8_t* p = img.data();
  // The rvk_histogram errors, in its order, before any scratch check.
  EXPECT_EQ(rvk_histogram_with_scratch(nullptr, 640, 640, 480, nullptr, hist, s.data(), n),
            RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_histogram_with_scratch(p, 640, 640, 480, nullptr, nullptr, s.data(), n),
            RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_histogram_with_scratch(p, 640, 640, 480, nullptr, hist, nullptr, n),
            RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_histogram_with_scratch(p, 640, 0, 480, nullptr, hist, s.data(), 0),
            RVK_ERR_BAD_SIZE);
  EXPECT_EQ(rvk_histogram_with_scratch(p, 639, 640, 480, nullptr, hist, s.data(), 0),
            RVK_ERR_STRIDE_TOO_SMALL);
  EXPECT_EQ(rvk_histogram_with_scratch(p, INT64_MAX / 2, 8, 8, nullptr, hist, s.data(), n),
            RVK_ERR_SIZE_OVERFLOW);
  const rvk_rect bad{600, 0, 41, 1};
  EXPECT_EQ(rvk_histogram_with_scratch(p, 640, 640, 480, &bad, hist, s.data(), 0),
            RVK_ERR_BAD_PARAM);
  const uint8_t* far = reinterpret_cast<const uint8_t*>(uintptr_t{1} << 20);
  EXPECT_EQ(rvk_histogram_with_scratch(far, 65536, 65536, 65537, nullptr, hist, s.data(), n),
            RVK_ERR_SIZE_OVERFLOW);
  // Scratch too small (also for small regions, which do not use it).
  for (int64_t bytes : {int64_t{-1}, int64_t{0}, n - 1})
    EXPECT_EQ(rvk_histogram_with_scratch(p, 640, 640, 480, nullptr, hist, s.data(), bytes),
              RVK_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(rvk_histogram_with_scratch(p, 8, 8, 8, nullptr, hist, s.data(), n - 1),
            RVK_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(std::memcmp(hist, untouched, sizeof hist), 0);
  // Overlaps: scratch with the plane, scratch with hist, hist with the plane.
  std::vector<uint8_t> big(static_cast<size_t>(n) * 2 + 4096);
  EXPECT_EQ(rvk_histogram_with_scratch(big.data(), 1024, 1024, 100, nullptr, hist,
                                       big.data() + 1024 * 99 + 1000, n),
            RVK_ERR_OVERLAP);
  EXPECT_EQ(rvk_histogram_with_scratch(p, 640, 640, 480, nullptr,
                                       reinterpret_cast<uint32_t*>(big.data() + 64), big.data(), n),
            RVK_ERR_OVERLAP);
  EXPECT_EQ(rvk_histogram_with_scratch(big.data(), 1024, 1024, 4, nullptr,
                                       reinterpret_cast<uint32_t*>(big.data() + 2048), s.data(), n),
            RVK_ERR_OVERLAP);
  // Just clear of each other: fine (scratch right after the plane, hist right after scratch).
  uint8_t* after = big.data() + 1024 * 100;
  EXPECT_EQ(rvk_histogram_with_scratch(big.data(), 1024, 1024, 100, nullptr,
                                       reinterpret_cast<uint32_t*>(after + n), after, n),
            RVK_OK);
  // A larger scratch_bytes is fine.
  EXPECT_EQ(rvk_histogram_with_scratch(p, 640, 640, 480, nullptr, hist, s.data(), INT64_MAX),
            RVK_OK);
  EXPECT_EQ(hist[7], 640u * 480u);

  rvk_otsu_result res;
  std::memset(&res, 0, sizeof res);
  res.struct_size = sizeof res;
  EXPECT_EQ(rvk_otsu_plane_with_scratch(nullptr, 640, 640, 480, nullptr, &res, s.data(), n),
            RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_otsu_plane_with_scratch(p, 640, 640, 480, nullptr, nullptr, s.data(), n),
            RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_otsu_plane_with_scratch(p, 640, 640, 480, nullptr, &res, nullptr, n),
            RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_otsu_plane_with_scratch(p, 640, 640, -1, nullptr, &res, s.data(), n),
            RVK_ERR_BAD_SIZE);
  EXPECT_EQ(rvk_otsu_plane_with_scratch(p, 640, 640, 480, &bad, &res, s.data(), n),
            RVK_ERR_BAD_PARAM);
  EXPECT_EQ(rvk_otsu_plane_with_scratch(p, 640, 640, 480, nullptr, &res, s.data(), n - 1),
            RVK_ERR_BUFFER_TOO_SMALL);
  rvk_otsu_result odd = res;
  odd.struct_size = 6;
  EXPECT_EQ(rvk_otsu_plane_with_scratch(p, 640, 640, 480, nullptr, &odd, s.data(), n),
            RVK_ERR_BAD_STRUCT_SIZE);
  auto* inside = reinterpret_cast<rvk_otsu_result*>(big.data() + 1000);
  inside->struct_size = sizeof(rvk_otsu_result);
  EXPECT_EQ(rvk_otsu_plane_with_scratch(p, 640, 640, 480, nullptr, inside, big.data(), n),
            RVK_ERR_OVERLAP);
  EXPECT_EQ(
      rvk_otsu_plane_with_scratch(big.data(), 1024, 1024, 100, nullptr, &res, big.data() + 5000, n),
      RVK_ERR_OVERLAP);
  EXPECT_EQ(res.found, 0);  // nothing written on the errors
  EXPECT_EQ(rvk_otsu_plane_with_scratch(p, 640, 640, 480, nullptr, &res, s.data(), n), RVK_OK);
  EXPECT_EQ(res.found, 0);
  EXPECT_EQ(res.count_dark, 640u * 480u);
  EXPECT_EQ(res.mean_dark, 7.0);
}

}  // namespace
