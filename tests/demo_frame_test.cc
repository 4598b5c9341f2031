// rvk_render_demo_frame: argument checks, exact byte footprint, determinism (a committed
// fixture hash), and that the picture gives the split plenty of FIELD, WHITE and BLACK pixels.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "rvk/rvk.h"
#include "tests/support/isa.h"
#include "tests/support/page_buffer.h"
#include "tests/support/sha256.h"

namespace rvk_test {
namespace {

// SHA-256 of the 640x480 render (stride 1280). A fixture, not a kernel result: it changes only
// when the scene is redrawn on purpose (then update it together with the picture).
constexpr const char* kDemo640x480Sha256 =
    "3711e5a96ac0a54c5526b93319ef2b96c3e85a66ce5c8db15544db4ecf071342";

std::vector<uint8_t> render(int32_t w, int32_t h) {
  std::vector<uint8_t> f(2 * static_cast<size_t>(w) * h, 0xA5);
  EXPECT_EQ(rvk_render_demo_frame(w, h, f.data(), 2 * static_cast<int64_t>(w)), RVK_OK)
      << w << "x" << h;
  return f;
}

struct ClassShares {
  double none, white, black, field;
};

ClassShares class_shares(const std::vector<uint8_t>& yuyv, int32_t w, int32_t h) {
  std::vector<uint8_t> cls(static_cast<size_t>(w) * h, 0xEE);
  EXPECT_EQ(rvk_yuv422_split(yuyv.data(), 2 * static_cast<int64_t>(w), w, h, RVK_FORMAT_YUYV,
                             nullptr, nullptr, 0, cls.data(), w, nullptr, 0, nullptr, 0),
            RVK_OK);
  double count[4] = {0, 0, 0, 0};
  for (uint8_t c : cls) {
    EXPECT_LE(c, 3);
    if (c <= 3) ++count[c];
  }
  const double n = static_cast<double>(cls.size());
  return {count[RVK_CLASS_NONE] / n, count[RVK_CLASS_WHITE] / n, count[RVK_CLASS_BLACK] / n,
          count[RVK_CLASS_FIELD] / n};
}

TEST(DemoFrame, DeterministicAndMatchesFixture) {
  const std::vector<uint8_t> a = render(640, 480), b = render(640, 480);
  EXPECT_EQ(a, b);
  EXPECT_EQ(sha256_hex(a.data(), a.size()), kDemo640x480Sha256);
}

TEST(DemoFrame, BadArgumentsAreRefusedWithoutWriting) {
  std::vector<uint8_t> buf(2 * 64 * 64, 0x5A);
  const std::vector<uint8_t> before = buf;
  uint8_t* d = buf.data();
  EXPECT_EQ(rvk_render_demo_frame(64, 64, nullptr, 128), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_render_demo_frame(0, 0, nullptr, 0), RVK_ERR_NULL_POINTER);  // pointers first
  EXPECT_EQ(rvk_render_demo_frame(0, 64, d, 128), RVK_ERR_BAD_SIZE);
  EXPECT_EQ(rvk_render_demo_frame(64, 0, d, 128), RVK_ERR_BAD_SIZE);
  EXPECT_EQ(rvk_render_demo_frame(-64, 64, d, 128), RVK_ERR_BAD_SIZE);
  EXPECT_EQ(rvk_render_demo_frame(64, -1, d, 128), RVK_ERR_BAD_SIZE);
  EXPECT_EQ(rvk_render_demo_frame(14, 64, d, 128), RVK_ERR_BAD_SIZE);  // below the 16 minimum
  EXPECT_EQ(rvk_render_demo_frame(64, 15, d, 128), RVK_ERR_BAD_SIZE);
  EXPECT_EQ(rvk_render_demo_frame(15, 64, d, 128), RVK_ERR_BAD_SIZE);  // sizes before parity
  EXPECT_EQ(rvk_render_demo_frame(17, 16, d, 128), RVK_ERR_ODD_WIDTH);
  EXPECT_EQ(rvk_render_demo_frame(63, 16, d, 128), RVK_ERR_ODD_WIDTH);
  EXPECT_EQ(rvk_render_demo_frame(64, 16, d, 127), RVK_ERR_STRIDE_TOO_SMALL);
  EXPECT_EQ(rvk_render_demo_frame(64, 16, d, 0), RVK_ERR_STRIDE_TOO_SMALL);
  EXPECT_EQ(rvk_render_demo_frame(64, 16, d, -128), RVK_ERR_STRIDE_TOO_SMALL);
  EXPECT_EQ(rvk_render_demo_frame(64, 16, d, INT64_MIN), RVK_ERR_STRIDE_TOO_SMALL);
  // The span (height - 1) * stride + 2 * width does not fit: refused before any byte is written.
  EXPECT_EQ(rvk_render_demo_frame(64, 0x7fffffff, d, INT64_MAX / 4), RVK_ERR_SIZE_OVERFLOW);
  EXPECT_EQ(rvk_render_demo_frame(64, 16, d, INT64_MAX), RVK_ERR_SIZE_OVERFLOW);
  EXPECT_EQ(rvk_render_demo_frame(0x7ffffffe, 16, d, INT64_MAX / 8), RVK_ERR_SIZE_OVERFLOW);
  EXPECT_EQ(buf, before);
}

TEST(DemoFrame, PaddedStrideWritesOnlyTheRows) {
  for (int32_t w : {16, 18, 50, 640}) {
    const int32_t h = 17;
    const int64_t stride = 2 * w + 13;
    std::vector<uint8_t> buf(static_cast<size_t>(stride) * h + 7, 0xC3);
    ASSERT_EQ(rvk_render_demo_frame(w, h, buf.data(), stride), RVK_OK);
    const std::vector<uint8_t> tight = render(w, h);
    for (int32_t y = 0; y < h; ++y) {
      const uint8_t* row = buf.data() + y * stride;
      EXPECT_EQ(std::memcmp(row, tight.data() + 2 * static_cast<size_t>(w) * y, 2 * w), 0)
          << w << " row " << y;
      for (int64_t i = 2 * w; i < stride && y * stride + i < static_cast<int64_t>(buf.size()); ++i)
        ASSERT_EQ(row[i], 0xC3) << "padding written, width " << w << " row " << y;
    }
    for (size_t i = static_cast<size_t>(stride) * (h - 1) + 2 * w; i < buf.size(); ++i)
      ASSERT_EQ(buf[i], 0xC3);
  }
}

TEST(DemoFrame, RowsBorderedByGuardPages) {
  for (int32_t w : {16, 22, 96, 322}) {
    const int32_t h = 18;
    const std::vector<uint8_t> tight = render(w, h);
    for (auto mode : {GuardedPlane::kEndAtPage, GuardedPlane::kStartAtPage}) {
      GuardedPlane pl(2 * static_cast<size_t>(w), h, mode);
      ASSERT_EQ(rvk_render_demo_frame(w, h, pl.data(), pl.stride()), RVK_OK);
      for (int32_t y = 0; y < h; ++y)
        EXPECT_EQ(std::memcmp(pl.row(y), tight.data() + 2 * static_cast<size_t>(w) * y, 2 * w), 0);
    }
  }
}

TEST(DemoFrame, WritesEveryByteAtManySizes) {
  for (auto [w, h] : {std::pair<int32_t, int32_t>{16, 16},
                      {18, 17},
                      {100, 3000},
                      {2000, 16},
                      {320, 240},
                      {1280, 960}}) {
    // Two renders into buffers prefilled differently are equal only if every byte is written.
    std::vector<uint8_t> zeros(2 * static_cast<size_t>(w) * h, 0x00);
    std::vector<uint8_t> ones(zeros.size(), 0xFF);
    ASSERT_EQ(rvk_render_demo_frame(w, h, zeros.data(), 2 * static_cast<int64_t>(w)), RVK_OK);
    ASSERT_EQ(rvk_render_demo_frame(w, h, ones.data(), 2 * static_cast<int64_t>(w)), RVK_OK);
    EXPECT_EQ(zeros, ones) << w << "x" << h;
    EXPECT_GT(class_shares(zeros, w, h).field, 0.30) << w << "x" << h;  // the carpet scales
  }
}

// The picture must exercise the split: at default parameters, plenty of every class that the
// vision pipeline uses. Checked with every ISA path (they must agree anyway).
class DemoFrameSplit : public IsaTest {};

TEST_P(DemoFrameSplit, ClassHistogramHasFieldWhiteAndBlack) {
  ScopedIsa scoped(isa());
  const std::vector<uint8_t> f = render(640, 480);
  const ClassShares s = class_shares(f, 640, 480);
  EXPECT_GT(s.field, 0.30);
  EXPECT_GT(s.white, 0.02);
  EXPECT_GT(s.black, 0.003);
  // And the scaled renders keep the proportions roughly.
  for (auto [w, h] : {std::pair<int32_t, int32_t>{320, 240}, {1280, 960}}) {
    const ClassShares t = class_shares(render(w, h), w, h);
    EXPECT_GT(t.field, 0.30) << w << "x" << h;
    EXPECT_GT(t.white, 0.02) << w << "x" << h;
    EXPECT_GT(t.black, 0.003) << w << "x" << h;
  }
}

RVK_INSTANTIATE_FOR_ALL_ISAS(DemoFrameSplit, RVK_KERNEL_SPLIT);

// The drawn ball is the procedural ball turned by Rx(12) Ry(12) Rz(-2) degrees: at every size
// the ball check accepts its nominal candidate against the procedural 2016-grid table, with the
// pattern the SPEC's sample points show on that rotation (0x3f5f3, computed in double precision
// from the SPEC's construction when the scene was drawn, independently of rvk's generator).
TEST(DemoFrame, BallPassesTheBallCheck) {
  rvk_ball_table* table = nullptr;
  ASSERT_EQ(rvk_ball_table_create(&table), RVK_OK);
  rvk_ball_grid grid;
  grid.struct_size = sizeof grid;
  ASSERT_EQ(rvk_ball_grid_preset(RVK_BALL_GRID_BHUMAN2016, &grid), RVK_OK);
  ASSERT_EQ(rvk_ball_table_generate(table, nullptr, &grid, test_threads(0), nullptr, nullptr),
            RVK_OK);
  for (auto [w, h] : {std::pair<int32_t, int32_t>{640, 480}, {320, 240}, {1280, 960}, {960, 720}}) {
    const std::vector<uint8_t> f = render(w, h);
    std::vector<uint8_t> gray(static_cast<size_t>(w) * h);
    ASSERT_EQ(rvk_yuv422_split(f.data(), 2 * static_cast<int64_t>(w), w, h, RVK_FORMAT_YUYV,
                               nullptr, gray.data(), w, nullptr, 0, nullptr, 0, nullptr, 0),
              RVK_OK);
    // Canvas centre (130, 420), radius 40; pixel (x, y) samples the canvas at its centre.
    const double sx = w / 640.0, sy = h / 480.0;
    const rvk_ball_candidate c{130 * sx - 0.5, 420 * sy - 0.5, 40 * (sx < sy ? sx : sy)};
    rvk_ball_check_result r{};
    r.struct_size = sizeof r;
    ASSERT_EQ(rvk_ball_check(gray.data(), w, w, h, table, &c, nullptr, &r), RVK_OK);
    EXPECT_EQ(r.verdict, RVK_BALL_ACCEPTED) << w << "x" << h;
    EXPECT_EQ(r.pattern, 0x3f5f3u) << w << "x" << h;
  }
  rvk_ball_table_destroy(table);
}

}  // namespace
}  // namespace rvk_test
