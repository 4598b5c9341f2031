#include "tests/stress/stress_jobs.h"

#include <rvk/rvk.h>

#include <cstring>

namespace rvk_stress {
namespace {

template <class T>
void append(std::vector<uint8_t>* out, const T& v) {
  const uint8_t* p = reinterpret_cast<const uint8_t*>(&v);
  out->insert(out->end(), p, p + sizeof v);
}

int32_t split_job(uint32_t seed, std::vector<uint8_t>* out) {
  const int32_t w = 2 * (8 + seed % 200), h = 1 + seed % 23;
  std::vector<uint8_t> frame(size_t(w) * h * 2);
  if (seed % 3 == 0) {
    rvk_render_demo_frame(w < 16 ? 16 : w, h < 16 ? 16 : h, nullptr, 0);  // an error path too
  }
  fill(&frame, seed);
  out->assign(size_t(w) * h * 4, 0);
  uint8_t* o = out->data();
  const size_t n = size_t(w) * h;
  return rvk_yuv422_split(frame.data(), 2 * w, w, h, seed & 1 ? RVK_FORMAT_YUYV : RVK_FORMAT_UYVY,
                          nullptr, o, w, o + n, w, o + 2 * n, w, o + 3 * n, w);
}

// A small table (at most 2^9 cells, up to 3 builder threads) applied to a frame, plus the planes.
int32_t hcl_job(uint32_t seed, std::vector<uint8_t>* out) {
  const int32_t by = 1 + seed % 3, bu = 1 + (seed / 3) % 3, bv = 1 + (seed / 9) % 3;
  int64_t cells = 0;
  int32_t st = rvk_hcl_table_size(by, bu, bv, &cells);
  if (st != RVK_OK) return st;
  std::vector<uint8_t> table(static_cast<size_t>(cells));
  if ((st = rvk_hcl_table_build(nullptr, by, bu, bv, static_cast<int32_t>(seed % 4), table.data(),
                                cells)) != RVK_OK)
    return st;
  const int32_t w = 2 * (1 + seed % 90), h = 1 + seed % 7;
  std::vector<uint8_t> frame(size_t(w) * h * 2);
  fill(&frame, seed);
  const size_t n = size_t(w) * h;
  out->assign(table.begin(), table.end());
  out->resize(table.size() + 4 * n, 0);
  uint8_t* o = out->data() + table.size();
  const int32_t format = seed & 1 ? RVK_FORMAT_YUYV : RVK_FORMAT_UYVY;
  if ((st = rvk_hcl_apply(frame.data(), 2 * w, w, h, format, table.data(), cells, by, bu, bv, o,
                          w)) != RVK_OK)
    return st;
  return rvk_hcl_planes(frame.data(), 2 * w, w, h, format, o + n, w, o + 2 * n, w, o + 3 * n, w);
}

// The whole image, then three rectangles (one clipped) into a second plane.
int32_t cns_job(uint32_t seed, std::vector<uint8_t>* out) {
  const int32_t w = 1 + seed % 150, h = 1 + seed % 19;
  std::vector<uint8_t> src(size_t(w) * h);
  fill(&src, seed);
  rvk_cns_params p;
  p.struct_size = sizeof p;
  rvk_cns_params_default(&p);
  p.min_contrast = static_cast<int32_t>(seed % 40);
  const size_t n = size_t(w) * h * 2;
  out->assign(2 * n, 0x33);
  int32_t st = rvk_cns(src.data(), w, w, h, &p, out->data(), 2 * w);
  if (st != RVK_OK) return st;
  const rvk_rect rects[3] = {{0, 0, w / 2, h / 2}, {w / 3, h / 3, w, h}, {-3, 1, 5, 2}};
  return rvk_cns_rois(src.data(), w, w, h, &p, rects, 3, out->data() + n, 2 * w);
}

void append_otsu(std::vector<uint8_t>* out, const rvk_otsu_result& r) {
  append(out, r.found);
  append(out, r.threshold);
  append(out, r.count_dark);
  append(out, r.count_bright);
  append(out, r.mean_dark);
  append(out, r.mean_bright);
}

// Histogram of the plane and of a rectangle, Otsu over the plane, the histogram and samples.
int32_t histogram_job(uint32_t seed, std::vector<uint8_t>* out) {
  const int32_t w = 1 + seed % 300, h = 1 + seed % 13;
  std::vector<uint8_t> src(size_t(w) * h);
  fill(&src, seed);
  if (seed & 2)  // a two-level image, so that Otsu finds a real split
    for (uint8_t& b : src) b = b < 100 ? 20 : 200;
  uint32_t hist[256], hist_rect[256];
  const rvk_rect rect{w / 4, h / 3, w / 2, h - h / 3};
  int32_t st = rvk_histogram(src.data(), w, w, h, nullptr, hist);
  if (st != RVK_OK) return st;
  if ((st = rvk_histogram(src.data(), w, w, h, &rect, hist_rect)) != RVK_OK) return st;
  rvk_otsu_result a, b, c;
  std::memset(&a, 0, sizeof a);
  a.struct_size = sizeof a;
  b = c = a;
  if ((st = rvk_otsu_plane(src.data(), w, w, h, &rect, &a)) != RVK_OK) return st;
  if ((st = rvk_otsu_histogram(hist, &b)) != RVK_OK) return st;
  if ((st = rvk_otsu_samples(src.data(), w < 20 ? w : 20, &c)) != RVK_OK) return st;
  out->clear();
  append(out, hist);
  append(out, hist_rect);
  append_otsu(out, a);
  append_otsu(out, b);
  append_otsu(out, c);
  return RVK_OK;
}

// The scratch variants on a region large enough for the pair table (>= 98 304 pixels), each
// job with its own scratch (the header's rule: one buffer per concurrent call).
int32_t histogram_scratch_job(uint32_t seed, std::vector<uint8_t>* out) {
  const int32_t w = 320 + seed % 64, h = 310 + seed % 7;
  std::vector<uint8_t> src(size_t(w) * h);
  fill(&src, seed);
  std::vector<uint8_t> scratch(static_cast<size_t>(rvk_histogram_scratch_bytes()), uint8_t(seed));
  uint32_t hist[256];
  int32_t st = rvk_histogram_with_scratch(src.data(), w, w, h, nullptr, hist, scratch.data(),
                                          static_cast<int64_t>(scratch.size()));
  if (st != RVK_OK) return st;
  rvk_otsu_result a;
  std::memset(&a, 0, sizeof a);
  a.struct_size = sizeof a;
  const rvk_rect rect{1, 2, w - 3, h - 2};
  if ((st = rvk_otsu_plane_with_scratch(src.data(), w, w, h, &rect, &a, scratch.data(),
                                        static_cast<int64_t>(scratch.size()))) != RVK_OK)
    return st;
  out->clear();
  append(out, hist);
  append_otsu(out, a);
  return RVK_OK;
}

// A table generated up-front from a tiny grid (allocation: fine in a job), then batch look-ups.
int32_t ball_table_job(uint32_t seed, std::vector<uint8_t>* out) {
  rvk_ball_table* t = nullptr;
  int32_t st = rvk_ball_table_create(&t);
  if (st != RVK_OK) return st;
  rvk_ball_grid g;
  std::memset(&g, 0, sizeof g);
  g.struct_size = sizeof g;
  g.a_min_deg = g.b_min_deg = g.c_min_deg = -10.0 - seed % 5;
  g.a_max_deg = g.b_max_deg = g.c_max_deg = 10.0;
  g.a_step_deg = g.b_step_deg = g.c_step_deg = 5.0;
  st = rvk_ball_table_generate(t, nullptr, &g, 1, nullptr, nullptr);
  std::vector<uint32_t> patterns(64 + seed % 64);
  uint32_t x = seed * 747796405u + 1u;
  for (uint32_t& p : patterns) {
    x = x * 1664525u + 1013904223u;
    p = x >> 12;  // < 2^20
  }
  uint32_t count = 0;
  if (st == RVK_OK) st = rvk_ball_table_count(t, &count);
  if (st == RVK_OK && count > 0) {  // make some look-ups hit: every pattern of the set
    std::vector<uint8_t> bits(RVK_BALL_PATTERN_COUNT / 8);
    st = rvk_ball_table_bits(t, bits.data(), static_cast<int64_t>(bits.size()));
    for (uint32_t p = 0; p < RVK_BALL_PATTERN_COUNT && st == RVK_OK; ++p)
      if ((bits[p >> 3] >> (p & 7)) & 1) patterns.push_back(p);
  }
  std::vector<uint8_t> found(patterns.size(), 0xEE);
  if (st == RVK_OK)
    st = rvk_ball_table_contains_batch(t, patterns.data(), static_cast<int32_t>(patterns.size()),
                                       found.data());
  rvk_ball_table_destroy(t);
  out->assign(found.begin(), found.end());
  append(out, count);
  return st;
}

// One table shared by every thread (read-only after creation), both candidate models, batches.
const rvk_ball_table* shared_table() {
  static const rvk_ball_table* table = [] {
    rvk_ball_table* t = nullptr;
    if (rvk_ball_table_create(&t) != RVK_OK) return static_cast<rvk_ball_table*>(nullptr);
    for (uint32_t k = 0; k < 20000; ++k) rvk_ball_table_insert(t, (k * 2654435761u) >> 12);
    return t;
  }();
  return table;
}

int32_t ball_check_job(uint32_t seed, std::vector<uint8_t>* out) {
  const int32_t w = 32 + seed % 200, h = 24 + seed % 150;
  std::vector<uint8_t> gray(size_t(w) * h);
  fill(&gray, seed);
  constexpr int kN = 6;
  rvk_ball_candidate c2[kN];
  rvk_ball_candidate_3d c3[kN];
  for (int k = 0; k < kN; ++k) {
    c2[k] = {w * (k + 1) / 8.0, h * (kN - k) / 8.0, 3.0 + (seed + 5 * k) % 20};
    c3[k] = {(k - 2.5) * 0.1, (k % 3 - 1) * 0.1, 1.0 + 0.5 * k, 0.05};
  }
  rvk_camera cam;
  std::memset(&cam, 0, sizeof cam);
  cam.struct_size = sizeof cam;
  cam.fx = cam.fy = w;
  cam.cx = w / 2.0;
  cam.cy = h / 2.0;
  const double level[9] = {0, 0, 1, -1, 0, 0, 0, -1, 0};
  std::memcpy(cam.cam_to_upright, level, sizeof level);
  rvk_ball_check_params p;
  p.struct_size = sizeof p;
  rvk_ball_check_params_default(&p);
  p.min_contrast = 0.1 * (seed % 5);
  rvk_ball_check_result r[2 * kN + 1];
  std::memset(r, 0, sizeof r);
  for (rvk_ball_check_result& e : r) e.struct_size = sizeof e;
  const rvk_ball_table* t = shared_table();
  int32_t st = rvk_ball_check_batch(gray.data(), w, w, h, t, c2, kN, &p, r);
  if (st == RVK_OK)
    st = rvk_ball_check_camera_batch(gray.data(), w, w, h, t, &cam, c3, kN, &p, r + kN);
  if (st == RVK_OK)
    st = rvk_ball_check(gray.data(), w, w, h, t, &c2[seed % kN], nullptr, &r[2 * kN]);
  out->clear();
  for (const rvk_ball_check_result& e : r) append(out, e);  // no padding: int32 and uint8[20]
  return st;
}

}  // namespace

const std::vector<Job>& all_jobs() {
  static const std::vector<Job> jobs = {
      {"split", split_job},
      {"hcl", hcl_job},
      {"cns", cns_job},
      {"histogram", histogram_job},
      {"ball_table", ball_table_job},
      {"ball_check", ball_check_job},
      {"histogram_scratch", histogram_scratch_job},
  };
  return jobs;
}

}  // namespace rvk_stress
