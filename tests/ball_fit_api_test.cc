// Bad input for every SPEC §7 entry point (rvk_ball_fit*, rvk_contour_fit, rvk_ball_fit_camera*,
// rvk_ball_detect*): NULL per pointer, bad sizes and strides, struct_size, out-of-range
// parameters, short buffers, overlap; each case checks the exact documented status and that no
// byte of any buffer changed. Also: the struct_size rules of the result and params structs
// (older, smaller structs get only their fields), the defaults, and the batch = single rule.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <algorithm>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "rvk/rvk.h"

namespace {

constexpr int W = 40, H = 30;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Every buffer a call may touch lives in one Env; a case may change it before the call.
struct Env {
  std::vector<uint8_t> gray, cns, scratch;
  std::vector<uint16_t> grid;
  rvk_ball_fit_candidate fc{20, 15, 5, 7, 3};
  rvk_ball_fit_result fr[2];
  rvk_ball_detect_result dr[2];
  rvk_ball_candidate cand[2] = {{20, 15, 6}, {10, 10, 5}};
  rvk_ball_detect_params dp;
  rvk_ball_fit_camera_params cp;
  rvk_camera cam;
  rvk_ball_candidate_3d c3{0.0, 0.0, 2.0, 0.05};
  int16_t off[8] = {3, 0, 0, 3, -3, 0, 0, -3};
  int8_t nrm[8] = {90, 0, 0, 90, -90, 0, 0, -90};
  rvk_ball_table* table = nullptr;

  Env() : gray(W * H), cns(2 * W * H), scratch(2 * W * H), grid(3 * 49) {
    for (size_t i = 0; i < gray.size(); ++i) gray[i] = static_cast<uint8_t>(i * 37);
    EXPECT_EQ(rvk_cns(gray.data(), W, W, H, nullptr, cns.data(), 2 * W), RVK_OK);
    for (auto& r : fr) {
      std::memset(&r, 0x5A, sizeof r);
      r.struct_size = sizeof r;
    }
    for (auto& r : dr) {
      std::memset(&r, 0x5A, sizeof r);
      r.struct_size = sizeof r;
    }
    dp.struct_size = sizeof dp;
    rvk_ball_detect_params_default(&dp);
    cp.struct_size = sizeof cp;
    rvk_ball_fit_camera_params_default(&cp);
    std::memset(&cam, 0, sizeof cam);
    cam.struct_size = sizeof cam;
    cam.fx = cam.fy = 400;
    cam.cx = W / 2.0;
    cam.cy = H / 2.0;
    const double U[9] = {0, 0, 1, -1, 0, 0, 0, -1, 0};
    std::memcpy(cam.cam_to_upright, U, sizeof U);
    EXPECT_EQ(rvk_ball_table_create(&table), RVK_OK);
  }
  ~Env() { rvk_ball_table_destroy(table); }

  // A fingerprint of every byte a call could write.
  std::string snapshot() const {
    std::string s;
    auto add = [&](const void* p, size_t n) { s.append(static_cast<const char*>(p), n); };
    add(gray.data(), gray.size());
    add(cns.data(), cns.size());
    add(scratch.data(), scratch.size());
    add(grid.data(), 2 * grid.size());
    add(fr, sizeof fr);
    add(dr, sizeof dr);
    add(&fc, sizeof fc);
    add(cand, sizeof cand);
    add(&dp, sizeof dp);
    add(&cp, sizeof cp);
    add(&cam, sizeof cam);
    add(&c3, sizeof c3);
    return s;
  }

  int32_t fit(const rvk_ball_fit_candidate* c, uint16_t* g = nullptr, int64_t gn = 0) {
    return rvk_ball_fit(cns.data(), 2 * W, W, H, c, fr, g, gn);
  }
  int32_t detect(const rvk_ball_detect_params* p, int64_t bytes = 2 * W * H) {
    return rvk_ball_detect(gray.data(), W, W, H, table, cand, p, scratch.data(), bytes, dr);
  }
  int32_t camera(const rvk_ball_fit_camera_params* p) {
    return rvk_ball_fit_camera(cns.data(), 2 * W, W, H, &cam, &c3, p, fr, nullptr, 0);
  }
};

struct Case {
  const char* name;
  int32_t want;
  std::function<void(Env&)> setup;  // edits the Env before the call (may be empty)
  std::function<int32_t(Env&)> call;
};

// Each case on a fresh Env: setup, snapshot, call; the status must be the documented one and,
// on an error, not one byte of any buffer may have changed.
void run_cases(const std::vector<Case>& cases) {
  for (const Case& c : cases) {
    Env e;
    if (c.setup) c.setup(e);
    const std::string before = e.snapshot();
    const int32_t st = c.call(e);
    EXPECT_EQ(st, c.want) << c.name;
    if (c.want != RVK_OK) {
      EXPECT_TRUE(before == e.snapshot()) << c.name << ": wrote on an error";
    }
  }
}

using E = Env&;

TEST(BallFitApi, FitBadInput) {
  run_cases({
      {"ok", RVK_OK, nullptr, [](E e) { return e.fit(&e.fc); }},
      {"ok with grid", RVK_OK, nullptr, [](E e) { return e.fit(&e.fc, e.grid.data(), 147); }},
      {"NULL cns", RVK_ERR_NULL_POINTER, nullptr,
       [](E e) { return rvk_ball_fit(nullptr, 2 * W, W, H, &e.fc, e.fr, nullptr, 0); }},
      {"NULL candidate", RVK_ERR_NULL_POINTER, nullptr, [](E e) { return e.fit(nullptr); }},
      {"NULL result", RVK_ERR_NULL_POINTER, nullptr,
       [](E e) { return rvk_ball_fit(e.cns.data(), 2 * W, W, H, &e.fc, nullptr, nullptr, 0); }},
      {"width 0", RVK_ERR_BAD_SIZE, nullptr,
       [](E e) { return rvk_ball_fit(e.cns.data(), 2 * W, 0, H, &e.fc, e.fr, nullptr, 0); }},
      {"height -1", RVK_ERR_BAD_SIZE, nullptr,
       [](E e) { return rvk_ball_fit(e.cns.data(), 2 * W, W, -1, &e.fc, e.fr, nullptr, 0); }},
      {"stride < 2 width", RVK_ERR_STRIDE_TOO_SMALL, nullptr,
       [](E e) { return rvk_ball_fit(e.cns.data(), 2 * W - 1, W, H, &e.fc, e.fr, nullptr, 0); }},
      {"stride overflow", RVK_ERR_SIZE_OVERFLOW, nullptr,
       [](E e) {
         return rvk_ball_fit(e.cns.data(), INT64_MAX / 2, W, H, &e.fc, e.fr, nullptr, 0);
       }},
      {"result struct_size 0", RVK_ERR_BAD_STRUCT_SIZE, [](E e) { e.fr[0].struct_size = 0; },
       [](E e) { return e.fit(&e.fc); }},
      {"result struct_size 6", RVK_ERR_BAD_STRUCT_SIZE, [](E e) { e.fr[0].struct_size = 6; },
       [](E e) { return e.fit(&e.fc); }},
      {"result struct_size too big", RVK_ERR_BAD_STRUCT_SIZE,
       [](E e) { e.fr[0].struct_size = sizeof(rvk_ball_fit_result) + 4; },
       [](E e) { return e.fit(&e.fc); }},
      {"radius_min 1", RVK_ERR_BAD_PARAM, [](E e) { e.fc.radius_min = 1; },
       [](E e) { return e.fit(&e.fc); }},
      {"radius_max < min", RVK_ERR_BAD_PARAM, [](E e) { e.fc.radius_max = 4; },
       [](E e) { return e.fit(&e.fc); }},
      {"radius_max 513", RVK_ERR_BAD_PARAM, [](E e) { e.fc.radius_max = 513; },
       [](E e) { return e.fit(&e.fc); }},
      {"half_window -1", RVK_ERR_BAD_PARAM, [](E e) { e.fc.half_window = -1; },
       [](E e) { return e.fit(&e.fc); }},
      {"half_window 256", RVK_ERR_BAD_PARAM, [](E e) { e.fc.half_window = 256; },
       [](E e) { return e.fit(&e.fc); }},
      {"x beyond 2^24", RVK_ERR_BAD_PARAM, [](E e) { e.fc.x = (1 << 24) + 1; },
       [](E e) { return e.fit(&e.fc); }},
      {"y below -2^24", RVK_ERR_BAD_PARAM, [](E e) { e.fc.y = -(1 << 24) - 1; },
       [](E e) { return e.fit(&e.fc); }},
      {"grid too small", RVK_ERR_BUFFER_TOO_SMALL, nullptr,
       [](E e) { return e.fit(&e.fc, e.grid.data(), 146); }},
      {"result inside cns", RVK_ERR_OVERLAP,
       [](E e) { std::memcpy(e.cns.data() + 8, &e.fr[0].struct_size, 4); },
       [](E e) {
         return rvk_ball_fit(e.cns.data(), 2 * W, W, H, &e.fc,
                             reinterpret_cast<rvk_ball_fit_result*>(e.cns.data() + 8), nullptr, 0);
       }},
      {"grid inside cns", RVK_ERR_OVERLAP, nullptr,
       [](E e) {
         return rvk_ball_fit(e.cns.data(), 2 * W, W, H, &e.fc, e.fr,
                             reinterpret_cast<uint16_t*>(e.cns.data() + 2), 147);
       }},
      {"grid overlaps result", RVK_ERR_OVERLAP, nullptr,
       [](E e) { return e.fit(&e.fc, reinterpret_cast<uint16_t*>(&e.fr[0].x), 147); }},
      {"batch count -1", RVK_ERR_BAD_SIZE, nullptr,
       [](E e) { return rvk_ball_fit_batch(e.cns.data(), 2 * W, W, H, &e.fc, -1, e.fr); }},
      {"batch count 0 NULLs", RVK_OK, nullptr,
       [](E e) { return rvk_ball_fit_batch(e.cns.data(), 2 * W, W, H, nullptr, 0, nullptr); }},
      {"batch NULL results", RVK_ERR_NULL_POINTER, nullptr,
       [](E e) { return rvk_ball_fit_batch(e.cns.data(), 2 * W, W, H, &e.fc, 1, nullptr); }},
      {"batch bad second candidate", RVK_ERR_BAD_PARAM, nullptr,
       [](E e) {
         const rvk_ball_fit_candidate c[2] = {e.fc, {0, 0, 9, 8, 0}};
         return rvk_ball_fit_batch(e.cns.data(), 2 * W, W, H, c, 2, e.fr);
       }},
      {"grid count NULL", RVK_ERR_NULL_POINTER, nullptr,
       [](E e) { return rvk_ball_fit_grid_count(&e.fc, nullptr); }},
      {"grid count bad candidate", RVK_ERR_BAD_PARAM, [](E e) { e.fc.radius_min = 600; },
       [](E e) {
         int64_t n = 0;
         return rvk_ball_fit_grid_count(&e.fc, &n);
       }},
  });
}

TEST(BallFitApi, ContourBadInput) {
  auto call = [](E e, int32_t count, int32_t S = 1, int64_t gn = 0, uint16_t* g = nullptr) {
    return rvk_contour_fit(e.cns.data(), 2 * W, W, H, e.off, e.nrm, count, 20, 15, S, e.fr, g, gn);
  };
  run_cases({
      {"ok", RVK_OK, nullptr, [=](E e) { return call(e, 4); }},
      {"NULL offsets", RVK_ERR_NULL_POINTER, nullptr,
       [](E e) {
         return rvk_contour_fit(e.cns.data(), 2 * W, W, H, nullptr, e.nrm, 4, 0, 0, 0, e.fr,
                                nullptr, 0);
       }},
      {"NULL normals", RVK_ERR_NULL_POINTER, nullptr,
       [](E e) {
         return rvk_contour_fit(e.cns.data(), 2 * W, W, H, e.off, nullptr, 4, 0, 0, 0, e.fr,
                                nullptr, 0);
       }},
      {"count 0", RVK_ERR_BAD_SIZE, nullptr, [=](E e) { return call(e, 0); }},
      {"count too big", RVK_ERR_BAD_SIZE, nullptr,
       [=](E e) { return call(e, RVK_CONTOUR_MAX_POINTS + 1); }},
      {"|nx| + |ny| = 129", RVK_ERR_BAD_PARAM, [](E e) { e.nrm[2] = 64, e.nrm[3] = -65; },
       [=](E e) { return call(e, 4); }},
      {"-128 + 1", RVK_ERR_BAD_PARAM, [](E e) { e.nrm[0] = -128, e.nrm[1] = 1; },
       [=](E e) { return call(e, 4); }},
      {"D = 0", RVK_ERR_BAD_PARAM, [](E e) { std::memset(e.nrm, 1, sizeof e.nrm); },
       [=](E e) { return call(e, 4); }},
      {"S = 256", RVK_ERR_BAD_PARAM, nullptr, [=](E e) { return call(e, 4, 256); }},
      {"grid too small", RVK_ERR_BUFFER_TOO_SMALL, nullptr,
       [=](E e) { return call(e, 4, 1, 8, e.grid.data()); }},
      {"result struct_size 2", RVK_ERR_BAD_STRUCT_SIZE, [](E e) { e.fr[0].struct_size = 2; },
       [=](E e) { return call(e, 4); }},
      {"result over the normals", RVK_ERR_OVERLAP, nullptr,
       [](E e) {
         alignas(8) uint8_t buf[64] = {};
         const uint32_t sz = sizeof(rvk_ball_fit_result);
         std::memcpy(buf, &sz, 4);
         std::memcpy(buf + 8, e.nrm, 8);
         return rvk_contour_fit(e.cns.data(), 2 * W, W, H, e.off,
                                reinterpret_cast<int8_t*>(buf + 8), 4, 0, 0, 0,
                                reinterpret_cast<rvk_ball_fit_result*>(buf), nullptr, 0);
       }},
  });
}

TEST(BallFitApi, CameraBadInput) {
  run_cases({
      {"ok", RVK_OK, nullptr, [](E e) { return e.camera(nullptr); }},
      {"ok params", RVK_OK, nullptr, [](E e) { return e.camera(&e.cp); }},
      {"NULL camera", RVK_ERR_NULL_POINTER, nullptr,
       [](E e) {
         return rvk_ball_fit_camera(e.cns.data(), 2 * W, W, H, nullptr, &e.c3, nullptr, e.fr,
                                    nullptr, 0);
       }},
      {"NULL candidate", RVK_ERR_NULL_POINTER, nullptr,
       [](E e) {
         return rvk_ball_fit_camera(e.cns.data(), 2 * W, W, H, &e.cam, nullptr, nullptr, e.fr,
                                    nullptr, 0);
       }},
      {"camera struct_size", RVK_ERR_BAD_STRUCT_SIZE, [](E e) { e.cam.struct_size -= 8; },
       [](E e) { return e.camera(nullptr); }},
      {"params struct_size 6", RVK_ERR_BAD_STRUCT_SIZE, [](E e) { e.cp.struct_size = 6; },
       [](E e) { return e.camera(&e.cp); }},
      {"camera fx 0", RVK_ERR_BAD_PARAM, [](E e) { e.cam.fx = 0; },
       [](E e) { return e.camera(nullptr); }},
      {"camera not a rotation", RVK_ERR_BAD_PARAM, [](E e) { e.cam.cam_to_upright[0] = 0.5; },
       [](E e) { return e.camera(nullptr); }},
      {"candidate z <= radius", RVK_ERR_BAD_PARAM, [](E e) { e.c3.z = 0.05; },
       [](E e) { return e.camera(nullptr); }},
      {"candidate NaN", RVK_ERR_BAD_PARAM, [](E e) { e.c3.x = kNaN; },
       [](E e) { return e.camera(nullptr); }},
      {"steps reversed", RVK_ERR_BAD_PARAM, [](E e) { e.cp.step_min = 2, e.cp.step_max = 1; },
       [](E e) { return e.camera(&e.cp); }},
      {"65 steps", RVK_ERR_BAD_PARAM, [](E e) { e.cp.step_min = -32, e.cp.step_max = 32; },
       [](E e) { return e.camera(&e.cp); }},
      {"image radius < 2", RVK_ERR_BAD_PARAM, [](E e) { e.c3.z = 100; },
       [](E e) { return e.camera(nullptr); }},
      {"grid too small", RVK_ERR_BUFFER_TOO_SMALL, nullptr,
       [](E e) {
         return rvk_ball_fit_camera(e.cns.data(), 2 * W, W, H, &e.cam, &e.c3, nullptr, e.fr,
                                    e.grid.data(), 10);
       }},
  });
}

TEST(BallFitApi, DetectBadInput) {
  run_cases({
      {"ok", RVK_OK, nullptr, [](E e) { return e.detect(nullptr); }},
      {"ok params", RVK_OK, nullptr, [](E e) { return e.detect(&e.dp); }},
      {"NULL gray", RVK_ERR_NULL_POINTER, nullptr,
       [](E e) {
         return rvk_ball_detect(nullptr, W, W, H, e.table, e.cand, nullptr, e.scratch.data(),
                                2 * W * H, e.dr);
       }},
      {"NULL table", RVK_ERR_NULL_POINTER, nullptr,
       [](E e) {
         return rvk_ball_detect(e.gray.data(), W, W, H, nullptr, e.cand, nullptr, e.scratch.data(),
                                2 * W * H, e.dr);
       }},
      {"NULL scratch", RVK_ERR_NULL_POINTER, nullptr,
       [](E e) {
         return rvk_ball_detect(e.gray.data(), W, W, H, e.table, e.cand, nullptr, nullptr,
                                2 * W * H, e.dr);
       }},
      {"NULL result", RVK_ERR_NULL_POINTER, nullptr,
       [](E e) {
         return rvk_ball_detect(e.gray.data(), W, W, H, e.table, e.cand, nullptr, e.scratch.data(),
                                2 * W * H, nullptr);
       }},
      {"height 0", RVK_ERR_BAD_SIZE, nullptr,
       [](E e) {
         return rvk_ball_detect(e.gray.data(), W, W, 0, e.table, e.cand, nullptr, e.scratch.data(),
                                2 * W * H, e.dr);
       }},
      {"stride < width", RVK_ERR_STRIDE_TOO_SMALL, nullptr,
       [](E e) {
         return rvk_ball_detect(e.gray.data(), W - 1, W, H, e.table, e.cand, nullptr,
                                e.scratch.data(), 2 * W * H, e.dr);
       }},
      {"params struct_size 12", RVK_ERR_BAD_STRUCT_SIZE, [](E e) { e.dp.struct_size = 12; },
       [](E e) { return e.detect(&e.dp); }},
      {"params struct_size too big", RVK_ERR_BAD_STRUCT_SIZE, [](E e) { e.dp.struct_size += 8; },
       [](E e) { return e.detect(&e.dp); }},
      {"result struct_size 0", RVK_ERR_BAD_STRUCT_SIZE, [](E e) { e.dr[0].struct_size = 0; },
       [](E e) { return e.detect(nullptr); }},
      {"cns sigma 256", RVK_ERR_BAD_PARAM, [](E e) { e.dp.cns_min_contrast = 256; },
       [](E e) { return e.detect(&e.dp); }},
      {"window 201 %", RVK_ERR_BAD_PARAM, [](E e) { e.dp.window_percent = 201; },
       [](E e) { return e.detect(&e.dp); }},
      {"max window 256", RVK_ERR_BAD_PARAM, [](E e) { e.dp.max_half_window = 256; },
       [](E e) { return e.detect(&e.dp); }},
      {"radius 91 %", RVK_ERR_BAD_PARAM, [](E e) { e.dp.radius_percent = 91; },
       [](E e) { return e.detect(&e.dp); }},
      {"min response -1", RVK_ERR_BAD_PARAM, [](E e) { e.dp.min_response = -1; },
       [](E e) { return e.detect(&e.dp); }},
      {"recheck 9", RVK_ERR_BAD_PARAM, [](E e) { e.dp.recheck_steps = 9; },
       [](E e) { return e.detect(&e.dp); }},
      {"reserved 1", RVK_ERR_BAD_PARAM, [](E e) { e.dp.reserved = 1; },
       [](E e) { return e.detect(&e.dp); }},
      {"bonus NaN", RVK_ERR_BAD_PARAM, [](E e) { e.dp.brightness_bonus = kNaN; },
       [](E e) { return e.detect(&e.dp); }},
      {"contrast inf", RVK_ERR_BAD_PARAM, [](E e) { e.dp.check_min_contrast = INFINITY; },
       [](E e) { return e.detect(&e.dp); }},
      {"candidate radius 0", RVK_ERR_BAD_PARAM, [](E e) { e.cand[0].radius = 0; },
       [](E e) { return e.detect(nullptr); }},
      {"candidate cx NaN", RVK_ERR_BAD_PARAM, [](E e) { e.cand[0].cx = kNaN; },
       [](E e) { return e.detect(nullptr); }},
      {"candidate cy 2^25", RVK_ERR_BAD_PARAM, [](E e) { e.cand[0].cy = 33554432.0; },
       [](E e) { return e.detect(nullptr); }},
      {"scratch too small", RVK_ERR_BUFFER_TOO_SMALL, nullptr,
       [](E e) { return e.detect(nullptr, 2 * W * H - 1); }},
      {"scratch is the gray plane", RVK_ERR_OVERLAP, nullptr,
       [](E e) {
         std::vector<uint8_t> big(3 * W * H);
         return rvk_ball_detect(big.data(), W, W, H, e.table, e.cand, nullptr,
                                big.data() + W * H - 1, 2 * W * H, e.dr);
       }},
      {"result inside scratch", RVK_ERR_OVERLAP,
       [](E e) { std::memcpy(e.scratch.data() + 16, &e.dr[0].struct_size, 4); },
       [](E e) {
         return rvk_ball_detect(e.gray.data(), W, W, H, e.table, e.cand, nullptr, e.scratch.data(),
                                2 * W * H,
                                reinterpret_cast<rvk_ball_detect_result*>(e.scratch.data() + 16));
       }},
      {"batch count -1", RVK_ERR_BAD_SIZE, nullptr,
       [](E e) {
         return rvk_ball_detect_batch(e.gray.data(), W, W, H, e.table, e.cand, -1, nullptr,
                                      e.scratch.data(), 2 * W * H, e.dr);
       }},
      {"batch count 0 NULLs", RVK_OK, nullptr,
       [](E e) {
         return rvk_ball_detect_batch(e.gray.data(), W, W, H, e.table, nullptr, 0, nullptr,
                                      e.scratch.data(), 2 * W * H, nullptr);
       }},
      {"batch second candidate bad", RVK_ERR_BAD_PARAM, [](E e) { e.cand[1].radius = -1; },
       [](E e) {
         return rvk_ball_detect_batch(e.gray.data(), W, W, H, e.table, e.cand, 2, nullptr,
                                      e.scratch.data(), 2 * W * H, e.dr);
       }},
      {"plan NULL candidate", RVK_ERR_NULL_POINTER, nullptr,
       [](E e) { return rvk_ball_detect_plan(nullptr, nullptr, &e.fc, nullptr); }},
      {"plan no output", RVK_ERR_NO_OUTPUT, nullptr,
       [](E e) { return rvk_ball_detect_plan(e.cand, nullptr, nullptr, nullptr); }},
      {"plan params struct_size", RVK_ERR_BAD_STRUCT_SIZE, [](E e) { e.dp.struct_size = 3; },
       [](E e) { return rvk_ball_detect_plan(e.cand, &e.dp, &e.fc, nullptr); }},
      {"plan bad candidate", RVK_ERR_BAD_PARAM, [](E e) { e.cand[0].radius = kNaN; },
       [](E e) { return rvk_ball_detect_plan(e.cand, nullptr, &e.fc, nullptr); }},
      {"plan bad params", RVK_ERR_BAD_PARAM, [](E e) { e.dp.window_percent = -1; },
       [](E e) { return rvk_ball_detect_plan(e.cand, &e.dp, &e.fc, nullptr); }},
      {"scratch bytes NULL", RVK_ERR_NULL_POINTER, nullptr,
       [](E) { return rvk_ball_detect_scratch_bytes(W, H, nullptr); }},
      {"scratch bytes width 0", RVK_ERR_BAD_SIZE, nullptr,
       [](E) {
         int64_t b = 0;
         return rvk_ball_detect_scratch_bytes(0, H, &b);
       }},
  });
}

TEST(BallFitApi, DefaultsAndStructSizes) {
  rvk_ball_detect_params p;
  std::memset(&p, 0xEE, sizeof p);
  p.struct_size = sizeof p;
  ASSERT_EQ(rvk_ball_detect_params_default(&p), RVK_OK);
  EXPECT_EQ(p.cns_min_contrast, 10);
  EXPECT_EQ(p.window_percent, 70);
  EXPECT_EQ(p.max_half_window, 64);
  EXPECT_EQ(p.radius_percent, 25);
  EXPECT_EQ(p.min_response, 0);
  EXPECT_EQ(p.recheck_steps, 3);
  EXPECT_EQ(p.reserved, 0);
  EXPECT_EQ(p.brightness_bonus, 1.5);
  EXPECT_EQ(p.check_min_contrast, 0.4);
  // a smaller struct: only its fields written
  std::memset(&p, 0xEE, sizeof p);
  p.struct_size = offsetof(rvk_ball_detect_params, radius_percent);  // 16: a multiple of 8
  ASSERT_EQ(rvk_ball_detect_params_default(&p), RVK_OK);
  EXPECT_EQ(p.max_half_window, 64);
  EXPECT_EQ(static_cast<uint32_t>(p.radius_percent), 0xEEEEEEEEu);
  EXPECT_EQ(rvk_ball_detect_params_default(nullptr), RVK_ERR_NULL_POINTER);
  p.struct_size = 2;
  EXPECT_EQ(rvk_ball_detect_params_default(&p), RVK_ERR_BAD_STRUCT_SIZE);
  rvk_ball_fit_camera_params c;
  c.struct_size = sizeof c;
  ASSERT_EQ(rvk_ball_fit_camera_params_default(&c), RVK_OK);
  EXPECT_EQ(c.half_window, 4);
  EXPECT_EQ(c.step_min, -3);
  EXPECT_EQ(c.step_max, 3);
  int64_t b = 0;
  ASSERT_EQ(rvk_ball_detect_scratch_bytes(640, 480, &b), RVK_OK);
  EXPECT_EQ(b, 2 * 640 * 480);

  // An older, smaller result struct: bytes past its struct_size untouched; the batch writes
  // elements of that size.
  Env e;
  alignas(8) uint8_t buf[2 * 16 + 8];
  std::memset(buf, 0xEE, sizeof buf);
  const uint32_t small = 16;  // struct_size, x, y, radius
  std::memcpy(buf, &small, 4);
  const rvk_ball_fit_candidate cs[2] = {e.fc, {10, 10, 3, 4, 2}};
  ASSERT_EQ(rvk_ball_fit_batch(e.cns.data(), 2 * W, W, H, cs, 2,
                               reinterpret_cast<rvk_ball_fit_result*>(buf)),
            RVK_OK);
  for (size_t i = 32; i < sizeof buf; ++i) EXPECT_EQ(buf[i], 0xEE) << i;
  rvk_ball_fit_result full[2];
  full[0].struct_size = sizeof full[0];
  full[1].struct_size = sizeof full[1];
  ASSERT_EQ(rvk_ball_fit(e.cns.data(), 2 * W, W, H, &cs[0], &full[0], nullptr, 0), RVK_OK);
  ASSERT_EQ(rvk_ball_fit(e.cns.data(), 2 * W, W, H, &cs[1], &full[1], nullptr, 0), RVK_OK);
  EXPECT_EQ(0, std::memcmp(buf + 4, reinterpret_cast<uint8_t*>(&full[0]) + 4, 12));
  EXPECT_EQ(0, std::memcmp(buf + 20, reinterpret_cast<uint8_t*>(&full[1]) + 4, 12));
  // element 1's "struct_size" bytes (offset 16) are a field of element 0's layout: untouched
  EXPECT_EQ(buf[16], 0xEE);
}

// The detection batch equals single calls, and the fit inside it equals rvk_ball_fit on a full
// CNS with the documented candidate derivation.
TEST(BallFitApi, DetectBatchEqualsSingleAndDocumentedSteps) {
  Env e;
  rvk_ball_table_insert(e.table, 0x12345);
  std::vector<rvk_ball_candidate> c = {
      {20, 15, 6}, {3, 3, 4}, {39.4, 29.6, 9.7}, {-100, 5, 3}, {20, 15, 700}};
  std::vector<rvk_ball_detect_result> batch(c.size());
  for (auto& r : batch) r.struct_size = sizeof r;
  ASSERT_EQ(rvk_ball_detect_batch(e.gray.data(), W, W, H, e.table, c.data(),
                                  static_cast<int32_t>(c.size()), nullptr, e.scratch.data(),
                                  2 * W * H, batch.data()),
            RVK_OK);
  for (size_t k = 0; k < c.size(); ++k) {
    rvk_ball_detect_result one;
    std::memset(&one, 0, sizeof one);
    one.struct_size = sizeof one;
    ASSERT_EQ(rvk_ball_detect(e.gray.data(), W, W, H, e.table, &c[k], nullptr, e.scratch.data(),
                              2 * W * H, &one),
              RVK_OK);
    EXPECT_EQ(0, std::memcmp(&one, &batch[k], sizeof one)) << k;
    // step 1 by hand: S = min(64, ceil(0.7 r)), radii floor(0.75 r) ... ceil(1.25 r) in [2, 512]
    rvk_ball_fit_candidate fc;
    fc.x = static_cast<int>(std::floor(c[k].cx + 0.5));
    fc.y = static_cast<int>(std::floor(c[k].cy + 0.5));
    fc.half_window = std::min(64, static_cast<int>(std::ceil(c[k].radius * 70 / 100.0)));
    fc.radius_min =
        std::min(512, std::max(2, static_cast<int>(std::floor(c[k].radius * 75 / 100.0))));
    fc.radius_max = std::min(
        512, std::max(fc.radius_min, static_cast<int>(std::ceil(c[k].radius * 125 / 100.0))));
    rvk_ball_fit_candidate planned;
    rvk_rect rect;
    ASSERT_EQ(rvk_ball_detect_plan(&c[k], nullptr, &planned, &rect), RVK_OK);
    EXPECT_EQ(0, std::memcmp(&planned, &fc, sizeof fc)) << k;
    const int reach = fc.half_window + 1 + fc.radius_max;
    EXPECT_EQ(rect.x, fc.x - reach);
    EXPECT_EQ(rect.y, fc.y - reach);
    EXPECT_EQ(rect.width, 2 * reach + 16);
    EXPECT_EQ(rect.height, 2 * reach + 1);
    rvk_ball_fit_result fr;
    fr.struct_size = sizeof fr;
    ASSERT_EQ(rvk_ball_fit(e.cns.data(), 2 * W, W, H, &fc, &fr, nullptr, 0), RVK_OK);
    EXPECT_EQ(one.x, fr.x) << k;
    EXPECT_EQ(one.y, fr.y) << k;
    EXPECT_EQ(one.radius, fr.radius) << k;
    EXPECT_EQ(one.x16, fr.x16) << k;
    EXPECT_EQ(one.y16, fr.y16) << k;
    EXPECT_EQ(one.radius16, fr.radius16) << k;
    EXPECT_EQ(one.response, fr.response) << k;
    // the check at the fitted circle (check_index 0) or a recheck; a rejection reports the
    // fitted circle
    if (one.verdict != RVK_BALL_ACCEPTED) {
      EXPECT_EQ(one.check_index, 0);
      EXPECT_EQ(one.cx, fr.x16 / 16.0);
      EXPECT_EQ(one.checked_radius, fr.radius16 / 16.0);
      rvk_ball_check_result cr;
      cr.struct_size = sizeof cr;
      const rvk_ball_candidate at{fr.x16 / 16.0, fr.y16 / 16.0, fr.radius16 / 16.0};
      ASSERT_EQ(rvk_ball_check(e.gray.data(), W, W, H, e.table, &at, nullptr, &cr), RVK_OK);
      EXPECT_EQ(one.verdict, cr.verdict) << k;
      EXPECT_EQ(one.pattern, cr.pattern) << k;
      EXPECT_EQ(one.threshold, cr.threshold) << k;
    }
  }
  // min_response 65536: every candidate is a weak fit, nothing checked
  rvk_ball_detect_params p;
  p.struct_size = sizeof p;
  rvk_ball_detect_params_default(&p);
  p.min_response = 65536;
  rvk_ball_detect_result r;
  r.struct_size = sizeof r;
  ASSERT_EQ(
      rvk_ball_detect(e.gray.data(), W, W, H, e.table, &c[0], &p, e.scratch.data(), 2 * W * H, &r),
      RVK_OK);
  EXPECT_EQ(r.verdict, RVK_BALL_REJECT_WEAK_FIT);
  EXPECT_EQ(r.check_index, -1);
  EXPECT_EQ(r.threshold, -1);
  EXPECT_EQ(rvk_selected_isa(RVK_KERNEL_BALL_FIT) & rvk_isas_supported(),
            rvk_selected_isa(RVK_KERNEL_BALL_FIT));
}

}  // namespace
