// rvk_ball_fit*, rvk_contour_fit, rvk_ball_fit_camera, rvk_ball_detect*: validate everything
// (nothing written on an error), pick the response row's ISA once per call, run the SPEC §7
// search (kernels/common/ball_fit_search.inc); detection adds CNS of the needed rectangle
// (rvk_cns_rois) and the §5 check (kernels/ball/check.cc).
#include <cmath>
#include <cstring>

#include "kernels/api/validate.h"
#include "kernels/ball/check.h"
#include "kernels/ball/table.h"
#include "kernels/common/ball_fit.h"
#include "kernels/common/ball_fit_camera.h"

namespace rvk {

const IsaTable<FitRowsFn>& fit_table() {
  static const IsaTable<FitRowsFn> table = RVK_ISA_TABLE(fit_rows);
  return table;
}

uint32_t ball_fit_isa_paths() { return fit_table().paths(); }
int32_t ball_check_camera_fields(const rvk_camera* camera);  // ball_check_api.cc

namespace {

using namespace fit_math;

bool overlaps(const void* a, int64_t an, const void* b, int64_t bn) {
  if (!a || !b || an <= 0 || bn <= 0) return false;
  const uintptr_t a0 = reinterpret_cast<uintptr_t>(a), b0 = reinterpret_cast<uintptr_t>(b);
  return a0 < b0 + static_cast<uintptr_t>(bn) && b0 < a0 + static_cast<uintptr_t>(an);
}

// Array span of count elements of size bytes, or -1 if it does not fit the address space.
int64_t array_span(const void* p, int64_t size, int64_t count) {
  if (count > 0 && size > INT64_MAX / count) return -1;
  const int64_t n = size * count;
  const uintptr_t start = reinterpret_cast<uintptr_t>(p);
  if (static_cast<uint64_t>(n) > static_cast<uint64_t>(PTRDIFF_MAX) ||
      start > UINTPTR_MAX - static_cast<uintptr_t>(n))
    return -1;
  return n;
}

// The caller's result struct_size (results[0]) by the header's rule.
template <class T>
int32_t result_size(const T* r, uint32_t* size) {
  std::memcpy(size, r, sizeof *size);
  return *size >= 4 && *size <= sizeof(T) && *size % 4 == 0 ? RVK_OK : RVK_ERR_BAD_STRUCT_SIZE;
}

template <class T>
void store(const T& full, void* dst, uint32_t size) {
  std::memcpy(static_cast<uint8_t*>(dst) + 4, reinterpret_cast<const uint8_t*>(&full) + 4, size - 4);
}

bool valid(const rvk_ball_fit_candidate& c) {
  return in_range(c.x, -kMaxCoord, kMaxCoord) && in_range(c.y, -kMaxCoord, kMaxCoord) &&
         in_range(c.radius_min, kMinRadius, kMaxRadius) &&
         in_range(c.radius_max, c.radius_min, kMaxRadius) && in_range(c.half_window, 0, kMaxWindow);
}

int64_t grid_count(const rvk_ball_fit_candidate& c) {
  const int64_t n = 2 * static_cast<int64_t>(c.half_window) + 1;
  return (static_cast<int64_t>(c.radius_max) - c.radius_min + 1) * n * n;
}

// The fit fields of a fit or detect result.
template <class T>
void set_fit(const FitOutcome& o, T* r) {
  r->x = o.x;
  r->y = o.y;
  r->radius = o.r;
  r->x16 = o.x16;
  r->y16 = o.y16;
  r->radius16 = o.r16;
  r->response = o.q;
}

rvk_ball_fit_result to_result(const FitOutcome& o) {
  rvk_ball_fit_result r;
  r.struct_size = sizeof r;
  set_fit(o, &r);
  return r;
}

FitOutcome fit_circle(const CnsView& v, FitRowsFn row, const rvk_ball_fit_candidate& c,
                      uint16_t* grid) {
  return fit_search(v, row, c.x, c.y, c.half_window, c.radius_min, c.radius_max, kMinRadius,
                    kMaxRadius, [](int32_t r, FitPoint* p) { return circle_contour(r, p); }, grid);
}

// Pointers / sizes / strides of a CNS plane (order of rvk.h).
int32_t check_cns(const uint8_t* cns, int64_t stride, int32_t width, int32_t height,
                  PlaneRef* plane) {
  if (width <= 0 || height <= 0) return RVK_ERR_BAD_SIZE;
  *plane = PlaneRef{cns, stride, width, height, 2};
  return check_plane_layout(*plane);
}

int32_t run_fit(const uint8_t* cns, int64_t stride, int32_t width, int32_t height,
                const rvk_ball_fit_candidate* cands, int32_t count, rvk_ball_fit_result* results,
                uint16_t* grid, int64_t grid_n, bool single) {
  if (!cns || (count != 0 && (!cands || !results))) return RVK_ERR_NULL_POINTER;
  if (width <= 0 || height <= 0 || count < 0) return RVK_ERR_BAD_SIZE;
  PlaneRef plane;
  int32_t st = check_cns(cns, stride, width, height, &plane);
  if (st != RVK_OK) return st;
  if (count == 0) return RVK_OK;
  uint32_t size = 0;
  if ((st = result_size(results, &size)) != RVK_OK) return st;
  for (int32_t k = 0; k < count; ++k)
    if (!valid(cands[k])) return RVK_ERR_BAD_PARAM;
  if (single && grid && grid_n < grid_count(cands[0])) return RVK_ERR_BUFFER_TOO_SMALL;
  const int64_t span = array_span(results, size, count);
  if (span < 0) return RVK_ERR_SIZE_OVERFLOW;
  const int64_t cns_span = plane_span(plane);
  const int64_t cand_span = static_cast<int64_t>(sizeof *cands) * count;
  const int64_t grid_span = single && grid ? 2 * grid_count(cands[0]) : 0;
  if (overlaps(results, span, cns, cns_span) || overlaps(results, span, cands, cand_span) ||
      overlaps(grid, grid_span, cns, cns_span) || overlaps(grid, grid_span, cands, cand_span) ||
      overlaps(grid, grid_span, results, span))
    return RVK_ERR_OVERLAP;
  const FitRowsFn row = fit_table().select();
  const CnsView v{cns, stride, width, height};
  uint8_t* out = reinterpret_cast<uint8_t*>(results);
  for (int32_t k = 0; k < count; ++k) {
    const FitOutcome o = fit_circle(v, row, cands[k], single ? grid : nullptr);
    store(to_result(o), out + static_cast<int64_t>(k) * size, size);
  }
  return RVK_OK;
}

rvk_ball_fit_camera_params camera_defaults() {
  rvk_ball_fit_camera_params p;
  p.struct_size = sizeof p;
  p.half_window = 4;
  p.step_min = -3;
  p.step_max = 3;
  return p;
}

rvk_ball_detect_params detect_defaults() {
  rvk_ball_detect_params p;
  std::memset(&p, 0, sizeof p);
  p.struct_size = sizeof p;
  p.cns_min_contrast = 10;  // SPEC §3
  p.window_percent = 70;
  p.max_half_window = 64;
  p.radius_percent = 25;
  p.min_response = 0;
  p.recheck_steps = 3;
  p.reserved = 0;
  p.brightness_bonus = 1.5;  // SPEC §5
  p.check_min_contrast = 0.4;
  return p;
}

bool params_ok(const rvk_ball_detect_params& p) {
  return in_range(p.cns_min_contrast, 0, 255) && in_range(p.window_percent, 0, 200) &&
         in_range(p.max_half_window, 0, kMaxWindow) && in_range(p.radius_percent, 0, 90) &&
         in_range(p.min_response, 0, 65536) && in_range(p.recheck_steps, 0, 8) &&
         p.reserved == 0 && p.brightness_bonus >= 0.0 && p.brightness_bonus <= 1000.0 &&
         std::isfinite(p.check_min_contrast);
}

bool valid(const rvk_ball_candidate& c) {
  return std::isfinite(c.cx) && std::isfinite(c.cy) && std::isfinite(c.radius) && c.radius > 0.0 &&
         std::fabs(c.cx) <= kMaxCoord && std::fabs(c.cy) <= kMaxCoord;
}

// Step 1 of rvk_ball_detect: the fit candidate of a rough one.
rvk_ball_fit_candidate fit_candidate(const rvk_ball_candidate& c, const rvk_ball_detect_params& p) {
  rvk_ball_fit_candidate f;
  f.x = static_cast<int32_t>(std::floor(c.cx + 0.5));
  f.y = static_cast<int32_t>(std::floor(c.cy + 0.5));
  const double s = std::ceil(c.radius * p.window_percent / 100.0);
  f.half_window = s >= p.max_half_window ? p.max_half_window : static_cast<int32_t>(s);
  const double lo = std::floor(c.radius * (100 - p.radius_percent) / 100.0);
  const double hi = std::ceil(c.radius * (100 + p.radius_percent) / 100.0);
  f.radius_min = lo <= kMinRadius ? kMinRadius : (lo >= kMaxRadius ? kMaxRadius : static_cast<int32_t>(lo));
  f.radius_max = hi >= kMaxRadius ? kMaxRadius : (hi <= f.radius_min ? f.radius_min : static_cast<int32_t>(hi));
  return f;
}

// Step 2's rectangle (before clipping): |x0| <= 2^24, reach <= 255 + 1 + 512: fits int32.
rvk_rect cns_rect(const rvk_ball_fit_candidate& fc) {
  const int32_t reach = fc.half_window + 1 + fc.radius_max;
  return rvk_rect{fc.x - reach, fc.y - reach, 2 * reach + 1 + 15, 2 * reach + 1};
}

int32_t detect_common(const uint8_t* gray, int64_t stride, int32_t width, int32_t height,
                      const rvk_ball_table* table, const rvk_ball_candidate* cands,
                      int32_t count, const rvk_ball_detect_params* params, void* scratch,
                      int64_t scratch_bytes, rvk_ball_detect_result* results) {
  if (!gray || !table || !scratch || (count != 0 && (!cands || !results)))
    return RVK_ERR_NULL_POINTER;
  if (width <= 0 || height <= 0 || count < 0) return RVK_ERR_BAD_SIZE;
  const PlaneRef plane{gray, stride, width, height, 1};
  int32_t st = check_plane_layout(plane);
  if (st != RVK_OK) return st;
  rvk_ball_detect_params p = detect_defaults();
  if ((st = read_params(params, &p)) != RVK_OK) return st;
  uint32_t size = 0;
  if (count != 0 && (st = result_size(results, &size)) != RVK_OK) return st;
  if (!params_ok(p)) return RVK_ERR_BAD_PARAM;
  for (int32_t k = 0; k < count; ++k)
    if (!valid(cands[k])) return RVK_ERR_BAD_PARAM;
  const int64_t need = 2 * static_cast<int64_t>(width) * height;
  if (scratch_bytes < need) return RVK_ERR_BUFFER_TOO_SMALL;
  const int64_t gray_span = plane_span(plane);
  const int64_t cand_span = static_cast<int64_t>(sizeof *cands) * count;
  const int64_t par_span = params ? static_cast<int64_t>(sizeof *params) : 0;
  const int64_t tab_span = static_cast<int64_t>(sizeof *table);
  if (array_span(scratch, need, 1) < 0) return RVK_ERR_SIZE_OVERFLOW;
  if (overlaps(scratch, need, gray, gray_span) || overlaps(scratch, need, table, tab_span) ||
      overlaps(scratch, need, cands, cand_span) || overlaps(scratch, need, params, par_span))
    return RVK_ERR_OVERLAP;
  if (count == 0) return RVK_OK;
  const int64_t span = array_span(results, size, count);
  if (span < 0) return RVK_ERR_SIZE_OVERFLOW;
  if (overlaps(scratch, need, results, span) || overlaps(results, span, gray, gray_span) ||
      overlaps(results, span, table, tab_span) || overlaps(results, span, cands, cand_span) ||
      overlaps(results, span, params, par_span))
    return RVK_ERR_OVERLAP;

  const FitRowsFn row = fit_table().select();
  uint8_t* cns = static_cast<uint8_t*>(scratch);
  const int64_t cns_stride = 2 * static_cast<int64_t>(width);
  const CnsView v{cns, cns_stride, width, height};
  rvk_cns_params cp;
  cp.struct_size = sizeof cp;
  cp.min_contrast = p.cns_min_contrast;
  const ball::BonusFactors f = ball::image_bonus_factors(p.brightness_bonus);
  const ball::PatternSet& set = table->set;
  uint8_t* out = reinterpret_cast<uint8_t*>(results);
  for (int32_t k = 0; k < count; ++k) {
    const rvk_ball_fit_candidate fc = fit_candidate(cands[k], p);
    // Step 2: CNS of the pixels the search reads (+15 columns for the vector lanes).
    rvk_rect rect = cns_rect(fc);
    const int64_t rx0 = rect.x, ry0 = rect.y;
    const int64_t rx1 = rx0 + rect.width, ry1 = ry0 + rect.height;
    const int64_t cx0 = rx0 < 0 ? 0 : rx0, cy0 = ry0 < 0 ? 0 : ry0;
    const int64_t cx1 = rx1 > width ? width : rx1, cy1 = ry1 > height ? height : ry1;
    rvk_ball_detect_result r;
    std::memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    if (cx0 < cx1 && cy0 < cy1) {
      rect = rvk_rect{static_cast<int32_t>(cx0), static_cast<int32_t>(cy0),
                      static_cast<int32_t>(cx1 - cx0), static_cast<int32_t>(cy1 - cy0)};
      st = rvk_cns_rois(gray, stride, width, height, &cp, &rect, 1, cns, cns_stride);
      if (st != RVK_OK) return st;  // cannot happen: everything was validated above
    }
    // Step 3: the fit.
    const FitOutcome o = fit_circle(v, row, fc, nullptr);
    set_fit(o, &r);
    r.check_index = -1;
    r.threshold = r.mean_dark = r.mean_bright = -1;
    if (o.q < p.min_response) {
      r.verdict = RVK_BALL_REJECT_WEAK_FIT;
    } else {
      // Steps 5 and 6: the check at the fitted circle, then just inside it.
      const double fx = o.x16 / 16.0, fy = o.y16 / 16.0, fr = o.r16 / 16.0;
      rvk_ball_check_result cr, first;
      auto check = [&](double x, double y, double rad) {
        const rvk_ball_candidate c{x, y, rad};
        const ball::PlacedSamples s = ball::place_image(c, width, height);
        ball::check_placed(gray, stride, s, f, p.check_min_contrast, set, &cr);
        return cr.verdict == RVK_BALL_ACCEPTED;
      };
      bool ok = check(fx, fy, fr);
      first = cr;
      double ax = fx, ay = fy, ar = fr;
      int32_t index = 0;
      static const int kShift[5][2] = {{0, 0}, {-1, 0}, {1, 0}, {0, -1}, {0, 1}};
      for (int32_t s = 1; !ok && s <= p.recheck_steps; ++s)
        for (int c = 0; !ok && c < 5; ++c) {
          const double x = fx + kShift[c][0], y = fy + kShift[c][1], rad = fr * (1.0 - 0.05 * s);
          if (check(x, y, rad)) {
            ok = true;
            ax = x;
            ay = y;
            ar = rad;
            index = 1 + 5 * (s - 1) + c;
          }
        }
      const rvk_ball_check_result& used = ok ? cr : first;
      r.verdict = used.verdict;
      r.check_index = index;
      r.pattern = used.pattern;
      r.threshold = used.threshold;
      r.mean_dark = used.mean_dark;
      r.mean_bright = used.mean_bright;
      r.cx = ax;
      r.cy = ay;
      r.checked_radius = ar;
    }
    store(r, out + static_cast<int64_t>(k) * size, size);
  }
  return RVK_OK;
}

}  // namespace
}  // namespace rvk

extern "C" {

RVK_API int32_t rvk_ball_fit_grid_count(const rvk_ball_fit_candidate* candidate, int64_t* count) {
  if (!candidate || !count) return RVK_ERR_NULL_POINTER;
  if (!rvk::valid(*candidate)) return RVK_ERR_BAD_PARAM;
  *count = rvk::grid_count(*candidate);
  return RVK_OK;
}

RVK_API int32_t rvk_ball_fit(const uint8_t* cns, int64_t cns_stride, int32_t width, int32_t height,
                             const rvk_ball_fit_candidate* candidate, rvk_ball_fit_result* result,
                             uint16_t* grid, int64_t grid_count) {
  if (!cns || !candidate || !result) return RVK_ERR_NULL_POINTER;
  return rvk::run_fit(cns, cns_stride, width, height, candidate, 1, result, grid, grid_count, true);
}

RVK_API int32_t rvk_ball_fit_batch(const uint8_t* cns, int64_t cns_stride, int32_t width,
                                   int32_t height, const rvk_ball_fit_candidate* candidates,
                                   int32_t count, rvk_ball_fit_result* results) {
  return rvk::run_fit(cns, cns_stride, width, height, candidates, count, results, nullptr, 0,
                      false);
}

RVK_API int32_t rvk_contour_fit(const uint8_t* cns, int64_t cns_stride, int32_t width,
                                int32_t height, const int16_t* offsets, const int8_t* normals,
                                int32_t count, int32_t x0, int32_t y0, int32_t half_window,
                                rvk_ball_fit_result* result, uint16_t* grid, int64_t grid_count) {
  using namespace rvk;
  using namespace rvk::fit_math;
  if (!cns || !offsets || !normals || !result) return RVK_ERR_NULL_POINTER;
  if (width <= 0 || height <= 0 || count < 1 || count > kMaxPoints) return RVK_ERR_BAD_SIZE;
  PlaneRef plane;
  int32_t st = check_cns(cns, cns_stride, width, height, &plane);
  if (st != RVK_OK) return st;
  uint32_t size = 0;
  if ((st = result_size(result, &size)) != RVK_OK) return st;
  FitPoint pts[kMaxPoints];
  for (int32_t k = 0; k < count; ++k) {
    const int nx = normals[2 * k], ny = normals[2 * k + 1];
    if ((nx < 0 ? -nx : nx) + (ny < 0 ? -ny : ny) > 128) return RVK_ERR_BAD_PARAM;
    pts[k] = FitPoint{offsets[2 * k], offsets[2 * k + 1], static_cast<int8_t>(nx),
                      static_cast<int8_t>(ny)};
  }
  if (contour_d(pts, count) < 1 || !in_range(half_window, 0, kMaxWindow) ||
      !in_range(x0, -kMaxCoord, kMaxCoord) || !in_range(y0, -kMaxCoord, kMaxCoord))
    return RVK_ERR_BAD_PARAM;
  const int64_t n = 2 * static_cast<int64_t>(half_window) + 1;
  if (grid && grid_count < n * n) return RVK_ERR_BUFFER_TOO_SMALL;
  const int64_t cns_span = plane_span(plane), grid_span = grid ? 2 * n * n : 0;
  if (overlaps(result, size, cns, cns_span) || overlaps(result, size, offsets, 4 * int64_t{count}) ||
      overlaps(result, size, normals, 2 * int64_t{count}) || overlaps(grid, grid_span, cns, cns_span) ||
      overlaps(grid, grid_span, offsets, 4 * int64_t{count}) ||
      overlaps(grid, grid_span, normals, 2 * int64_t{count}) || overlaps(grid, grid_span, result, size))
    return RVK_ERR_OVERLAP;
  const FitRowsFn row = fit_table().select();
  const CnsView v{cns, cns_stride, width, height};
  const FitOutcome o = fit_search(
      v, row, x0, y0, half_window, 0, 0, 1, -1,  // one index; no r refinement
      [&](int32_t, FitPoint* p) {
        std::memcpy(p, pts, sizeof(FitPoint) * count);
        return count;
      },
      grid);
  rvk_ball_fit_result r = to_result(o);
  r.radius = r.radius16 = 0;
  store(r, result, size);
  return RVK_OK;
}

RVK_API int32_t rvk_ball_fit_camera_params_default(rvk_ball_fit_camera_params* params) {
  if (!params) return RVK_ERR_NULL_POINTER;
  return rvk::write_struct(rvk::camera_defaults(), params);
}

RVK_API int32_t rvk_ball_fit_camera(const uint8_t* cns, int64_t cns_stride, int32_t width,
                                    int32_t height, const rvk_camera* camera,
                                    const rvk_ball_candidate_3d* candidate,
                                    const rvk_ball_fit_camera_params* params,
                                    rvk_ball_fit_result* result, uint16_t* grid,
                                    int64_t grid_count) {
  using namespace rvk;
  using namespace rvk::fit_math;
  if (!cns || !camera || !candidate || !result) return RVK_ERR_NULL_POINTER;
  PlaneRef plane;
  int32_t st = check_cns(cns, cns_stride, width, height, &plane);
  if (st != RVK_OK) return st;
  uint32_t csize = 0;
  std::memcpy(&csize, camera, sizeof csize);
  if (csize != sizeof(rvk_camera)) return RVK_ERR_BAD_STRUCT_SIZE;
  rvk_ball_fit_camera_params p = camera_defaults();
  if ((st = read_params(params, &p)) != RVK_OK) return st;
  uint32_t size = 0;
  if ((st = result_size(result, &size)) != RVK_OK) return st;
  if ((st = ball_check_camera_fields(camera)) != RVK_OK) return st;  // rvk_ball_check_camera's rule
  const rvk_ball_candidate_3d& c = *candidate;
  if (!(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(c.radius) &&
        c.radius > 0.0 && c.z > c.radius))
    return RVK_ERR_BAD_PARAM;
  if (!in_range(p.half_window, 0, kMaxWindow) || p.step_min > p.step_max ||
      static_cast<int64_t>(p.step_max) - p.step_min > fit_camera::kMaxSteps - 1)
    return RVK_ERR_BAD_PARAM;
  fit_camera::Setup su;
  const double P[3] = {c.x, c.y, c.z};
  if ((st = fit_camera::setup(*camera, P, c.radius, &su)) != RVK_OK) return st;
  const int32_t nsteps = p.step_max - p.step_min + 1;
  static_assert(fit_camera::kMaxSteps * 64 * sizeof(FitPoint) <= 32768, "stack use");
  FitPoint contours[fit_camera::kMaxSteps][64];
  int32_t counts[fit_camera::kMaxSteps];
  for (int32_t i = 0; i < nsteps; ++i) {
    counts[i] = fit_camera::contour(*camera, su, p.step_min + i, contours[i]);
    if (counts[i] < 0) return RVK_ERR_BAD_PARAM;
  }
  const int64_t n = 2 * static_cast<int64_t>(p.half_window) + 1;
  if (grid && grid_count < nsteps * n * n) return RVK_ERR_BUFFER_TOO_SMALL;
  const int64_t cns_span = plane_span(plane), grid_span = grid ? 2 * nsteps * n * n : 0;
  if (overlaps(result, size, cns, cns_span) || overlaps(result, size, camera, sizeof *camera) ||
      overlaps(result, size, candidate, sizeof *candidate) ||
      overlaps(result, size, params, params ? sizeof *params : 0) ||
      overlaps(grid, grid_span, cns, cns_span) || overlaps(grid, grid_span, camera, sizeof *camera) ||
      overlaps(grid, grid_span, candidate, sizeof *candidate) ||
      overlaps(grid, grid_span, params, params ? sizeof *params : 0) ||
      overlaps(grid, grid_span, result, size))
    return RVK_ERR_OVERLAP;
  const FitRowsFn row = fit_table().select();
  const CnsView v{cns, cns_stride, width, height};
  const FitOutcome o = fit_search(
      v, row, su.x0, su.y0, p.half_window, p.step_min, p.step_max, p.step_min, p.step_max,
      [&](int32_t s, FitPoint* out) {
        const int32_t i = s - p.step_min;
        std::memcpy(out, contours[i], sizeof(FitPoint) * counts[i]);
        return counts[i];
      },
      grid);
  store(to_result(o), result, size);
  return RVK_OK;
}

RVK_API int32_t rvk_ball_detect_params_default(rvk_ball_detect_params* params) {
  if (!params) return RVK_ERR_NULL_POINTER;
  return rvk::write_struct(rvk::detect_defaults(), params);
}

RVK_API int32_t rvk_ball_detect_plan(const rvk_ball_candidate* candidate,
                                     const rvk_ball_detect_params* params,
                                     rvk_ball_fit_candidate* fit, rvk_rect* rect) {
  using namespace rvk;
  if (!candidate) return RVK_ERR_NULL_POINTER;
  if (!fit && !rect) return RVK_ERR_NO_OUTPUT;
  rvk_ball_detect_params p = detect_defaults();
  const int32_t st = read_params(params, &p);
  if (st != RVK_OK) return st;
  if (!params_ok(p) || !valid(*candidate)) return RVK_ERR_BAD_PARAM;
  const rvk_ball_fit_candidate fc = fit_candidate(*candidate, p);
  if (fit) *fit = fc;
  if (rect) *rect = cns_rect(fc);
  return RVK_OK;
}

RVK_API int32_t rvk_ball_detect_scratch_bytes(int32_t width, int32_t height, int64_t* bytes) {
  if (!bytes) return RVK_ERR_NULL_POINTER;
  if (width <= 0 || height <= 0) return RVK_ERR_BAD_SIZE;
  *bytes = 2 * static_cast<int64_t>(width) * height;
  return RVK_OK;
}

RVK_API int32_t rvk_ball_detect(const uint8_t* gray, int64_t stride, int32_t width,
                                int32_t height, const struct rvk_ball_table* table,
                                const rvk_ball_candidate* candidate,
                                const rvk_ball_detect_params* params, void* scratch,
                                int64_t scratch_bytes, rvk_ball_detect_result* result) {
  if (!gray || !table || !candidate || !scratch || !result) return RVK_ERR_NULL_POINTER;
  return rvk::detect_common(gray, stride, width, height, table, candidate, 1, params, scratch,
                            scratch_bytes, result);
}

RVK_API int32_t rvk_ball_detect_batch(const uint8_t* gray, int64_t stride, int32_t width,
                                      int32_t height, const struct rvk_ball_table* table,
                                      const rvk_ball_candidate* candidates, int32_t count,
                                      const rvk_ball_detect_params* params, void* scratch,
                                      int64_t scratch_bytes, rvk_ball_detect_result* results) {
  return rvk::detect_common(gray, stride, width, height, table, candidates, count, params,
                            scratch, scratch_bytes, results);
}

}  // extern "C"
