// The contour fit on synthetic renders with known truth: plain antialiased discs and the
// procedural ball (tests/support/ball_render.h), radii 6 ... 60 px, on a noisy field-like
// background. From rough starts (centre offsets up to +-0.5 r, radius guess +-20 %) the fit
// (rvk_cns, then rvk_ball_fit with S = ceil(0.7 guess), radii guess / 1.25 ... guess * 1.25)
// must land within 1 px of the true centre and radius; and rvk_ball_detect (defaults) accepts
// the rendered procedural balls from such starts against the procedural 2016 table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "rvk/rvk.h"
#include "tests/ball_procedural_table.h"
#include "tests/support/ball_render.h"
#include "tests/support/isa.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Scene {
  int w = 0, h = 0;
  std::vector<uint8_t> img;
  double cx = 0, cy = 0, r = 0;
};

Scene make_scene(std::mt19937& rng, bool ball, int k) {
  std::uniform_real_distribution<double> radius(6, 60), unit(0, 1), angle(-60, 60), field(50, 110);
  Scene s;
  s.r = radius(rng);
  s.w = s.h = static_cast<int>(2 * s.r) + 60;
  s.cx = s.r + 25 + unit(rng) * (s.w - 2 * s.r - 50);
  s.cy = s.r + 25 + unit(rng) * (s.h - 2 * s.r - 50);
  const double level = field(rng);
  std::normal_distribution<double> n(0.0, 3.0);
  s.img.resize(static_cast<size_t>(s.w) * s.h);
  for (auto& v : s.img) v = static_cast<uint8_t>(std::clamp(std::lround(level + n(rng)), 0L, 255L));
  if (ball) {
    rvk_test::BallRenderParams p;
    p.cx = s.cx;
    p.cy = s.cy;
    p.radius = s.r;
    const double ax = angle(rng), ay = angle(rng), az = angle(rng);
    rvk_test::rotation_xyz(ax * kPi / 180, ay * kPi / 180, az * kPi / 180, p.rot);
    p.white = 200 + 40 * unit(rng);
    p.black = 10 + 30 * unit(rng);
    p.bottom_gain = 0.6 + 0.3 * unit(rng);
    p.noise_sigma = 3;
    p.seed = static_cast<uint32_t>(k + 1);
    rvk_test::render_ball(s.img.data(), s.w, s.w, s.h, p);
  } else {
    const double inner = 190 + 50 * unit(rng);
    for (int y = 0; y < s.h; ++y)
      for (int x = 0; x < s.w; ++x) {
        // coverage of the pixel square by the disc, 4 x 4 subsamples
        int in = 0;
        for (int sy = 0; sy < 4; ++sy)
          for (int sx = 0; sx < 4; ++sx)
            in += std::hypot(x - 0.375 + 0.25 * sx - s.cx, y - 0.375 + 0.25 * sy - s.cy) < s.r;
        uint8_t& v = s.img[static_cast<size_t>(y) * s.w + x];
        v = static_cast<uint8_t>(std::lround((v * (16 - in) + inner * in) / 16.0));
      }
  }
  return s;
}

// A rough start: offsets up to +-0.5 r, radius guess x [0.8, 1.2].
rvk_ball_candidate rough(std::mt19937& rng, const Scene& s) {
  std::uniform_real_distribution<double> off(-0.5, 0.5), g(0.8, 1.2);
  const double ox = off(rng), oy = off(rng), gr = g(rng);
  return {s.cx + ox * s.r, s.cy + oy * s.r, gr * s.r};
}

class BallFitRender : public rvk_test::IsaTest {};

TEST_P(BallFitRender, DiscsAndBallsWithinOnePixel) {
  rvk_test::ScopedIsa scoped(isa());
  std::mt19937 rng(77);
  for (bool ball : {false, true}) {
    const int n = 150;
    int within = 0, small = 0, small_within = 0;
    double worst = 0;
    for (int k = 0; k < n; ++k) {
      const Scene s = make_scene(rng, ball, k);
      std::vector<uint8_t> cns(2 * s.img.size());
      ASSERT_EQ(rvk_cns(s.img.data(), s.w, s.w, s.h, nullptr, cns.data(), 2 * s.w), RVK_OK);
      const rvk_ball_candidate c = rough(rng, s);
      rvk_ball_fit_candidate fc;
      fc.x = static_cast<int>(std::floor(c.cx + 0.5));
      fc.y = static_cast<int>(std::floor(c.cy + 0.5));
      fc.half_window = static_cast<int>(std::ceil(0.7 * c.radius));
      fc.radius_min = std::max(2, static_cast<int>(std::floor(c.radius / 1.25)));
      fc.radius_max = static_cast<int>(std::ceil(c.radius * 1.25));
      rvk_ball_fit_result r;
      r.struct_size = sizeof r;
      ASSERT_EQ(rvk_ball_fit(cns.data(), 2 * s.w, s.w, s.h, &fc, &r, nullptr, 0), RVK_OK);
      const double ex = std::fabs(r.x16 / 16.0 - s.cx), ey = std::fabs(r.y16 / 16.0 - s.cy),
                   er = std::fabs(r.radius16 / 16.0 - s.r);
      const double e = std::max({ex, ey, er});
      worst = std::max(worst, e);
      within += e <= 1.0;
      if (s.r < 10) {
        ++small;
        small_within += e <= 1.0;
      }
      if (e > 1.0)
        std::printf("[ball fit] %s r %.2f at (%.2f, %.2f): fitted (%.2f, %.2f, r %.2f) Q %d\n",
                    ball ? "ball" : "disc", s.r, s.cx, s.cy, r.x16 / 16.0, r.y16 / 16.0,
                    r.radius16 / 16.0, r.response);
    }
    std::printf(
        "[ball fit] %s: %d / %d fits within 1 px of centre and radius (worst %.2f px); "
        "radius < 10 px: %d / %d\n",
        ball ? "procedural balls" : "plain discs", within, n, worst, small_within, small);
    if (!ball) {
      EXPECT_EQ(within, n);
    } else {
      // Balls under 10 px: a black pentagon's edges can outscore the outline (a circle of about
      // 0.65 r inside the ball lies within the radius range of a guess 20 % too small). Every
      // larger ball must fit within 1 px.
      EXPECT_EQ(within - small_within, n - small);
      EXPECT_GE(small_within * 10, small * 7);
    }
  }
}

RVK_INSTANTIATE_FOR_ALL_ISAS(BallFitRender, RVK_KERNEL_BALL_FIT);

using ball_tables::procedural_2016_table;

TEST(BallDetectRender, AcceptsRenderedBallsFromRoughStarts) {
  std::mt19937 rng(2027);
  const int n = 200;
  int accepted = 0, on_ball = 0;
  for (int k = 0; k < n; ++k) {
    const Scene s = make_scene(rng, true, k);
    const rvk_ball_candidate c = rough(rng, s);
    int64_t bytes = 0;
    ASSERT_EQ(rvk_ball_detect_scratch_bytes(s.w, s.h, &bytes), RVK_OK);
    std::vector<uint8_t> scratch(static_cast<size_t>(bytes));
    rvk_ball_detect_result r;
    r.struct_size = sizeof r;
    ASSERT_EQ(rvk_ball_detect(s.img.data(), s.w, s.w, s.h, procedural_2016_table(), &c, nullptr,
                              scratch.data(), bytes, &r),
              RVK_OK);
    accepted += r.verdict == RVK_BALL_ACCEPTED;
    const bool on = std::hypot(r.x16 / 16.0 - s.cx, r.y16 / 16.0 - s.cy) <= 1.0 &&
                    std::fabs(r.radius16 / 16.0 - s.r) <= 1.0;
    on_ball += on;
    if (!on) {
      EXPECT_LT(s.r, 10.0) << "fit off the ball at r " << s.r;
    }
  }
  std::printf(
      "[ball detect] synthetic balls from rough starts: accepted %d / %d, fit within 1 px %d / "
      "%d\n",
      accepted, n, on_ball, n);
  EXPECT_GE(accepted * 100, n * 95);
  EXPECT_GE(on_ball * 100, n * 95);  // misses: balls under 10 px (see above)
}

}  // namespace
