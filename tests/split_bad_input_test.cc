// Every error the split can return, each with the exact status and no output byte changed.
#include <gtest/gtest.h>

#include <climits>
#include <cstring>
#include <functional>
#include <vector>

#include "rvk/rvk.h"

namespace rvk_test {
namespace {

struct Call {
  const uint8_t* src;
  int64_t src_stride;
  int32_t width, height, format;
  const rvk_split_params* params;
  uint8_t *gray, *cls, *sat, *hue;
  int64_t gray_stride, cls_stride, sat_stride, hue_stride;
  int32_t run() const {
    return rvk_yuv422_split(src, src_stride, width, height, format, params, gray, gray_stride, cls,
                            cls_stride, sat, sat_stride, hue, hue_stride);
  }
};

class SplitBadInput : public ::testing::Test {
 protected:
  static constexpr int W = 8, H = 4;
  std::vector<uint8_t> src = std::vector<uint8_t>(W * H * 2, 77);
  std::vector<uint8_t> out = std::vector<uint8_t>(4 * W * H + 64, 0xA5);
  Call good() {
    return Call{src.data(),
                2 * W,
                W,
                H,
                RVK_FORMAT_YUYV,
                nullptr,
                out.data(),
                out.data() + W * H,
                out.data() + 2 * W * H,
                out.data() + 3 * W * H,
                W,
                W,
                W,
                W};
  }
  void expect(const Call& c, int32_t status, const char* what) {
    std::fill(out.begin(), out.end(), 0xA5);
    EXPECT_EQ(c.run(), status) << what << ": " << rvk_status_string(c.run());
    for (size_t i = 0; i < out.size(); ++i)
      if (out[i] != 0xA5) {
        ADD_FAILURE() << what << ": output byte " << i << " changed";
        break;
      }
  }
};

TEST_F(SplitBadInput, EveryErrorCode) {
  ASSERT_EQ(good().run(), RVK_OK);
  Call c;
  c = good();
  c.src = nullptr;
  expect(c, RVK_ERR_NULL_POINTER, "null src");
  c = good();
  c.gray = c.cls = c.sat = c.hue = nullptr;
  expect(c, RVK_ERR_NO_OUTPUT, "no output");
  c = good();
  c.width = 0;
  expect(c, RVK_ERR_BAD_SIZE, "zero width");
  c = good();
  c.height = 0;
  expect(c, RVK_ERR_BAD_SIZE, "zero height");
  c = good();
  c.width = -2;
  expect(c, RVK_ERR_BAD_SIZE, "negative width");
  c = good();
  c.height = -1;
  expect(c, RVK_ERR_BAD_SIZE, "negative height");
  c = good();
  c.width = 7;
  expect(c, RVK_ERR_ODD_WIDTH, "odd width");
  c = good();
  c.src_stride = 2 * W - 1;
  expect(c, RVK_ERR_STRIDE_TOO_SMALL, "short src stride");
  c = good();
  c.src_stride = -2 * W;
  expect(c, RVK_ERR_STRIDE_TOO_SMALL, "negative src stride");
  c = good();
  c.gray_stride = W - 1;
  expect(c, RVK_ERR_STRIDE_TOO_SMALL, "short gray stride");
  c = good();
  c.cls_stride = 0;
  expect(c, RVK_ERR_STRIDE_TOO_SMALL, "zero class stride");
  c = good();
  c.sat_stride = W - 1;
  expect(c, RVK_ERR_STRIDE_TOO_SMALL, "short sat stride");
  c = good();
  c.hue_stride = -1;
  expect(c, RVK_ERR_STRIDE_TOO_SMALL, "negative hue stride");
  c = good();
  c.src_stride = INT64_MAX / 2;
  expect(c, RVK_ERR_SIZE_OVERFLOW, "span overflow");
  c = good();
  c.height = INT32_MAX;
  c.src_stride = INT64_MAX / 1000;
  expect(c, RVK_ERR_SIZE_OVERFLOW, "rows overflow");
  c = good();
  c.format = 0;
  expect(c, RVK_ERR_BAD_FORMAT, "format 0");
  c = good();
  c.format = 3;
  expect(c, RVK_ERR_BAD_FORMAT, "format 3");

  rvk_split_params p;
  p.struct_size = sizeof p;
  rvk_split_params_default(&p);
  c = good();
  c.params = &p;
  for (uint32_t bad_size : {0u, 3u, 6u, static_cast<uint32_t>(sizeof p) + 4, 0xFFFFFFFFu}) {
    p.struct_size = bad_size;
    expect(c, RVK_ERR_BAD_STRUCT_SIZE, "struct_size");
  }
  struct {
    int32_t rvk_split_params::*field;
    int32_t value;
  } bad_params[] = {
      {&rvk_split_params::max_non_color_saturation, -1},
      {&rvk_split_params::max_non_color_saturation, 257},
      {&rvk_split_params::black_white_delimiter, -1},
      {&rvk_split_params::black_white_delimiter, 257},
      {&rvk_split_params::field_hue_min, -1},
      {&rvk_split_params::field_hue_min, 256},
      {&rvk_split_params::field_hue_max, -1},
      {&rvk_split_params::field_hue_max, 256},
      {&rvk_split_params::field_hue_max, INT32_MIN},
      {&rvk_split_params::max_non_color_saturation, INT32_MAX},
  };
  for (const auto& b : bad_params) {
    p.struct_size = sizeof p;
    rvk_split_params_default(&p);
    p.*(b.field) = b.value;
    expect(c, RVK_ERR_BAD_PARAM, "parameter out of range");
  }

  // Overlap: an output inside the input, and two outputs on the same bytes.
  c = good();
  c.gray = const_cast<uint8_t*>(src.data()) + 3;
  EXPECT_EQ(c.run(), RVK_ERR_OVERLAP);
  c = good();
  c.hue = c.sat + 1;
  expect(c, RVK_ERR_OVERLAP, "two outputs overlap");
}

TEST_F(SplitBadInput, SmallerOlderParamsGetDefaultsForMissingFields) {
  // An "older" struct that ends after black_white_delimiter: the hue range takes the defaults.
  rvk_split_params full, older;
  full.struct_size = sizeof full;
  rvk_split_params_default(&full);
  older.struct_size = sizeof older;
  rvk_split_params_default(&older);
  full.black_white_delimiter = older.black_white_delimiter = 90;
  older.struct_size = offsetof(rvk_split_params, field_hue_min);
  older.field_hue_min = 999;  // beyond struct_size: must be ignored, not rejected
  std::vector<uint8_t> a(W * H), b(W * H);
  Call c = good();
  c.gray = c.sat = c.hue = nullptr;
  c.params = &full;
  c.cls = a.data();
  ASSERT_EQ(c.run(), RVK_OK);
  c.params = &older;
  c.cls = b.data();
  ASSERT_EQ(c.run(), RVK_OK);
  EXPECT_EQ(a, b);
}

TEST(SplitDefaults, DefaultsFunction) {
  EXPECT_EQ(rvk_split_params_default(nullptr), RVK_ERR_NULL_POINTER);
  rvk_split_params p;
  std::memset(&p, 0xFF, sizeof p);
  p.struct_size = sizeof p;
  ASSERT_EQ(rvk_split_params_default(&p), RVK_OK);
  EXPECT_EQ(p.struct_size, sizeof p);
  EXPECT_EQ(p.max_non_color_saturation, 40);
  EXPECT_EQ(p.black_white_delimiter, 110);
  EXPECT_EQ(p.field_hue_min, 140);
  EXPECT_EQ(p.field_hue_max, 215);
}

}  // namespace
}  // namespace rvk_test
