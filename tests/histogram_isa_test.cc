// rvk_histogram: portable against a plain count written here, every SIMD path against portable
// (widths 1 ... 3 vectors + 2, heights 1 ... 5, frame sizes, padded strides, misaligned starts,
// rows that end at / start after an inaccessible page, random and structured content),
// rectangles, and every error.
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
using rvk_test::ScopedIsa;

std::vector<uint32_t> run(int32_t isa, const uint8_t* p, int64_t stride, int w, int h,
                          const rvk_rect* rect = nullptr) {
  ScopedIsa scope(isa);
  EXPECT_EQ(rvk_selected_isa(RVK_KERNEL_HISTOGRAM), isa);
  std::vector<uint32_t> hist(256, 0xDEADBEEF);
  EXPECT_EQ(rvk_histogram(p, stride, w, h, rect, hist.data()), RVK_OK);
  return hist;
}

class HistogramIsa : public rvk_test::IsaTest {};

TEST(HistogramPortable, EqualsPlainCount) {
  std::mt19937 rng(1);
  for (int w = 1; w <= 70; ++w)
    for (int h = 1; h <= 5; ++h)
      for (int pattern = 0; pattern < 6; ++pattern) {
        const int64_t stride = w + (w % 3);
        std::vector<uint8_t> buf(static_cast<size_t>(stride * h));
        fill_gray(buf.data(), stride, w, h, pattern, rng);
        EXPECT_EQ(run(RVK_ISA_PORTABLE, buf.data(), stride, w, h),
                  count_plainly(buf.data(), stride, w, h))
            << w << "x" << h << " pattern " << pattern;
      }
}

TEST_P(HistogramIsa, SmallSizesPageEndsAndPatterns) {
  std::mt19937 rng(2);
  for (int w = 1; w <= 3 * 32 + 2; ++w)
    for (int h = 1; h <= 5; ++h)
      for (auto mode : {GuardedPlane::kEndAtPage, GuardedPlane::kStartAtPage}) {
        GuardedPlane plane(static_cast<size_t>(w), h, mode);
        const int pattern = (w + h) % 6;
        fill_gray(plane.data(), plane.stride(), w, h, pattern, rng);
        const auto ref = count_plainly(plane.data(), plane.stride(), w, h);
        EXPECT_EQ(run(RVK_ISA_PORTABLE, plane.data(), plane.stride(), w, h), ref) << w << "x" << h;
        EXPECT_EQ(run(isa(), plane.data(), plane.stride(), w, h), ref) << w << "x" << h;
      }
}

TEST_P(HistogramIsa, FrameSizesStridesMisalignment) {
  std::mt19937 rng(3);
  const int sizes[][2] = {{320, 240}, {640, 480}, {1280, 960}, {333, 7}, {1, 999}};
  for (const auto& sz : sizes)
    for (int pad : {0, 1, 31, 64})
      for (int misalign : {0, 1, 17, 63}) {
        const int w = sz[0], h = sz[1];
        const int64_t stride = w + pad;
        std::vector<uint8_t> buf(static_cast<size_t>(stride * h + misalign));
        uint8_t* p = buf.data() + misalign;
        fill_gray(p, stride, w, h, (pad + misalign) % 6, rng);
        const auto ref = run(RVK_ISA_PORTABLE, p, stride, w, h);
        EXPECT_EQ(run(isa(), p, stride, w, h), ref) << w << "x" << h;
      }
}

TEST_P(HistogramIsa, Rectangles) {
  std::mt19937 rng(4);
  const int w = 101, h = 37;
  std::vector<uint8_t> buf(static_cast<size_t>(w * h));
  fill_gray(buf.data(), w, w, h, 0, rng);
  for (int iter = 0; iter < 500; ++iter) {
    rvk_rect r;
    r.x = static_cast<int32_t>(rng() % (w + 1));
    r.y = static_cast<int32_t>(rng() % (h + 1));
    r.width = static_cast<int32_t>(rng() % (w - r.x + 1));
    r.height = static_cast<int32_t>(rng() % (h - r.y + 1));
    const auto ref = count_plainly(buf.data() + r.y * w + r.x, w, r.width, r.height);
    EXPECT_EQ(run(RVK_ISA_PORTABLE, buf.data(), w, w, h, &r), ref);
    EXPECT_EQ(run(isa(), buf.data(), w, w, h, &r), ref);
  }
  // A rectangle that reaches the plane's last byte, on a page-end plane.
  GuardedPlane plane(64, 3, GuardedPlane::kEndAtPage);
  fill_gray(plane.data(), plane.stride(), 64, 3, 0, rng);
  const rvk_rect r{13, 1, 51, 2};
  EXPECT_EQ(run(isa(), plane.data(), plane.stride(), 64, 3, &r),
            count_plainly(plane.row(1) + 13, plane.stride(), 51, 2));
}

RVK_INSTANTIATE_FOR_SIMD_ISAS(HistogramIsa, RVK_KERNEL_HISTOGRAM);

TEST(HistogramApi, Errors) {
  uint8_t img[64] = {};
  uint32_t hist[256];
  std::memset(hist, 0x5A, sizeof hist);
  uint32_t untouched[256];
  std::memcpy(untouched, hist, sizeof hist);
  EXPECT_EQ(rvk_histogram(nullptr, 8, 8, 8, nullptr, hist), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_histogram(img, 8, 8, 8, nullptr, nullptr), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_histogram(img, 8, 0, 8, nullptr, hist), RVK_ERR_BAD_SIZE);
  EXPECT_EQ(rvk_histogram(img, 8, 8, -1, nullptr, hist), RVK_ERR_BAD_SIZE);
  EXPECT_EQ(rvk_histogram(img, 7, 8, 8, nullptr, hist), RVK_ERR_STRIDE_TOO_SMALL);
  EXPECT_EQ(rvk_histogram(img, -8, 8, 8, nullptr, hist), RVK_ERR_STRIDE_TOO_SMALL);
  EXPECT_EQ(rvk_histogram(img, INT64_MAX / 2, 8, 8, nullptr, hist), RVK_ERR_SIZE_OVERFLOW);
  const rvk_rect bad[] = {{-1, 0, 2, 2}, {0, -1, 2, 2},        {0, 0, -1, 2},
                          {0, 0, 2, -1}, {7, 0, 2, 2},         {0, 7, 2, 2},
                          {0, 0, 9, 1},  {INT32_MAX, 0, 1, 1}, {1, 1, INT32_MAX, 1}};
  for (const rvk_rect& r : bad) EXPECT_EQ(rvk_histogram(img, 8, 8, 8, &r, hist), RVK_ERR_BAD_PARAM);
  // hist inside the plane.
  alignas(4) uint8_t big[4096] = {};
  EXPECT_EQ(rvk_histogram(big, 64, 64, 64, nullptr, reinterpret_cast<uint32_t*>(big + 1024)),
            RVK_ERR_OVERLAP);
  EXPECT_EQ(std::memcmp(hist, untouched, sizeof hist), 0);
  // A region of more than UINT32_MAX pixels (an address that is never read: the check fails
  // first).
  const uint8_t* far = reinterpret_cast<const uint8_t*>(uintptr_t{1} << 20);
  EXPECT_EQ(rvk_histogram(far, 65536, 65536, 65537, nullptr, hist), RVK_ERR_SIZE_OVERFLOW);
  const rvk_rect huge{0, 0, 65536, 65536}, fits{1, 0, 65535, 65537};
  EXPECT_EQ(rvk_histogram(far, 65536, 65536, 65537, &huge, hist), RVK_ERR_SIZE_OVERFLOW);
  rvk_otsu_result res;
  res.struct_size = sizeof res;
  EXPECT_EQ(rvk_otsu_plane(far, 65536, 65536, 65537, &huge, &res), RVK_ERR_SIZE_OVERFLOW);
  EXPECT_EQ(rvk_otsu_plane(far, 65536, 65536, 65537, &fits, nullptr), RVK_ERR_NULL_POINTER);
  // An empty rectangle counts nothing.
  const rvk_rect empty{3, 3, 0, 5};
  ASSERT_EQ(rvk_histogram(img, 8, 8, 8, &empty, hist), RVK_OK);
  for (uint32_t c : hist) EXPECT_EQ(c, 0u);
  ASSERT_EQ(rvk_otsu_plane(img, 8, 8, 8, &empty, &res), RVK_OK);
  EXPECT_EQ(res.found, 0);
  EXPECT_EQ(rvk_otsu_plane(img, 8, 8, 8, &bad[0], &res), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(rvk_otsu_plane(nullptr, 8, 8, 8, nullptr, &res), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_otsu_plane(img, 8, 8, 8, nullptr, nullptr), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_otsu_plane(big, 64, 64, 64, nullptr, reinterpret_cast<rvk_otsu_result*>(big + 8)),
            RVK_ERR_BAD_STRUCT_SIZE);  // struct_size read from the (zero) plane bytes
  reinterpret_cast<rvk_otsu_result*>(big + 8)->struct_size = sizeof(rvk_otsu_result);
  EXPECT_EQ(rvk_otsu_plane(big, 64, 64, 64, nullptr, reinterpret_cast<rvk_otsu_result*>(big + 8)),
            RVK_ERR_OVERLAP);
}

}  // namespace
