// include/rvk/rvk.hpp: the header-only C++ layer gives the C functions' results, throws
// rvk::error or sets a std::error_code (the caller's choice), and its owners free what they hold.
#include "rvk/rvk.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

namespace {

constexpr int W = 64, H = 48;

std::vector<uint8_t> demo_frame() {
  std::vector<uint8_t> f(size_t(W) * H * 2);
  EXPECT_EQ(rvk_render_demo_frame(W, H, f.data(), 2 * W), RVK_OK);
  return f;
}

TEST(RvkHpp, SplitEqualsTheCCall) {
  const std::vector<uint8_t> frame = demo_frame();
  std::vector<uint8_t> gray(W * H), cls(W * H), gray_c(W * H), cls_c(W * H);
  rvk::split(rvk::const_plane(frame.data(), 2 * W, W, H),
             {rvk::mut_plane::over(gray, W, W, H), rvk::mut_plane::over(cls, W, W, H), {}, {}});
  ASSERT_EQ(rvk_yuv422_split(frame.data(), 2 * W, W, H, RVK_FORMAT_YUYV, nullptr, gray_c.data(), W,
                             cls_c.data(), W, nullptr, 0, nullptr, 0),
            RVK_OK);
  EXPECT_EQ(gray, gray_c);
  EXPECT_EQ(cls, cls_c);
  rvk_split_params p = rvk::split_defaults();
  EXPECT_EQ(p.field_hue_min, 140);
  EXPECT_EQ(p.struct_size, sizeof p);
}

TEST(RvkHpp, ExceptionsCarryStatusAndDetail) {
  std::vector<uint8_t> frame(size_t(W) * H * 2), gray(W * H);
  try {
    rvk::split(rvk::const_plane(frame.data(), 2 * W, W - 1, H),
               {rvk::mut_plane::over(gray, W, W, H), {}, {}, {}});
    FAIL() << "no exception";
  } catch (const rvk::error& e) {
    EXPECT_EQ(e.status(), RVK_ERR_ODD_WIDTH);
    EXPECT_EQ(e.code(), rvk::make_error_code(RVK_ERR_ODD_WIDTH));
    EXPECT_EQ(e.code().category().name(), std::string("rvk"));
    EXPECT_NE(std::string(e.what()).find("RVK_ERR_ODD_WIDTH"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("width = 63 is odd"), std::string::npos) << e.what();
    EXPECT_EQ(e.detail().rfind("rvk_yuv422_split: ", 0), 0u);
  }
  EXPECT_THROW(rvk::hcl_table::build(nullptr, 9, 8, 8), rvk::error);
  EXPECT_THROW(rvk::ball_table::load_file("/nonexistent-rvk/t.rvkball"), std::system_error);
}

TEST(RvkHpp, ErrorCodesInsteadOfExceptions) {
  std::vector<uint8_t> frame(size_t(W) * H * 2), gray(W * H);
  std::error_code ec = rvk::make_error_code(RVK_ERR_IO);  // cleared on success
  rvk::split(rvk::const_plane(frame.data(), 2 * W, W, H),
             {rvk::mut_plane::over(gray, W, W, H), {}, {}, {}}, nullptr, RVK_FORMAT_YUYV, ec);
  EXPECT_FALSE(ec);
  rvk::split(rvk::const_plane(frame.data(), 2 * W, W, H), {}, nullptr, RVK_FORMAT_YUYV, ec);
  EXPECT_EQ(ec.value(), RVK_ERR_NO_OUTPUT);
  EXPECT_EQ(ec.message(), rvk_status_string(RVK_ERR_NO_OUTPUT));
  rvk::ball_table t = rvk::ball_table::load_file("/nonexistent-rvk/t.rvkball", ec);
  EXPECT_EQ(ec.value(), RVK_ERR_IO);
  EXPECT_NE(rvk::last_error_detail().find("No such file or directory"), std::string::npos);
  rvk::hcl_table h = rvk::hcl_table::build(nullptr, 9, 8, 8, 0, ec);
  EXPECT_EQ(ec.value(), RVK_ERR_BAD_PARAM);
  EXPECT_TRUE(h.empty());
}

TEST(RvkHpp, HclTableOwnsItsCells) {
  const std::vector<uint8_t> frame = demo_frame();
  const rvk::hcl_table t = rvk::hcl_table::build(nullptr, 6, 6, 6, 1);
  ASSERT_EQ(t.cells().size(), size_t(1) << 18);
  EXPECT_EQ(t.bits()[0], 6);
  EXPECT_EQ(t.classes().count, 5);
  std::vector<uint8_t> ids(W * H), ids_c(W * H);
  t.apply(rvk::const_plane(frame.data(), 2 * W, W, H), rvk::mut_plane::over(ids, W, W, H));
  ASSERT_EQ(rvk_hcl_apply(frame.data(), 2 * W, W, H, RVK_FORMAT_YUYV, t.cells().data(),
                          static_cast<int64_t>(t.cells().size()), 6, 6, 6, ids_c.data(), W),
            RVK_OK);
  EXPECT_EQ(ids, ids_c);
  const rvk::hcl_table copy = t;
  EXPECT_EQ(copy.cells().size(), t.cells().size());
  EXPECT_NE(copy.cells().data(), t.cells().data());
}

TEST(RvkHpp, BallTableIsAMoveOnlyOwner) {
  static_assert(!std::is_copy_constructible<rvk::ball_table>::value, "move-only");
  static_assert(std::is_nothrow_move_constructible<rvk::ball_table>::value, "cheap moves");
  rvk::ball_table a;
  a.insert(0x12345);
  EXPECT_EQ(a.count(), 1u);
  rvk::ball_table b = std::move(a);
  EXPECT_EQ(a.native(), nullptr);
  EXPECT_TRUE(b.contains(0x12345));
  rvk::ball_table c = rvk::ball_table::generate_preset(RVK_BALL_GRID_BHUMAN2016, nullptr, 1);
  EXPECT_GT(c.count(), 5000u);
  c = std::move(b);  // frees the generated table
  EXPECT_EQ(c.count(), 1u);
  const std::string path = ::testing::TempDir() + "rvk_hpp_test.rvkball";
  c.save_file(path);
  EXPECT_EQ(rvk::ball_table::load_file(path).count(), 1u);
  std::remove(path.c_str());
}

TEST(RvkHpp, SpansAndPlanesOverCallerMemory) {
  const std::vector<uint8_t> frame = demo_frame();
  std::vector<uint8_t> gray(W * H), grad(size_t(W) * H * 2, 0), grad_c(grad);
  rvk::split(rvk::const_plane(frame.data(), 2 * W, W, H),
             {rvk::mut_plane::over(gray, W, W, H), {}, {}, {}});
  const rvk::const_plane g = rvk::mut_plane::over(gray, W, W, H);  // writable viewed read-only
  std::vector<rvk_rect> rois = {{4, 4, 16, 16}, {30, 20, 20, 20}};
  rvk::cns_rois(g, rois, rvk::mut_plane::over(grad, 2 * W, W, H));
  ASSERT_EQ(rvk_cns_rois(gray.data(), W, W, H, nullptr, rois.data(), 2, grad_c.data(), 2 * W),
            RVK_OK);
  EXPECT_EQ(grad, grad_c);
  rvk_rect arr[1] = {{0, 0, 8, 8}};
  rvk::cns_rois(g, arr, rvk::mut_plane::over(grad, 2 * W, W, H));
  const rvk::span<const rvk_rect> s(rois.data(), 1);
  EXPECT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].width, 16);
  const rvk::histogram_t h = rvk::histogram(g);
  uint32_t total = 0;
  for (uint32_t v : h) total += v;
  EXPECT_EQ(total, uint32_t(W * H));
  const rvk_rect r = {0, 0, 8, 8};
  EXPECT_EQ(rvk::otsu(g, &r).struct_size, sizeof(rvk_otsu_result));
  // a crop: stride of the whole plane, a smaller width and height
  const rvk::const_plane crop(gray.data() + 2 * W + 2, W, 16, 16);
  rvk_ball_candidate cand = {8, 8, 5};
  rvk::ball_table t;
  const rvk_ball_check_result res = t.check(crop, cand);
  EXPECT_NE(res.verdict, RVK_BALL_ACCEPTED);  // an empty table accepts nothing
}

}  // namespace
