// CNS C ABI: every error code in the documented order, nothing written on error, the
// struct_size rule, min_contrast range, overlap, and ISA introspection.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "tests/support/isa.h"

namespace {

TEST(CnsApi, Defaults) {
  rvk_cns_params p;
  EXPECT_EQ(rvk_cns_params_default(nullptr), RVK_ERR_NULL_POINTER);
  p.struct_size = sizeof p;
  ASSERT_EQ(rvk_cns_params_default(&p), RVK_OK);
  EXPECT_EQ(p.struct_size, sizeof(rvk_cns_params));
  EXPECT_EQ(p.min_contrast, 10);
}

TEST(CnsApi, ErrorsAndNoWriteOnError) {
  const int w = 16, h = 8;
  std::vector<uint8_t> src(w * h, 50), dst(2 * w * h, 0x77);
  const std::vector<uint8_t> untouched = dst;
  rvk_cns_params p;
  p.struct_size = sizeof p;
  rvk_cns_params_default(&p);
  const rvk_rect r = {0, 0, 4, 4};
  auto both = [&](int32_t expect, const uint8_t* s, int64_t ss, int32_t ww, int32_t hh,
                  const rvk_cns_params* pp, uint8_t* d, int64_t dss) {
    EXPECT_EQ(rvk_cns(s, ss, ww, hh, pp, d, dss), expect);
    EXPECT_EQ(rvk_cns_rois(s, ss, ww, hh, pp, &r, 1, d, dss), expect);
    EXPECT_EQ(dst, untouched);
  };
  both(RVK_ERR_NULL_POINTER, nullptr, w, w, h, &p, dst.data(), 2 * w);
  both(RVK_ERR_NULL_POINTER, src.data(), w, w, h, &p, nullptr, 2 * w);
  both(RVK_ERR_NULL_POINTER, nullptr, w, 0, h, &p, dst.data(), 2 * w);  // pointers first
  both(RVK_ERR_BAD_SIZE, src.data(), w, 0, h, &p, dst.data(), 2 * w);
  both(RVK_ERR_BAD_SIZE, src.data(), w, w, -1, &p, dst.data(), 2 * w);
  both(RVK_ERR_STRIDE_TOO_SMALL, src.data(), w - 1, w, h, &p, dst.data(), 2 * w);
  both(RVK_ERR_STRIDE_TOO_SMALL, src.data(), w, w, h, &p, dst.data(), 2 * w - 1);
  both(RVK_ERR_STRIDE_TOO_SMALL, src.data(), -w, w, h, &p, dst.data(), 2 * w);
  both(RVK_ERR_SIZE_OVERFLOW, src.data(), INT64_MAX / 2, w, h, &p, dst.data(), 2 * w);
  both(RVK_ERR_SIZE_OVERFLOW, src.data(), INT32_MAX, INT32_MAX, 3, &p, dst.data(), INT64_MAX / 2);
  rvk_cns_params bad = p;
  bad.min_contrast = -1;
  both(RVK_ERR_BAD_PARAM, src.data(), w, w, h, &bad, dst.data(), 2 * w);
  bad.min_contrast = 256;
  both(RVK_ERR_BAD_PARAM, src.data(), w, w, h, &bad, dst.data(), 2 * w);
  bad = p;
  for (uint32_t size : {0u, 2u, 6u, static_cast<uint32_t>(sizeof(p) + 4)}) {
    bad.struct_size = size;
    both(RVK_ERR_BAD_STRUCT_SIZE, src.data(), w, w, h, &bad, dst.data(), 2 * w);
  }
  // overlap: output over the input
  std::vector<uint8_t> buf(4 * w * h);
  both(RVK_ERR_OVERLAP, buf.data() + w, w, w, h, &p, buf.data(), 2 * w);
  // bad parameters come before overlap
  bad = p;
  bad.min_contrast = 300;
  both(RVK_ERR_BAD_PARAM, buf.data() + w, w, w, h, &bad, buf.data(), 2 * w);
}

TEST(CnsApi, RoisSpecificErrors) {
  const int w = 16, h = 8;
  std::vector<uint8_t> src(w * h, 50), dst(2 * w * h, 0x77);
  const std::vector<uint8_t> untouched = dst;
  const rvk_rect good = {1, 1, 3, 3}, neg_w = {0, 0, -1, 3}, neg_h = {0, 0, 3, -2};
  EXPECT_EQ(rvk_cns_rois(src.data(), w, w, h, nullptr, nullptr, 1, dst.data(), 2 * w),
            RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_cns_rois(src.data(), w, w, h, nullptr, nullptr, 0, dst.data(), 2 * w), RVK_OK);
  EXPECT_EQ(rvk_cns_rois(src.data(), w, w, h, nullptr, &good, 0, dst.data(), 2 * w), RVK_OK);
  EXPECT_EQ(rvk_cns_rois(src.data(), w, w, h, nullptr, &good, -1, dst.data(), 2 * w),
            RVK_ERR_BAD_SIZE);
  const rvk_rect two_bad[2] = {good, neg_w}, two_bad_h[2] = {good, neg_h};
  EXPECT_EQ(rvk_cns_rois(src.data(), w, w, h, nullptr, two_bad, 2, dst.data(), 2 * w),
            RVK_ERR_BAD_PARAM);
  EXPECT_EQ(rvk_cns_rois(src.data(), w, w, h, nullptr, two_bad_h, 2, dst.data(), 2 * w),
            RVK_ERR_BAD_PARAM);
  EXPECT_EQ(dst, untouched);  // nothing written, not even the good first rectangle
  // the rectangle array inside the output plane
  rvk_rect* inside = reinterpret_cast<rvk_rect*>(dst.data() + 16);
  std::memcpy(inside, &good, sizeof good);
  EXPECT_EQ(rvk_cns_rois(src.data(), w, w, h, nullptr, inside, 1, dst.data(), 2 * w),
            RVK_ERR_OVERLAP);
}

TEST(CnsApi, OlderStructGetsDefaultsAndNullParamsMeansDefaults) {
  const int w = 20, h = 6;
  std::vector<uint8_t> src(w * h);
  for (int i = 0; i < w * h; ++i) src[i] = static_cast<uint8_t>(i * 37);
  std::vector<uint8_t> a(2 * w * h), b(2 * w * h), c(2 * w * h);
  rvk_cns_params p;
  p.struct_size = sizeof p;
  rvk_cns_params_default(&p);
  p.struct_size = 4;  // only struct_size: min_contrast comes from the defaults
  p.min_contrast = 200;
  ASSERT_EQ(rvk_cns(src.data(), w, w, h, &p, a.data(), 2 * w), RVK_OK);
  ASSERT_EQ(rvk_cns(src.data(), w, w, h, nullptr, b.data(), 2 * w), RVK_OK);
  p.struct_size = sizeof p;
  ASSERT_EQ(rvk_cns(src.data(), w, w, h, &p, c.data(), 2 * w), RVK_OK);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(CnsApi, SelectedIsaFollowsTheRestriction) {
  for (int32_t isa : rvk_test::supported_isas(RVK_KERNEL_CNS)) {
    rvk_test::ScopedIsa scoped(isa);
    EXPECT_EQ(rvk_selected_isa(RVK_KERNEL_CNS), isa);
  }
}

}  // namespace
