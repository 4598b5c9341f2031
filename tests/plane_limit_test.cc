// Planes that cannot exist (issue 16, item 1): a stride so large that the plane's last byte lies
// beyond the highest user-space address of the platform is RVK_ERR_SIZE_OVERFLOW, for every
// plane of every entry point, before the overlap check; the buffers are real (small), so a
// library that accepted such a plane would fault on its second row.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "rvk/rvk.h"

#if defined(__x86_64__)
#include <cpuid.h>
#endif

namespace {

// Strides whose 4-row planes end beyond every user address this process can have.
std::vector<int64_t> impossible_strides() {
  std::vector<int64_t> s = {int64_t{1} << 55,     int64_t{1} << 56,  int64_t{1} << 60,
                            (INT64_MAX - 16) / 3, INT64_MAX / 3 + 1, INT64_MAX / 2};
#if defined(__aarch64__)
  s.push_back(int64_t{1} << 51);  // 3 * 2^51 > 2^52
#endif
#if defined(__x86_64__)
  // Without 5-level paging no user address reaches 2^47: the rvk_cns(..., 1 << 47).
  unsigned a = 0, b = 0, c = 0, d = 0;
  bool la57 = false;
  if (__get_cpuid(0, &a, &b, &c, &d) && a >= 7) {
    __cpuid_count(7, 0, a, b, c, d);
    la57 = (c >> 16) & 1;
  }
  if (!la57) {
    s.push_back(int64_t{1} << 47);
    s.push_back(int64_t{1} << 46);  // 3 * 2^46 + the heap address > 2^47
  }
#endif
  return s;
}

constexpr int32_t W = 8, H = 4;

struct Buffers {
  std::vector<uint8_t> src = std::vector<uint8_t>(4096, 100);
  std::vector<uint8_t> out[4] = {std::vector<uint8_t>(4096), std::vector<uint8_t>(4096),
                                 std::vector<uint8_t>(4096), std::vector<uint8_t>(4096)};
};

void expect_overflow(const std::string& what, const std::function<int32_t(int64_t)>& call) {
  EXPECT_EQ(call(2 * W * 2), RVK_OK) << what << ": the normal stride works";
  for (int64_t s : impossible_strides())
    EXPECT_EQ(call(s), RVK_ERR_SIZE_OVERFLOW) << what << " with stride " << s;
}

TEST(PlaneLimit, SplitEveryPlane) {
  Buffers b;
  for (int plane = 0; plane < 5; ++plane)
    expect_overflow("split plane " + std::to_string(plane), [&](int64_t s) {
      int64_t st[5] = {2 * W, W, W, W, W};
      if (s != 2 * W * 2) st[plane] = s;
      return rvk_yuv422_split(b.src.data(), st[0], W, H, RVK_FORMAT_YUYV, nullptr, b.out[0].data(),
                              st[1], b.out[1].data(), st[2], b.out[2].data(), st[3],
                              b.out[3].data(), st[4]);
    });
}

TEST(PlaneLimit, CnsAndRois) {
  Buffers b;
  const rvk_rect r = {0, 0, W, H};
  for (int plane = 0; plane < 2; ++plane) {
    expect_overflow("cns plane " + std::to_string(plane), [&](int64_t s) {
      const bool normal = s == 2 * W * 2;
      return rvk_cns(b.src.data(), plane == 0 && !normal ? s : W, W, H, nullptr, b.out[0].data(),
                     plane == 1 && !normal ? s : 2 * W);
    });
    expect_overflow("cns_rois plane " + std::to_string(plane), [&](int64_t s) {
      const bool normal = s == 2 * W * 2;
      return rvk_cns_rois(b.src.data(), plane == 0 && !normal ? s : W, W, H, nullptr, &r, 1,
                          b.out[0].data(), plane == 1 && !normal ? s : 2 * W);
    });
  }
  // The example: before, this either faulted or said RVK_ERR_OVERLAP.
  EXPECT_EQ(rvk_cns(b.src.data(), 8, 8, 4, nullptr, b.out[0].data(), (INT64_MAX - 16) / 3),
            RVK_ERR_SIZE_OVERFLOW);
}

TEST(PlaneLimit, HclApplyAndPlanes) {
  Buffers b;
  uint8_t table[8];
  ASSERT_EQ(rvk_hcl_table_build(nullptr, 1, 1, 1, 1, table, sizeof table), RVK_OK);
  for (int plane = 0; plane < 2; ++plane)
    expect_overflow("hcl_apply plane " + std::to_string(plane), [&](int64_t s) {
      const bool normal = s == 2 * W * 2;
      return rvk_hcl_apply(b.src.data(), plane == 0 && !normal ? s : 2 * W, W, H, RVK_FORMAT_YUYV,
                           table, sizeof table, 1, 1, 1, b.out[0].data(),
                           plane == 1 && !normal ? s : W);
    });
  for (int plane = 0; plane < 4; ++plane)
    expect_overflow("hcl_planes plane " + std::to_string(plane), [&](int64_t s) {
      int64_t st[4] = {2 * W, W, W, W};
      if (s != 2 * W * 2) st[plane] = s;
      return rvk_hcl_planes(b.src.data(), st[0], W, H, RVK_FORMAT_UYVY, b.out[0].data(), st[1],
                            b.out[1].data(), st[2], b.out[2].data(), st[3]);
    });
}

TEST(PlaneLimit, HistogramOtsuBallCheckDemoTexture) {
  Buffers b;
  uint32_t hist[256];
  rvk_otsu_result o;
  o.struct_size = sizeof o;
  std::vector<uint8_t> scratch(static_cast<size_t>(rvk_histogram_scratch_bytes()));
  expect_overflow("histogram", [&](int64_t s) {
    return rvk_histogram(b.src.data(), s == 2 * W * 2 ? W : s, W, H, nullptr, hist);
  });
  expect_overflow("otsu_plane", [&](int64_t s) {
    return rvk_otsu_plane(b.src.data(), s == 2 * W * 2 ? W : s, W, H, nullptr, &o);
  });
  expect_overflow("histogram_with_scratch", [&](int64_t s) {
    return rvk_histogram_with_scratch(b.src.data(), s == 2 * W * 2 ? W : s, W, H, nullptr, hist,
                                      scratch.data(), static_cast<int64_t>(scratch.size()));
  });
  expect_overflow("otsu_plane_with_scratch", [&](int64_t s) {
    return rvk_otsu_plane_with_scratch(b.src.data(), s == 2 * W * 2 ? W : s, W, H, nullptr, &o,
                                       scratch.data(), static_cast<int64_t>(scratch.size()));
  });
  rvk_ball_table* t = nullptr;
  ASSERT_EQ(rvk_ball_table_create(&t), RVK_OK);
  const rvk_ball_candidate c = {4, 2, 1};
  rvk_ball_check_result r;
  r.struct_size = sizeof r;
  expect_overflow("ball_check", [&](int64_t s) {
    return rvk_ball_check(b.src.data(), s == 2 * W * 2 ? W : s, W, H, t, &c, nullptr, &r);
  });
  // A texture plane, too (its span is checked before any parameter).
  rvk_ball_grid g;
  g.struct_size = sizeof g;
  ASSERT_EQ(rvk_ball_grid_preset(RVK_BALL_GRID_FULL_1DEG, &g), RVK_OK);
  g.a_step_deg = g.b_step_deg = g.c_step_deg = 90;
  expect_overflow("ball texture", [&](int64_t s) {
    const rvk_ball_texture tex = {sizeof(rvk_ball_texture), W, H, 0, b.src.data(),
                                  s == 2 * W * 2 ? W : s};
    return rvk_ball_table_generate(t, &tex, &g, 1, nullptr, nullptr);
  });
  rvk_ball_table_destroy(t);
  std::vector<uint8_t> frame(2 * 16 * 16 * 2);
  for (int64_t s : impossible_strides())
    EXPECT_EQ(rvk_render_demo_frame(16, 16, frame.data(), s), RVK_ERR_SIZE_OVERFLOW) << s;
  EXPECT_EQ(rvk_render_demo_frame(16, 16, frame.data(), 32), RVK_OK);
}

}  // namespace
