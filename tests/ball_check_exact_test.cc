// The ball check (SPEC §5 steps 1-5) against an independent restatement written here: sample
// placement (image model in double, camera model with Eigen rotations), brightness bonus,
// Otsu by brute force with exact integer comparison, integer means, pattern and lookup.
// Plus every error, the struct_size rules, no write on error, batch == singles.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "rvk/rvk.h"
#include "tests/ball_table_reference.h"
#include "tests/support/page_buffer.h"

namespace {

using ball_ref::kS;

struct Expected {
  int32_t verdict;
  uint32_t pattern;
  int32_t threshold, mean_dark, mean_bright;
  uint8_t b[20];
  int32_t px[20], py[20];
};

int32_t sat_pixel(double v) {
  if (v < -2147483648.0) return INT32_MIN;
  if (v > 2147483647.0) return INT32_MAX;
  return static_cast<int32_t>(v);
}

// Brute-force Otsu: every t in 0..254 with both classes non-empty, maximise
// Sd^2/nd + Sb^2/nb compared exactly by cross-multiplication; the first maximum wins.
bool otsu20(const uint8_t* v, int* t_out, int64_t* sd_out, int64_t* nd_out, int64_t* sb_out,
            int64_t* nb_out) {
  bool found = false;
  *t_out = -1;
  *sd_out = *nd_out = *sb_out = *nb_out = 0;
  int64_t best_num = 0, best_den = 1;
  for (int t = 0; t <= 254; ++t) {
    int64_t nd = 0, sd = 0, nb = 0, sb = 0;
    for (int i = 0; i < 20; ++i) {
      if (v[i] <= t) {
        ++nd;
        sd += v[i];
      } else {
        ++nb;
        sb += v[i];
      }
    }
    if (nd == 0 || nb == 0) continue;
    const int64_t num = sd * sd * nb + sb * sb * nd, den = nd * nb;
    if (!found || num * best_den > best_num * den) {
      found = true;
      best_num = num;
      best_den = den;
      *t_out = t;
      *sd_out = sd;
      *nd_out = nd;
      *sb_out = sb;
      *nb_out = nb;
    }
  }
  return found;
}

// Steps 2-5 given pixels (in image or not) and heights.
Expected finish(const std::vector<uint8_t>& img, int64_t stride, int w, int h, const double* px,
                const double* py, const double* height, bool behind_any, const bool* behind,
                double bonus, double min_contrast, const std::vector<uint8_t>& in_table) {
  Expected e{};
  bool inside = !behind_any;
  for (int i = 0; i < 20; ++i) {
    e.px[i] = behind[i] ? INT32_MIN : sat_pixel(px[i]);
    e.py[i] = behind[i] ? INT32_MIN : sat_pixel(py[i]);
    if (!behind[i] && !(px[i] >= 0 && px[i] < w && py[i] >= 0 && py[i] < h)) inside = false;
  }
  e.threshold = e.mean_dark = e.mean_bright = -1;
  e.pattern = 0;
  if (!inside) {
    e.verdict = RVK_BALL_REJECT_OUTSIDE;
    return e;
  }
  for (int i = 0; i < 20; ++i) {
    const double I = img[static_cast<size_t>(py[i] * stride + px[i])];
    const double v = std::floor(I * (1.0 + (1.0 - height[i]) * bonus));
    e.b[i] = static_cast<uint8_t>(std::min(255.0, v));
  }
  int t;
  int64_t sd, nd, sb, nb;
  if (!otsu20(e.b, &t, &sd, &nd, &sb, &nb)) {
    e.verdict = RVK_BALL_REJECT_NO_THRESHOLD;
    return e;
  }
  e.threshold = t;
  for (int i = 0; i < 20; ++i) e.pattern |= (e.b[i] > t ? 1u : 0u) << (19 - i);
  e.mean_dark = static_cast<int32_t>(sd / nd);
  e.mean_bright = static_cast<int32_t>(sb / nb);
  const double contrast = double(e.mean_bright - e.mean_dark) / double(e.mean_bright);
  if (!(contrast >= min_contrast)) {
    e.verdict = RVK_BALL_REJECT_LOW_CONTRAST;
    return e;
  }
  e.verdict = in_table[e.pattern] ? RVK_BALL_ACCEPTED : RVK_BALL_REJECT_PATTERN;
  return e;
}

Expected expect_image(const std::vector<uint8_t>& img, int64_t stride, int w, int h,
                      const rvk_ball_candidate& c, double bonus, double min_contrast,
                      const std::vector<uint8_t>& in_table) {
  double px[20], py[20], hh[20];
  bool behind[20] = {};
  for (int i = 0; i < 20; ++i) {
    px[i] = std::floor(c.cx + c.radius * kS[i][0] + 0.5);
    py[i] = std::floor(c.cy + c.radius * kS[i][1] + 0.5);
    hh[i] = -kS[i][1];
  }
  return finish(img, stride, w, h, px, py, hh, false, behind, bonus, min_contrast, in_table);
}

Expected expect_camera(const std::vector<uint8_t>& img, int64_t stride, int w, int h,
                       const rvk_camera& cam, const rvk_ball_candidate_3d& c, double bonus,
                       double min_contrast, const std::vector<uint8_t>& in_table) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  const Eigen::Matrix3d R = (AngleAxisd(-std::atan2(c.y, c.z), Vector3d::UnitX()) *
                             AngleAxisd(std::atan2(c.x, c.z), Vector3d::UnitY()))
                                .toRotationMatrix();
  Eigen::Matrix3d U;
  for (int i = 0; i < 9; ++i) U(i / 3, i % 3) = cam.cam_to_upright[i];
  const Vector3d t(c.x, c.y, c.z);
  double px[20], py[20], hh[20];
  bool behind[20] = {}, any = false;
  for (int i = 0; i < 20; ++i) {
    const Vector3d d = R * Vector3d(kS[i][0], kS[i][1], kS[i][2]);
    const Vector3d P = t + c.radius * d;
    hh[i] = (U * d).z();  // upright z is up
    behind[i] = !(P.z() > 0);
    any = any || behind[i];
    px[i] = std::floor(cam.fx * (P.x() / P.z()) + cam.cx + 0.5);
    py[i] = std::floor(cam.fy * (P.y() / P.z()) + cam.cy + 0.5);
  }
  return finish(img, stride, w, h, px, py, hh, any, behind, bonus, min_contrast, in_table);
}

void expect_equal(const Expected& e, const rvk_ball_check_result& r, const char* what, int k) {
  SCOPED_TRACE(::testing::Message() << what << " candidate " << k);
  ASSERT_EQ(r.verdict, e.verdict);
  ASSERT_EQ(r.threshold, e.threshold);
  ASSERT_EQ(r.mean_dark, e.mean_dark);
  ASSERT_EQ(r.mean_bright, e.mean_bright);
  ASSERT_EQ(r.pattern, e.pattern);
  for (int i = 0; i < 20; ++i) {
    ASSERT_EQ(r.px[i], e.px[i]) << i;
    ASSERT_EQ(r.py[i], e.py[i]) << i;
    ASSERT_EQ(r.brightness[i], e.verdict == RVK_BALL_REJECT_OUTSIDE ? 0 : e.b[i]) << i;
  }
}

// A level camera: upright x = camera z, y = -camera x, z = -camera y.
rvk_camera level_camera(double fx, double fy, double cx, double cy) {
  rvk_camera cam{};
  cam.struct_size = sizeof cam;
  cam.fx = fx;
  cam.fy = fy;
  cam.cx = cx;
  cam.cy = cy;
  const double U[9] = {0, 0, 1, -1, 0, 0, 0, -1, 0};
  std::memcpy(cam.cam_to_upright, U, sizeof U);
  return cam;
}

// Random blocky content with dark, mid and bright areas, so every step gets exercised.
std::vector<uint8_t> random_image(std::mt19937& rng, int w, int h, int64_t stride) {
  std::vector<uint8_t> img(static_cast<size_t>(stride * (h - 1) + w), 0x5a);
  std::uniform_int_distribution<int> any(0, 255), block(1, 12), kind(0, 5);
  for (int y0 = 0; y0 < h; y0 += 8) {
    for (int x0 = 0; x0 < w;) {
      const int bw = block(rng);
      const int k = kind(rng);
      const int base = k == 0 ? 10 : k == 1 ? 60 : k == 2 ? 200 : k == 3 ? 128 : any(rng);
      for (int y = y0; y < std::min(h, y0 + 8); ++y)
        for (int x = x0; x < std::min(w, x0 + bw); ++x)
          img[static_cast<size_t>(y * stride + x)] =
              static_cast<uint8_t>(k == 4 ? base : std::clamp(base + any(rng) % 9 - 4, 0, 255));
      x0 += bw;
    }
  }
  return img;
}

struct Table {
  rvk_ball_table* t = nullptr;
  std::vector<uint8_t> member = std::vector<uint8_t>(1u << 20, 0);
  Table() { EXPECT_EQ(rvk_ball_table_create(&t), RVK_OK); }
  ~Table() { rvk_ball_table_destroy(t); }
  void insert(uint32_t p) {
    ASSERT_EQ(rvk_ball_table_insert(t, p), RVK_OK);
    member[p] = 1;
  }
};

rvk_ball_check_result fresh() {
  rvk_ball_check_result r;
  std::memset(&r, 0xAB, sizeof r);
  r.struct_size = sizeof r;
  return r;
}

TEST(BallCheckExact, ImageModelMatchesRestatement) {
  std::mt19937 rng(12345);
  Table table;
  // Half of all patterns with an even popcount-ish hash, so lookups both hit and miss.
  for (uint32_t p = 0; p < (1u << 20); ++p)
    if (((p * 2654435761u) >> 31) & 1u) table.insert(p);
  int verdicts[5] = {};
  for (int round = 0; round < 40; ++round) {
    const int w = 16 + static_cast<int>(rng() % 300), h = 16 + static_cast<int>(rng() % 200);
    const int64_t stride = w + static_cast<int>(rng() % 5);
    const std::vector<uint8_t> img = random_image(rng, w, h, stride);
    std::uniform_real_distribution<double> ux(-10, w + 10), uy(-10, h + 10), ur(0.3, 60), ub(0, 3),
        uc(0, 0.8);
    rvk_ball_check_params params;
    params.struct_size = sizeof params;
    ASSERT_EQ(rvk_ball_check_params_default(&params), RVK_OK);
    if (round % 4 != 0) {
      params.brightness_bonus = ub(rng);
      params.min_contrast = uc(rng);
    }
    std::vector<rvk_ball_candidate> cands;
    std::vector<Expected> expected;
    for (int k = 0; k < 250; ++k) {
      rvk_ball_candidate c{ux(rng), uy(rng), ur(rng)};
      if (k % 7 == 0) {
        c.cx = std::round(c.cx);
        c.cy = std::round(c.cy) + 0.5;
      }  // ties
      if (k % 11 == 0) c.radius = std::max(1.0, std::round(c.radius));
      cands.push_back(c);
      expected.push_back(expect_image(img, stride, w, h, c, params.brightness_bonus,
                                      params.min_contrast, table.member));
      rvk_ball_check_result r = fresh();
      ASSERT_EQ(
          rvk_ball_check(img.data(), stride, w, h, table.t, &c, round % 4 ? &params : nullptr, &r),
          RVK_OK);
      expect_equal(expected.back(), r, "single", k);
      ++verdicts[r.verdict];
    }
    std::vector<rvk_ball_check_result> rs(cands.size(), fresh());
    ASSERT_EQ(rvk_ball_check_batch(img.data(), stride, w, h, table.t, cands.data(),
                                   static_cast<int32_t>(cands.size()), &params, rs.data()),
              RVK_OK);
    for (size_t k = 0; k < cands.size(); ++k) expect_equal(expected[k], rs[k], "batch", int(k));
  }
  // Every verdict occurred, so no step is untested.
  for (int v = 0; v < 5; ++v) EXPECT_GT(verdicts[v], 10) << "verdict " << v;
}

TEST(BallCheckExact, CameraModelMatchesRestatement) {
  std::mt19937 rng(777);
  Table table;
  for (uint32_t p = 0; p < (1u << 20); ++p)
    if (((p * 2246822519u) >> 30) & 1u) table.insert(p);
  int verdicts[5] = {};
  const int w = 320, h = 240;
  for (int round = 0; round < 20; ++round) {
    const std::vector<uint8_t> img = random_image(rng, w, h, w);
    std::uniform_real_distribution<double> uf(150, 600), uang(-0.6, 0.6), ulat(-0.6, 0.6),
        udist(0.3, 6), urad(0.03, 0.2), ub(0, 3), uc(0, 0.8);
    // One draw per declarator: argument and operand evaluation order is unspecified, and the
    // cameras must be the same on every target.
    const double fx = uf(rng), fy = uf(rng), dcx = uang(rng), dcy = uang(rng);
    rvk_camera cam = level_camera(fx, fy, w / 2.0 + dcx * 20, h / 2.0 + dcy * 20);
    // Tilt the camera: U = U_level * Rx(pitch) (a pitched camera, a little roll).
    const double pitch = uang(rng), roll = uang(rng) * 0.2;
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()))
                                  .toRotationMatrix();
    Eigen::Matrix3d L;
    for (int i = 0; i < 9; ++i) L(i / 3, i % 3) = cam.cam_to_upright[i];
    const Eigen::Matrix3d U = L * R;
    for (int i = 0; i < 9; ++i) cam.cam_to_upright[i] = U(i / 3, i % 3);
    rvk_ball_check_params params;
    params.struct_size = sizeof params;
    rvk_ball_check_params_default(&params);
    params.brightness_bonus = ub(rng);
    params.min_contrast = uc(rng);
    std::vector<rvk_ball_candidate_3d> cands;
    std::vector<Expected> expected;
    for (int k = 0; k < 200; ++k) {
      const double dist = udist(rng), lon = ulat(rng), lat = ulat(rng);
      rvk_ball_candidate_3d c{dist * std::sin(lon), dist * std::sin(lat),
                              dist * std::cos(lon) * std::cos(lat), urad(rng)};
      if (k % 13 == 0) c.x = 0;
      if (k % 17 == 0) c.y = 0;
      if (k % 29 == 0) c.radius = c.z * 1.2;  // camera inside the ball: samples behind
      cands.push_back(c);
      expected.push_back(expect_camera(img, w, w, h, cam, c, params.brightness_bonus,
                                       params.min_contrast, table.member));
      rvk_ball_check_result r = fresh();
      ASSERT_EQ(rvk_ball_check_camera(img.data(), w, w, h, table.t, &cam, &c, &params, &r), RVK_OK);
      expect_equal(expected.back(), r, "camera", k);
      ++verdicts[r.verdict];
    }
    std::vector<rvk_ball_check_result> rs(cands.size(), fresh());
    ASSERT_EQ(rvk_ball_check_camera_batch(img.data(), w, w, h, table.t, &cam, cands.data(),
                                          static_cast<int32_t>(cands.size()), &params, rs.data()),
              RVK_OK);
    for (size_t k = 0; k < cands.size(); ++k)
      expect_equal(expected[k], rs[k], "camera batch", int(k));
  }
  for (int v = 0; v < 5; ++v) EXPECT_GT(verdicts[v], 10) << "verdict " << v;
}

// On the optical axis of a level camera the camera model places the samples like the image
// model (h_i = -y_i, R = I) with the projected centre and radius fx * radius / z.
TEST(BallCheckExact, CameraOnAxisEqualsImageModelHeights) {
  Table table;
  std::mt19937 rng(5);
  const int w = 200, h = 160;
  const std::vector<uint8_t> img = random_image(rng, w, h, w);
  rvk_camera cam = level_camera(300, 300, 100.25, 80.25);
  for (double z : {1.0, 2.0, 3.5}) {
    const rvk_ball_candidate_3d c3{0, 0, z, 0.05};
    rvk_ball_check_result a = fresh();
    ASSERT_EQ(rvk_ball_check_camera(img.data(), w, w, h, table.t, &cam, &c3, nullptr, &a), RVK_OK);
    // Brightness: same heights as the image model, so equal b_i at the same pixels.
    for (int i = 0; i < 20; ++i) {
      const double I = img[static_cast<size_t>(a.py[i]) * w + a.px[i]];
      EXPECT_EQ(a.brightness[i], std::min(255.0, std::floor(I * (1.0 + (1.0 + kS[i][1]) * 1.5))));
    }
    EXPECT_EQ(a.px[13], 100);  // cap centre projects onto the principal point's pixel
    EXPECT_EQ(a.py[13], 80);
  }
}

TEST(BallCheckExact, ReportsPortable) {
  EXPECT_EQ(rvk_selected_isa(RVK_KERNEL_BALL_CHECK), RVK_ISA_PORTABLE);
}

TEST(BallCheckExact, Defaults) {
  rvk_ball_check_params p;
  p.struct_size = sizeof p;
  ASSERT_EQ(rvk_ball_check_params_default(&p), RVK_OK);
  EXPECT_EQ(p.struct_size, sizeof p);
  EXPECT_EQ(p.brightness_bonus, 1.5);
  EXPECT_EQ(p.min_contrast, 0.4);
  EXPECT_EQ(rvk_ball_check_params_default(nullptr), RVK_ERR_NULL_POINTER);
}

// A hand-made candidate: a synthetic pattern of exactly known brightness.
TEST(BallCheckExact, HandComputedExample) {
  Table table;
  const int w = 64, h = 64;
  std::vector<uint8_t> img(w * h, 0);
  // Samples at r = 20 around (32, 32): white (100) for even i, black (10) for odd i.
  const rvk_ball_candidate c{32, 32, 20};
  uint32_t pattern = 0;
  for (int i = 0; i < 20; ++i) {
    const int x = static_cast<int>(std::floor(32 + 20 * kS[i][0] + 0.5));
    const int y = static_cast<int>(std::floor(32 + 20 * kS[i][1] + 0.5));
    img[y * w + x] = i % 2 ? 10 : 100;
    pattern = (pattern << 1) | (i % 2 ? 0u : 1u);
  }
  rvk_ball_check_result r = fresh();
  ASSERT_EQ(rvk_ball_check(img.data(), w, w, h, table.t, &c, nullptr, &r), RVK_OK);
  EXPECT_EQ(r.verdict, RVK_BALL_REJECT_PATTERN);  // empty table
  EXPECT_EQ(r.pattern, pattern);
  EXPECT_EQ(r.pattern, 0xAAAAAu);
  table.insert(pattern);
  ASSERT_EQ(rvk_ball_check(img.data(), w, w, h, table.t, &c, nullptr, &r), RVK_OK);
  EXPECT_EQ(r.verdict, RVK_BALL_ACCEPTED);
  // Sample 0 (y = -0.7071): 100 * (1 + 0.2929 * 1.5) = 143.9 -> 143; sample 13 (y = 0): 250.
  EXPECT_EQ(r.brightness[0], 143);
  EXPECT_EQ(r.brightness[13], 10 * 5 / 2);  // odd: black, y = 0 -> x2.5
  EXPECT_EQ(r.px[13], 32);
  EXPECT_EQ(r.py[0], static_cast<int>(std::floor(32 - 20 * 0.7071067811865476 + 0.5)));
  // Uniform image: no threshold; a constant white image with black cap: low contrast.
  std::vector<uint8_t> flat(w * h, 0);
  ASSERT_EQ(rvk_ball_check(flat.data(), w, w, h, table.t, &c, nullptr, &r), RVK_OK);
  EXPECT_EQ(r.verdict, RVK_BALL_REJECT_NO_THRESHOLD);
  EXPECT_EQ(r.threshold, -1);
  EXPECT_EQ(r.mean_dark, -1);
  EXPECT_EQ(r.pattern, 0u);
  // A candidate hanging over the left border.
  const rvk_ball_candidate out{5, 32, 20};
  ASSERT_EQ(rvk_ball_check(img.data(), w, w, h, table.t, &out, nullptr, &r), RVK_OK);
  EXPECT_EQ(r.verdict, RVK_BALL_REJECT_OUTSIDE);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(r.brightness[i], 0);
  EXPECT_EQ(r.px[8], static_cast<int>(std::floor(5 - 20 * 0.7071067811865476 + 0.5)));
}

TEST(BallCheckExact, HugeCoordinatesSaturate) {
  Table table;
  std::vector<uint8_t> img(16 * 16, 1);
  const rvk_ball_candidate c{1e300, -1e300, 1e200};
  rvk_ball_check_result r = fresh();
  ASSERT_EQ(rvk_ball_check(img.data(), 16, 16, 16, table.t, &c, nullptr, &r), RVK_OK);
  EXPECT_EQ(r.verdict, RVK_BALL_REJECT_OUTSIDE);
  EXPECT_EQ(r.px[13], INT32_MAX);
  EXPECT_EQ(r.py[13], INT32_MIN);
}

// Extreme finite camera-model inputs: overflow to inf / NaN inside must give a clean
// rejection (samples outside or behind), never UB or an error.
TEST(BallCheckExact, ExtremeCameraCandidatesAreRejectedCleanly) {
  Table table;
  std::vector<uint8_t> img(32 * 32, 100);
  const rvk_camera cam = level_camera(1e300, 1e-300, 1e300, -1e300);
  const double big = std::numeric_limits<double>::max();
  for (const rvk_ball_candidate_3d& c :
       {rvk_ball_candidate_3d{big, big, big, big}, rvk_ball_candidate_3d{-big, 0, 1e-300, big},
        rvk_ball_candidate_3d{0, 0, std::numeric_limits<double>::denorm_min(), 1e-300},
        rvk_ball_candidate_3d{1e200, -1e200, 1e-200, 1e100}}) {
    rvk_ball_check_result r = fresh();
    ASSERT_EQ(rvk_ball_check_camera(img.data(), 32, 32, 32, table.t, &cam, &c, nullptr, &r),
              RVK_OK);
    EXPECT_EQ(r.verdict, RVK_BALL_REJECT_OUTSIDE);
    EXPECT_EQ(r.threshold, -1);
  }
}

TEST(BallCheckExact, OlderSmallerResultStruct) {
  Table table;
  std::mt19937 rng(3);
  const int w = 100, h = 100;
  const std::vector<uint8_t> img = random_image(rng, w, h, w);
  const rvk_ball_candidate cands[3] = {{50, 50, 20}, {40, 60, 15}, {10, 10, 30}};
  rvk_ball_check_result full[3];
  for (int k = 0; k < 3; ++k) {
    full[k] = fresh();
    ASSERT_EQ(rvk_ball_check(img.data(), w, w, h, table.t, &cands[k], nullptr, &full[k]), RVK_OK);
  }
  const uint32_t size = offsetof(rvk_ball_check_result, brightness);  // 24: up to mean_bright
  std::vector<uint8_t> buf(3 * size + 16, 0xCD);
  std::memcpy(buf.data(), &size, 4);
  ASSERT_EQ(rvk_ball_check_batch(img.data(), w, w, h, table.t, cands, 3, nullptr,
                                 reinterpret_cast<rvk_ball_check_result*>(buf.data())),
            RVK_OK);
  for (int k = 0; k < 3; ++k) {
    const uint8_t* e = buf.data() + k * size;
    if (k > 0) {
      for (int j = 0; j < 4; ++j) EXPECT_EQ(e[j], 0xCD);  // struct_size not written
    }
    EXPECT_EQ(std::memcmp(e + 4, reinterpret_cast<const uint8_t*>(&full[k]) + 4, size - 4), 0);
  }
  for (size_t j = 3 * size; j < buf.size(); ++j) EXPECT_EQ(buf[j], 0xCD);
  uint32_t got;
  std::memcpy(&got, buf.data(), 4);
  EXPECT_EQ(got, size);
}

TEST(BallCheckExact, ReadsOnlyInsideGuardedPlanes) {
  Table table;
  for (auto mode : {rvk_test::GuardedPlane::kEndAtPage, rvk_test::GuardedPlane::kStartAtPage}) {
    const int w = 77, h = 9;
    rvk_test::GuardedPlane plane(w, h, mode);
    for (int y = 0; y < h; ++y) std::memset(plane.row(y), 50 + 20 * y, w);
    // Balls touching every border (r = 5.6: samples reach 4 px beyond the centre).
    for (double cx = 3.5; cx <= w - 3.5; cx += 0.5)
      for (double cy = 3.5; cy <= h - 3.5; cy += 0.5) {
        const rvk_ball_candidate c{cx, cy, 5.6};
        rvk_ball_check_result r = fresh();
        ASSERT_EQ(rvk_ball_check(plane.data(), plane.stride(), w, h, table.t, &c, nullptr, &r),
                  RVK_OK);
      }
  }
}

TEST(BallCheckExact, Errors) {
  Table table;
  std::vector<uint8_t> img(64 * 64, 7);
  const rvk_ball_candidate c{32, 32, 10};
  rvk_ball_check_params p;
  p.struct_size = sizeof p;
  rvk_ball_check_params_default(&p);
  const rvk_camera cam = level_camera(300, 300, 32, 32);
  const rvk_ball_candidate_3d c3{0, 0, 2, 0.05};
  rvk_ball_check_result r = fresh();
  const rvk_ball_check_result sentinel = r;
  auto untouched = [&] { return std::memcmp(&r, &sentinel, sizeof r) == 0; };
  auto img_call = [&](const uint8_t* g, int64_t s, int32_t w, int32_t h, const rvk_ball_table* t,
                      const rvk_ball_candidate* cc, const rvk_ball_check_params* pp,
                      rvk_ball_check_result* rr) {
    return rvk_ball_check(g, s, w, h, t, cc, pp, rr);
  };
  const uint8_t* g = img.data();
  EXPECT_EQ(img_call(nullptr, 64, 64, 64, table.t, &c, &p, &r), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(img_call(g, 64, 64, 64, nullptr, &c, &p, &r), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(img_call(g, 64, 64, 64, table.t, nullptr, &p, &r), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(img_call(g, 64, 64, 64, table.t, &c, &p, nullptr), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(img_call(g, 64, 0, 64, table.t, &c, &p, &r), RVK_ERR_BAD_SIZE);
  EXPECT_EQ(img_call(g, 64, 64, -1, table.t, &c, &p, &r), RVK_ERR_BAD_SIZE);
  EXPECT_EQ(img_call(g, 63, 64, 64, table.t, &c, &p, &r), RVK_ERR_STRIDE_TOO_SMALL);
  EXPECT_EQ(img_call(g, -64, 64, 64, table.t, &c, &p, &r), RVK_ERR_STRIDE_TOO_SMALL);
  EXPECT_EQ(img_call(g, INT64_MAX / 2, 64, 64, table.t, &c, &p, &r), RVK_ERR_SIZE_OVERFLOW);
  for (uint32_t bad : {0u, 3u, 6u, uint32_t(sizeof p) + 4}) {
    rvk_ball_check_params q = p;
    q.struct_size = bad;
    EXPECT_EQ(img_call(g, 64, 64, 64, table.t, &c, &q, &r), RVK_ERR_BAD_STRUCT_SIZE) << bad;
  }
  for (uint32_t bad : {0u, 2u, 10u, uint32_t(sizeof r) + 4}) {
    rvk_ball_check_result q = sentinel;
    q.struct_size = bad;
    rvk_ball_check_result q0 = q;
    EXPECT_EQ(img_call(g, 64, 64, 64, table.t, &c, &p, &q), RVK_ERR_BAD_STRUCT_SIZE) << bad;
    EXPECT_EQ(std::memcmp(&q, &q0, sizeof q), 0);
  }
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  for (double bonus : {-0.001, 1000.5, inf, -inf, nan}) {
    rvk_ball_check_params q = p;
    q.brightness_bonus = bonus;
    EXPECT_EQ(img_call(g, 64, 64, 64, table.t, &c, &q, &r), RVK_ERR_BAD_PARAM) << bonus;
  }
  for (double mc : {inf, -inf, nan}) {
    rvk_ball_check_params q = p;
    q.min_contrast = mc;
    EXPECT_EQ(img_call(g, 64, 64, 64, table.t, &c, &q, &r), RVK_ERR_BAD_PARAM) << mc;
  }
  for (const rvk_ball_candidate& bad :
       {rvk_ball_candidate{nan, 1, 1}, rvk_ball_candidate{1, inf, 1}, rvk_ball_candidate{1, 1, 0},
        rvk_ball_candidate{1, 1, -2}, rvk_ball_candidate{1, 1, nan}, rvk_ball_candidate{1, 1, inf}})
    EXPECT_EQ(img_call(g, 64, 64, 64, table.t, &bad, &p, &r), RVK_ERR_BAD_PARAM);
  // Overlap: the result inside the plane, or over the candidate or params.
  {
    std::vector<uint8_t> big(64 * 64 + 512, 0);
    auto* inplane = reinterpret_cast<rvk_ball_check_result*>(big.data() + 64);
    std::memcpy(inplane, &sentinel, sizeof sentinel);
    EXPECT_EQ(img_call(big.data(), 64, 64, 64, table.t, &c, &p, inplane), RVK_ERR_OVERLAP);
    EXPECT_EQ(std::memcmp(inplane, &sentinel, sizeof sentinel), 0);
    rvk_ball_check_result holder = sentinel;
    auto* cand_in = reinterpret_cast<rvk_ball_candidate*>(reinterpret_cast<uint8_t*>(&holder) + 32);
    *cand_in = c;
    EXPECT_EQ(img_call(g, 64, 64, 64, table.t, cand_in, &p, &holder), RVK_ERR_OVERLAP);
  }
  EXPECT_TRUE(untouched());
  // Batch.
  EXPECT_EQ(rvk_ball_check_batch(g, 64, 64, 64, table.t, &c, -1, &p, &r), RVK_ERR_BAD_SIZE);
  EXPECT_EQ(rvk_ball_check_batch(g, 64, 64, 64, table.t, nullptr, 0, &p, nullptr), RVK_OK);
  EXPECT_EQ(rvk_ball_check_batch(g, 64, 64, 64, table.t, nullptr, 1, &p, &r), RVK_ERR_NULL_POINTER);
  {
    // One bad candidate among good ones: error, nothing written.
    const rvk_ball_candidate cs[3] = {c, c, {1, 1, nan}};
    rvk_ball_check_result rs[3] = {sentinel, sentinel, sentinel};
    EXPECT_EQ(rvk_ball_check_batch(g, 64, 64, 64, table.t, cs, 3, &p, rs), RVK_ERR_BAD_PARAM);
    for (auto& x : rs) EXPECT_EQ(std::memcmp(&x, &sentinel, sizeof x), 0);
  }
  EXPECT_TRUE(untouched());
  // Camera.
  auto cam_call = [&](const rvk_camera* cm, const rvk_ball_candidate_3d* cc) {
    return rvk_ball_check_camera(g, 64, 64, 64, table.t, cm, cc, &p, &r);
  };
  EXPECT_EQ(cam_call(nullptr, &c3), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(cam_call(&cam, nullptr), RVK_ERR_NULL_POINTER);
  {
    rvk_camera bad = cam;
    bad.struct_size = sizeof cam - 8;
    EXPECT_EQ(cam_call(&bad, &c3), RVK_ERR_BAD_STRUCT_SIZE);
  }
  auto bad_cam = [&](auto edit) {
    rvk_camera bad = cam;
    edit(bad);
    return cam_call(&bad, &c3);
  };
  EXPECT_EQ(bad_cam([](rvk_camera& k) { k.reserved = 1; }), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(bad_cam([](rvk_camera& k) { k.fx = 0; }), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(bad_cam([&](rvk_camera& k) { k.fy = nan; }), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(bad_cam([&](rvk_camera& k) { k.cx = inf; }), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(bad_cam([&](rvk_camera& k) { k.cam_to_upright[4] = nan; }), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(bad_cam([](rvk_camera& k) { k.cam_to_upright[2] = 1.001; }), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(bad_cam([](rvk_camera& k) {
              for (double& v : k.cam_to_upright) v = 0;
            }),
            RVK_ERR_BAD_PARAM);
  EXPECT_EQ(bad_cam([](rvk_camera& k) {
              for (int i = 0; i < 3; ++i) k.cam_to_upright[i] *= -1;
            }),
            RVK_ERR_BAD_PARAM);  // a reflection (det -1)
  for (const rvk_ball_candidate_3d& bad :
       {rvk_ball_candidate_3d{0, 0, 0, 0.1}, rvk_ball_candidate_3d{0, 0, -1, 0.1},
        rvk_ball_candidate_3d{0, 0, 1, 0}, rvk_ball_candidate_3d{nan, 0, 1, 0.1},
        rvk_ball_candidate_3d{0, inf, 1, 0.1}, rvk_ball_candidate_3d{0, 0, 1, -inf}})
    EXPECT_EQ(cam_call(&cam, &bad), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(rvk_ball_check_camera_batch(g, 64, 64, 64, table.t, nullptr, &c3, 1, &p, &r),
            RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_ball_check_camera_batch(g, 64, 64, 64, table.t, &cam, &c3, -3, &p, &r),
            RVK_ERR_BAD_SIZE);
  EXPECT_TRUE(untouched());
  // Valid calls still work.
  EXPECT_EQ(bad_cam([](rvk_camera& k) { k.cam_to_upright[2] = 1.00001; }), RVK_OK);  // tolerance
  EXPECT_EQ(cam_call(&cam, &c3), RVK_OK);
  EXPECT_EQ(img_call(g, 64, 64, 64, table.t, &c, nullptr, &r), RVK_OK);
}

}  // namespace
