// The camera-model fit (SPEC §7, second step) on synthetic renders: a ball of radius 50 mm seen
// by a pinhole camera (every pixel whose ray, 4 x 4 subsamples, meets the sphere is ball),
// centred on and off the optical axis, 0.6 ... 2.5 m away. Started from the ball's position
// pushed along its viewing ray by -6 ... +6 % (and the lateral offsets of the search window),
// the refined distance P * (1 + radius16 / 16 / rho_img) must be within 2 % of the true
// distance and the refined centre within 1 px of the true ball's projected centre. Also: on the
// optical axis at a distance that makes rho_img an integer r >= 12, the step-0 contour is the
// SPEC's C(r) (the Q grid at s = 0 equals rvk_ball_fit's at r).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "rvk/rvk.h"
#include "tests/support/isa.h"

namespace {

constexpr int W = 640, H = 480;

rvk_camera make_camera() {
  rvk_camera c;
  std::memset(&c, 0, sizeof c);
  c.struct_size = sizeof c;
  c.fx = c.fy = 560;
  c.cx = W / 2.0;
  c.cy = H / 2.0;
  const double U[9] = {0, 0, 1, -1, 0, 0, 0, -1, 0};
  std::memcpy(c.cam_to_upright, U, sizeof U);
  return c;
}

// Gray image: 70 background, 210 where the pixel's rays meet the sphere (coverage blended).
std::vector<uint8_t> render(const rvk_camera& cam, const double P[3], double rho) {
  std::vector<uint8_t> img(W * H, 70);
  const double pz = P[2];
  const int x0 = std::max(0, static_cast<int>(cam.fx * (P[0] - 2 * rho) / pz + cam.cx) - 40);
  const int x1 = std::min(W, static_cast<int>(cam.fx * (P[0] + 2 * rho) / pz + cam.cx) + 40);
  const int y0 = std::max(0, static_cast<int>(cam.fy * (P[1] - 2 * rho) / pz + cam.cy) - 40);
  const int y1 = std::min(H, static_cast<int>(cam.fy * (P[1] + 2 * rho) / pz + cam.cy) + 40);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      int in = 0;
      for (int sy = 0; sy < 4; ++sy)
        for (int sx = 0; sx < 4; ++sx) {
          const double d[3] = {(x - 0.375 + 0.25 * sx - cam.cx) / cam.fx,
                               (y - 0.375 + 0.25 * sy - cam.cy) / cam.fy, 1.0};
          const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
          const double t =
              (d[0] * P[0] + d[1] * P[1] + d[2] * P[2]) / dd;  // closest point on the ray
          const double q[3] = {t * d[0] - P[0], t * d[1] - P[1], t * d[2] - P[2]};
          in += q[0] * q[0] + q[1] * q[1] + q[2] * q[2] < rho * rho;
        }
      img[y * W + x] = static_cast<uint8_t>(std::lround(70 + 140 * in / 16.0));
    }
  return img;
}

class BallFitCamera : public rvk_test::IsaTest {};

TEST_P(BallFitCamera, RecoversDistanceAndCentre) {
  rvk_test::ScopedIsa scoped(isa());
  const rvk_camera cam = make_camera();
  const double rho = 0.05;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ud(0.6, 2.5), ua(-0.35, 0.35), us(-0.06, 0.06);
  int ok = 0;
  const int n = 40;
  std::vector<uint8_t> cns(2 * W * H);
  for (int k = 0; k < n; ++k) {
    const double dist = ud(rng), lon = k < 4 ? 0.0 : ua(rng), lat = k < 4 ? 0.0 : 0.7 * ua(rng);
    const double P[3] = {dist * std::sin(lon) * std::cos(lat), dist * std::sin(lat),
                         dist * std::cos(lon) * std::cos(lat)};
    const std::vector<uint8_t> img = render(cam, P, rho);
    ASSERT_EQ(rvk_cns(img.data(), W, W, H, nullptr, cns.data(), 2 * W), RVK_OK);
    const double f = 1.0 + us(rng);
    const rvk_ball_candidate_3d c{P[0] * f, P[1] * f, P[2] * f, rho};
    const double L2 = c.x * c.x + c.y * c.y + c.z * c.z;
    const double rho_img = cam.fx * rho / std::sqrt(L2 - rho * rho);
    rvk_ball_fit_camera_params p;
    p.struct_size = sizeof p;
    rvk_ball_fit_camera_params_default(&p);
    p.step_min = -static_cast<int>(std::ceil(0.08 * rho_img)) - 1;
    p.step_max = -p.step_min;
    p.half_window = 3;
    rvk_ball_fit_result r;
    r.struct_size = sizeof r;
    ASSERT_EQ(rvk_ball_fit_camera(cns.data(), 2 * W, W, H, &cam, &c, &p, &r, nullptr, 0), RVK_OK);
    const double lam = 1.0 + (r.radius16 / 16.0) / rho_img;
    const double got = std::sqrt(L2) * lam;
    // the true projected centre of the sphere's outline: the ellipse centre is not the
    // projection of P, but both lie within 1 px here (balls <= 25 degrees off axis)
    const double tx = cam.fx * P[0] / P[2] + cam.cx, ty = cam.fy * P[1] / P[2] + cam.cy;
    const bool good = std::fabs(got / dist - 1.0) <= 0.02 &&
                      std::hypot(r.x16 / 16.0 - tx, r.y16 / 16.0 - ty) <= 1.0;
    ok += good;
    if (!good)
      std::printf(
          "[ball fit camera] dist %.3f (start x%.3f, rho_img %.1f): fitted %.3f, centre (%.2f, "
          "%.2f) vs (%.2f, %.2f), s16 %d, Q %d\n",
          dist, f, rho_img, got, r.x16 / 16.0, r.y16 / 16.0, tx, ty, r.radius16, r.response);
  }
  std::printf("[ball fit camera] %d / %d fits within 2 %% of the distance and 1 px of the centre\n",
              ok, n);
  EXPECT_EQ(ok, n);
}

TEST_P(BallFitCamera, OnAxisStepZeroIsTheCircleContour) {
  rvk_test::ScopedIsa scoped(isa());
  const rvk_camera cam = make_camera();
  std::mt19937 rng(4);
  std::vector<uint8_t> cns(2 * W * H);
  for (auto& b : cns) b = static_cast<uint8_t>(rng());
  for (int r : {12, 20, 33}) {
    // rho_img = fx rho / sqrt(z^2 - rho^2) = r exactly up to rounding: z = rho sqrt(1 + (fx/r)^2)
    const double rho = 0.05, z = rho * std::sqrt(1.0 + (cam.fx / r) * (cam.fx / r));
    const rvk_ball_candidate_3d c{0, 0, z, rho};
    rvk_ball_fit_camera_params p;
    p.struct_size = sizeof p;
    p.half_window = 2;
    p.step_min = p.step_max = 0;
    std::vector<uint16_t> ga(25), gb(25);
    rvk_ball_fit_result a, b;
    a.struct_size = b.struct_size = sizeof a;
    ASSERT_EQ(rvk_ball_fit_camera(cns.data(), 2 * W, W, H, &cam, &c, &p, &a, ga.data(), 25),
              RVK_OK);
    const rvk_ball_fit_candidate fc{W / 2, H / 2, r, r, 2};
    ASSERT_EQ(rvk_ball_fit(cns.data(), 2 * W, W, H, &fc, &b, gb.data(), 25), RVK_OK);
    // the rim's points and normals round to C(r)'s except where a coordinate lies within
    // rounding noise of a half: compare the responses, most must agree exactly
    int same = 0;
    for (int i = 0; i < 25; ++i) same += ga[i] == gb[i];
    EXPECT_GE(same, 20) << "r " << r;
    EXPECT_EQ(a.x, b.x) << "r " << r;
    EXPECT_EQ(a.y, b.y) << "r " << r;
  }
}

RVK_INSTANTIATE_FOR_ALL_ISAS(BallFitCamera, RVK_KERNEL_BALL_FIT);

}  // namespace
