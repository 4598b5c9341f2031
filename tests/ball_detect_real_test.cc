// rvk_ball_detect on the real NAO frames in ../shared/data/real (skipped when absent), with the
// default parameters (NOT tuned to these frames) and the table of B-Human's ball texture on
// B-Human's 2016 grid (tests/ball_real_cases.h, shared with the ball check test).
//  - Balls: a grid of rough starts around each README ball position: centre offsets
//    {-0.5, -0.25, 0, 0.25, 0.5} r in x and in y, radius guess x{0.8, 0.9, 1.0, 1.1, 1.2}
//    (125 starts); a start counts when the detection accepts with the fitted centre within 0.5 r
//    of the README ball; the fit itself is counted on the outline when its centre lies within
//    0.25 r and its radius within 20 % of the README's.
//  - Non-balls: the >= 20 hand-picked spots per frame of the check test, each at its nominal
//    candidate; and 1 000 random candidates per ball-free frame (centre uniform in the frame,
//    radius uniform in [8, 40] px scaled by width / 640).
// Rates are printed (they go into the README). Targets: every ball accepted from most starts
// (the over-exposed runswift ball excepted, see ball_check_real_test.cc); false accepts
// <= 0.5 % of the spots.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "rvk/rvk.h"
#include "tests/ball_real_cases.h"
#include "tests/support/frames.h"

namespace {

using ball_real::FrameCase;
using ball_real::Spot;

struct Gray {
  int w = 0, h = 0;
  std::vector<uint8_t> px;
};

bool load_gray(const char* file, Gray* g) {
  rvk_test::Frame f;
  if (!rvk_test::parse_size_from_name(file, &f.width, &f.height)) return false;
  if (!rvk_test::read_file(rvk_test::shared_dir() + "/data/real/" + file, &f.yuyv)) return false;
  g->w = f.width;
  g->h = f.height;
  g->px.resize(static_cast<size_t>(g->w) * g->h);
  for (size_t i = 0; i < g->px.size(); ++i) g->px[i] = f.yuyv[2 * i];
  return true;
}

std::vector<rvk_ball_detect_result> detect(const Gray& g, const rvk_ball_table* table,
                                           const std::vector<rvk_ball_candidate>& c,
                                           const rvk_ball_detect_params* params = nullptr) {
  int64_t bytes = 0;
  EXPECT_EQ(rvk_ball_detect_scratch_bytes(g.w, g.h, &bytes), RVK_OK);
  std::vector<uint8_t> scratch(static_cast<size_t>(bytes));
  rvk_ball_detect_result init{};
  init.struct_size = sizeof init;
  std::vector<rvk_ball_detect_result> r(c.size(), init);
  EXPECT_EQ(rvk_ball_detect_batch(g.px.data(), g.w, g.w, g.h, table, c.data(),
                                  static_cast<int32_t>(c.size()), params, scratch.data(), bytes,
                                  r.data()),
            RVK_OK);
  return r;
}

std::vector<rvk_ball_candidate> perturbed_starts(const Spot& b) {
  std::vector<rvk_ball_candidate> c;
  for (int iy = -2; iy <= 2; ++iy)
    for (int ix = -2; ix <= 2; ++ix)
      for (int ir = -2; ir <= 2; ++ir)
        c.push_back({b.x + 0.25 * ix * b.r, b.y + 0.25 * iy * b.r, b.r * (1.0 + 0.1 * ir)});
  return c;
}

const char* verdict_name(int v) {
  static const char* n[6] = {"accepted",     "outside", "no threshold",
                             "low contrast", "pattern", "weak fit"};
  return v >= 0 && v < 6 ? n[v] : "?";
}

TEST(BallDetectReal, BallsFromPerturbedStartsAndFalseAccepts) {
  RVK_REQUIRE_SHARED_DATA();
#ifndef RVK_WITH_PNG
  GTEST_SKIP() << "needs libpng for the ball texture";
#endif
  const rvk_ball_table* table = ball_real::texture_table();
  ASSERT_NE(table, nullptr) << "ball texture missing";
  int spots = 0, spot_acc = 0, randoms = 0, random_acc = 0;
  for (const FrameCase& fc : ball_real::cases()) {
    SCOPED_TRACE(fc.file);
    Gray g;
    ASSERT_TRUE(load_gray(fc.file, &g));
    for (const Spot& b : fc.balls) {
      const std::vector<rvk_ball_candidate> c = perturbed_starts(b);
      const std::vector<rvk_ball_detect_result> r = detect(g, table, c);
      // acc_on: accepted with the fitted centre within 0.5 r of the README ball (the check found
      // the ball's pattern there); acc_fit: accepted with the fit on the outline (centre within
      // 0.25 r, radius within 20 % of the README's, which is by eye); fit_near: the latter
      // whatever the check said.
      int acc_on = 0, acc_fit = 0, fit_near = 0, by_verdict[6] = {0, 0, 0, 0, 0, 0};
      for (const rvk_ball_detect_result& d : r) {
        const double fx = d.x16 / 16.0, fy = d.y16 / 16.0, fr = d.radius16 / 16.0;
        const double dist = std::hypot(fx - b.x, fy - b.y);
        const bool near = dist <= 0.25 * b.r && std::fabs(fr - b.r) <= 0.2 * b.r;
        const bool acc = d.verdict == RVK_BALL_ACCEPTED;
        fit_near += near;
        acc_on += acc && dist <= 0.5 * b.r;
        acc_fit += acc && near;
        if (d.verdict >= 0 && d.verdict < 6) ++by_verdict[d.verdict];
        if (std::getenv("RVK_DEBUG_DETECT"))
          std::printf("DBG ball fit (%.1f %.1f r %.1f) q %d verdict %d idx %d\n", fx, fy, fr,
                      d.response, d.verdict, d.check_index);
      }
      std::printf(
          "[ball detect] %s: ball (%.0f, %.0f, r %.0f): accepted %d / %zu starts (%d with "
          "the fit on the outline); fit on the outline %d / %zu; rejections:",
          fc.file, b.x, b.y, b.r, acc_on, c.size(), acc_fit, fit_near, c.size());
      for (int v = 1; v < 6; ++v)
        if (by_verdict[v]) std::printf(" %s %d", verdict_name(v), by_verdict[v]);
      std::printf("\n");
      // the fit lands on the outline from most starts, whatever the check says
      EXPECT_GE(fit_near, static_cast<int>(c.size()) * 3 / 5) << b.what;
      if (b.expect_found) {
        EXPECT_GT(acc_on, static_cast<int>(c.size()) / 2) << b.what;
      }
    }
    // Hand-picked non-ball spots at their nominal candidates.
    std::vector<rvk_ball_candidate> sc;
    for (const Spot& s : fc.spots) sc.push_back({s.x, s.y, s.r});
    const std::vector<rvk_ball_detect_result> sr = detect(g, table, sc);
    int fa = 0;
    for (size_t k = 0; k < sr.size(); ++k)
      if (sr[k].verdict == RVK_BALL_ACCEPTED) {
        ++fa;
        std::printf(
            "[ball detect]   false accept at spot (%.0f, %.0f, r %.0f) %s: fitted (%.1f, %.1f, r "
            "%.1f)\n",
            fc.spots[k].x, fc.spots[k].y, fc.spots[k].r, fc.spots[k].what, sr[k].x16 / 16.0,
            sr[k].y16 / 16.0, sr[k].radius16 / 16.0);
      }
    spots += static_cast<int>(sc.size());
    spot_acc += fa;
    int rfa = 0;
    if (fc.balls.empty()) {  // 1 000 random spots per ball-free frame
      std::mt19937 rng(2026);
      const double scale = g.w / 640.0;
      std::uniform_real_distribution<double> ux(0, g.w), uy(0, g.h), ur(8 * scale, 40 * scale);
      std::vector<rvk_ball_candidate> rc;
      for (int i = 0; i < 1000; ++i) {
        const double x = ux(rng);
        const double y = uy(rng);
        const double rr = ur(rng);
        rc.push_back({x, y, rr});
      }
      for (const rvk_ball_detect_result& d : detect(g, table, rc)) {
        rfa += d.verdict == RVK_BALL_ACCEPTED;
        if (std::getenv("RVK_DEBUG_DETECT") && d.verdict == RVK_BALL_ACCEPTED)
          std::printf("DBG random accept (%.1f %.1f r %.1f) q %d idx %d\n", d.x16 / 16.0,
                      d.y16 / 16.0, d.radius16 / 16.0, d.response, d.check_index);
      }
      randoms += 1000;
      random_acc += rfa;
    }
    std::printf("[ball detect] %s: hand-picked spots accepted %d / %zu%s\n", fc.file, fa, sc.size(),
                fc.balls.empty()
                    ? (", random spots accepted " + std::to_string(rfa) + " / 1000").c_str()
                    : "");
  }
  std::printf(
      "[ball detect] all frames: false accepts %d / %d hand-picked spots, %d / %d random spots\n",
      spot_acc, spots, random_acc, randoms);
  EXPECT_LE(spot_acc * 200, spots);      // <= 0.5 %
  EXPECT_LE(random_acc * 200, randoms);  // <= 0.5 %
}

}  // namespace
