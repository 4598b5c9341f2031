// The ball check on the real NAO frames in ../shared/data/real (skipped when absent), with the
// default parameters (bonus 1.5, min contrast 0.4: NOT tuned to these frames) and the table of
// B-Human's ball texture on B-Human's 2016 grid (-60...60 step 2, 25 blur pairs: 9608
// patterns). (The full 1-degree grid, 4604 patterns, gives the same ball verdicts and 219 / 219
// nominal rejections, but its generation takes minutes on a loaded 2-core machine: too slow
// for a unit test by default; set RVK_BALL_CHECK_FULL_TABLE=1 to use it.)
//
//  - Balls: the README gives approximate centres and radii (by eye, or a COCO box). The test
//    refines each by a tiny deterministic search, centre +-3 px in 1 px steps and radius
//    x{0.85, 0.90, ..., 1.15} (343 candidates), and counts the ball as found if ANY candidate
//    is accepted.
//  - Non-balls: >= 20 hand-picked spots per frame (picked by eye on the PNG originals: line
//    crossings, penalty marks, robot parts, goal posts, field, background), each with a
//    plausible ball radius. A spot counts as rejected at its nominal candidate; the test also
//    reports how many stay rejected under the same search the balls get (the fair comparison).
// Rates are printed per frame (they go into the README).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "rvk/rvk.h"
#include "tests/ball_real_cases.h"
#include "tests/ball_table_reference.h"
#include "tests/support/frames.h"
#include "tests/support/isa.h"

namespace {

using ball_real::cases;
using ball_real::FrameCase;
using ball_real::Spot;
using ball_real::texture_table;

// The search around a spot: centre +-3 px, radius x 0.85 ... 1.15 (7 x 7 x 7 candidates).
std::vector<rvk_ball_candidate> search(const Spot& s) {
  std::vector<rvk_ball_candidate> c;
  for (int dy = -3; dy <= 3; ++dy)
    for (int dx = -3; dx <= 3; ++dx)
      for (int k = -3; k <= 3; ++k) c.push_back({s.x + dx, s.y + dy, s.r * (1.0 + 0.05 * k)});
  return c;
}

const char* verdict_name(int v) {
  static const char* n[5] = {"accepted", "outside", "no threshold", "low contrast", "pattern"};
  return v >= 0 && v < 5 ? n[v] : "?";
}

TEST(BallCheckReal, BallsAcceptedNonBallsRejected) {
  RVK_REQUIRE_SHARED_DATA();
#ifndef RVK_WITH_PNG
  GTEST_SKIP() << "needs libpng for the ball texture";
#endif
  const rvk_ball_table* table = texture_table();
  ASSERT_NE(table, nullptr) << "ball texture missing";
  int balls = 0, balls_found = 0, spots = 0, spots_rejected = 0, spots_rejected_search = 0;
  for (const FrameCase& fc : cases()) {
    SCOPED_TRACE(fc.file);
    rvk_test::Frame f;
    ASSERT_TRUE(rvk_test::parse_size_from_name(fc.file, &f.width, &f.height));
    ASSERT_TRUE(rvk_test::read_file(rvk_test::shared_dir() + "/data/real/" + fc.file, &f.yuyv));
    ASSERT_EQ(f.yuyv.size(), static_cast<size_t>(2 * f.width * f.height));
    std::vector<uint8_t> gray(static_cast<size_t>(f.width) * f.height);
    for (size_t i = 0; i < gray.size(); ++i) gray[i] = f.yuyv[2 * i];  // YUYV: Y at even bytes
    auto run = [&](const std::vector<rvk_ball_candidate>& c) {
      rvk_ball_check_result init;
      init.struct_size = sizeof init;
      std::vector<rvk_ball_check_result> r(c.size(), init);
      EXPECT_EQ(rvk_ball_check_batch(gray.data(), f.width, f.width, f.height, table, c.data(),
                                     static_cast<int32_t>(c.size()), nullptr, r.data()),
                RVK_OK);
      return r;
    };
    int found = 0;
    for (const Spot& b : fc.balls) {
      const std::vector<rvk_ball_candidate> c = search(b);
      const std::vector<rvk_ball_check_result> r = run(c);
      int n_acc = 0, first = -1, nominal = run({{b.x, b.y, b.r}})[0].verdict;
      for (size_t k = 0; k < r.size(); ++k)
        if (r[k].verdict == RVK_BALL_ACCEPTED && (n_acc++, first < 0)) first = static_cast<int>(k);
      std::printf(
          "[ball check] %s: ball (%.1f, %.1f, r %.1f) nominal %s; search: %d / %zu accepted%s\n",
          fc.file, b.x, b.y, b.r, verdict_name(nominal), n_acc, r.size(),
          first >= 0 ? "" : " -> MISSED");
      if (first >= 0)
        std::printf("[ball check]   first accepted at (%.1f, %.1f, r %.2f)\n", c[first].cx,
                    c[first].cy, c[first].radius);
      found += n_acc > 0;
      EXPECT_EQ(n_acc > 0, b.expect_found) << b.what;
    }
    int rej = 0, rej_search = 0;
    for (const Spot& s : fc.spots) {
      const rvk_ball_check_result r0 = run({{s.x, s.y, s.r}})[0];
      const bool nominal_rejected = r0.verdict != RVK_BALL_ACCEPTED;
      int n_acc = 0;
      for (const rvk_ball_check_result& r : run(search(s))) n_acc += r.verdict == RVK_BALL_ACCEPTED;
      rej += nominal_rejected;
      rej_search += n_acc == 0;
      if (!nominal_rejected || n_acc)
        std::printf(
            "[ball check]   spot (%.0f, %.0f, r %.0f) %s: nominal %s, search accepts %d / 343\n",
            s.x, s.y, s.r, s.what, verdict_name(r0.verdict), n_acc);
      EXPECT_NE(r0.verdict, RVK_BALL_REJECT_OUTSIDE) << "spot must lie inside: " << s.what;
    }
    std::printf(
        "[ball check] %s: balls %d / %zu found; non-ball spots rejected %d / %zu (nominal), "
        "%d / %zu (under the search)\n",
        fc.file, found, fc.balls.size(), rej, fc.spots.size(), rej_search, fc.spots.size());
    EXPECT_GE(fc.spots.size(), 20u);
    EXPECT_EQ(rej, static_cast<int>(fc.spots.size()));  // every spot rejected at its candidate
    EXPECT_GE(rej_search,
              static_cast<int>(fc.spots.size()) * 9 / 10);  // and mostly under the search
    balls += static_cast<int>(fc.balls.size());
    balls_found += found;
    spots += static_cast<int>(fc.spots.size());
    spots_rejected += rej;
    spots_rejected_search += rej_search;
  }
  std::printf(
      "[ball check] all frames: balls %d / %d; spots rejected %d / %d nominal, %d / %d under "
      "the search\n",
      balls_found, balls, spots_rejected, spots, spots_rejected_search, spots);
}

}  // namespace
