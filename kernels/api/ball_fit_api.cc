// rvk_ball_fit*, rvk_contour_fit, rvk_ball_fit_camera, rvk_ball_detect*: validate everything
// (nothing written on an error), pick the response row's ISA once per call, run the SPEC §7
// search (fit_search in kernels/common/ball_fit.h); detection adds CNS of the needed rectangle
// (rvk_cns_rois) and the §5 check (kernels/ball/check.cc).
#include <cmath>
#include <cstdio>
#include <cstring>

#include "kernels/api/error_detail.h"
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
int32_t result_size(const T* r, uint32_t* size, const char* arg) {
  std::memcpy(size, r, sizeof *size);
  if (*size >= 4 && *size <= sizeof(T) && *size % 4 == 0) return RVK_OK;
  return fail(RVK_ERR_BAD_STRUCT_SIZE,
              "%s->struct_size = %u, allowed a multiple of 4 from 4 up to %u", arg, *size,
              static_cast<unsigned>(sizeof(T)));
}

// A fit candidate's fields out of range: the detail names them all with the allowed ranges.
int32_t fail_candidate(const char* arg, const rvk_ball_fit_candidate& c) {
  return fail(RVK_ERR_BAD_PARAM,
              "%s = {x %d, y %d, radius %d ... %d, half_window %d}, allowed x, y -%d ... %d, "
              "radius_min %d ... radius_max <= %d, half_window 0 ... %d",
              arg, c.x, c.y, c.radius_min, c.radius_max, c.half_window, kMaxCoord, kMaxCoord,
              kMinRadius, kMaxRadius, kMaxWindow);
}

template <class T>
void store(const T& full, void* dst, uint32_t size) {
  std::memcpy(static_cast<uint8_t*>(dst) + 4, reinterpret_cast<const uint8_t*>(&full) + 4,
              size - 4);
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
  return fit_search(
      v, row, c.x, c.y, c.half_window, c.radius_min, c.radius_max, kMinRadius, kMaxRadius,
      [](int32_t r, FitPoint* p) { return circle_contour(r, p); }, grid);
}

// Pointers / sizes / strides of a CNS plane (order of rvk.h).
int32_t check_cns(const uint8_t* cns, int64_t stride, int32_t width, int32_t height,
                  PlaneRef* plane) {
  const int32_t st = check_size_named(width, height);
  if (st != RVK_OK) return st;
  *plane = PlaneRef{cns, stride, width, height, 2};
  return check_plane_named(*plane, "cns");
}

int32_t run_fit(const uint8_t* cns, int64_t stride, int32_t width, int32_t height,
                const rvk_ball_fit_candidate* cands, int32_t count, rvk_ball_fit_result* results,
                uint16_t* grid, int64_t grid_n, bool single) {
  const char* const cand_name = single ? "candidate" : "candidates";
  const char* const res_name = single ? "result" : "results";
  if (!cns || (count != 0 && (!cands || !results)))
    return fail(RVK_ERR_NULL_POINTER, "%s is NULL", !cns ? "cns" : !cands ? cand_name : res_name);
  if (count < 0) return fail(RVK_ERR_BAD_SIZE, "count = %d, allowed >= 0", count);
  PlaneRef plane;
  int32_t st = check_cns(cns, stride, width, height, &plane);
  if (st != RVK_OK) return st;
  if (count == 0) return RVK_OK;
  uint32_t size = 0;
  if ((st = result_size(results, &size, res_name)) != RVK_OK) return st;
  for (int32_t k = 0; k < count; ++k)
    if (!valid(cands[k])) {
      char arg[32] = "*candidate";
      if (!single) std::snprintf(arg, sizeof arg, "candidates[%d]", k);
      return fail_candidate(arg, cands[k]);
    }
  if (single && grid && grid_n < grid_count(cands[0]))
    return fail(RVK_ERR_BUFFER_TOO_SMALL,
                "grid_count = %lld, allowed >= (radius_max - radius_min + 1) * (2 * half_window + "
                "1)^2 = %lld",
                static_cast<long long>(grid_n), static_cast<long long>(grid_count(cands[0])));
  const int64_t span = array_span(results, size, count);
  if (span < 0)
    return fail(RVK_ERR_SIZE_OVERFLOW, "%s: %d of %u bytes do not fit the address space", res_name,
                count, size);
  const int64_t cns_span = plane_span(plane);
  const int64_t cand_span = static_cast<int64_t>(sizeof *cands) * count;
  const int64_t grid_span = single && grid ? 2 * grid_count(cands[0]) : 0;
  if (overlaps(results, span, cns, cns_span) || overlaps(results, span, cands, cand_span) ||
      overlaps(grid, grid_span, cns, cns_span) || overlaps(grid, grid_span, cands, cand_span) ||
      overlaps(grid, grid_span, results, span))
    return fail(
        RVK_ERR_OVERLAP, "%s overlaps %s",
        overlaps(results, span, cns, cns_span) || overlaps(results, span, cands, cand_span)
            ? res_name
            : "grid",
        overlaps(results, span, cns, cns_span) || overlaps(grid, grid_span, cns, cns_span) ? "cns"
        : overlaps(results, span, cands, cand_span) || overlaps(grid, grid_span, cands, cand_span)
            ? cand_name
            : res_name);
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
         in_range(p.min_response, 0, 65536) && in_range(p.recheck_steps, 0, 8) && p.reserved == 0 &&
         p.brightness_bonus >= 0.0 && p.brightness_bonus <= 1000.0 &&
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
  f.radius_min =
      lo <= kMinRadius ? kMinRadius : (lo >= kMaxRadius ? kMaxRadius : static_cast<int32_t>(lo));
  f.radius_max = hi >= kMaxRadius ? kMaxRadius
                                  : (hi <= f.radius_min ? f.radius_min : static_cast<int32_t>(hi));
  return f;
}

// Step 2's rectangle (before clipping): |x0| <= 2^24, reach <= 255 + 1 + 512: fits int32.
rvk_rect cns_rect(const rvk_ball_fit_candidate& fc) {
  const int32_t reach = fc.half_window + 1 + fc.radius_max;
  return rvk_rect{fc.x - reach, fc.y - reach, 2 * reach + 1 + 15, 2 * reach + 1};
}

int32_t detect_common(const uint8_t* gray, int64_t stride, int32_t width, int32_t height,
                      const rvk_ball_table* table, const rvk_ball_candidate* cands, int32_t count,
                      const rvk_ball_detect_params* params, void* scratch, int64_t scratch_bytes,
                      rvk_ball_detect_result* results, bool detect_single) {
  const bool single = count == 1 && detect_single;
  const char* const cand_name = single ? "candidate" : "candidates";
  const char* const res_name = single ? "result" : "results";
  if (!gray || !table || !scratch || (count != 0 && (!cands || !results)))
    return fail(RVK_ERR_NULL_POINTER, "%s is NULL",
                !gray      ? "gray"
                : !table   ? "table"
                : !scratch ? "scratch"
                : !cands   ? cand_name
                           : res_name);
  if (count < 0) return fail(RVK_ERR_BAD_SIZE, "count = %d, allowed >= 0", count);
  int32_t st = check_size_named(width, height);
  if (st != RVK_OK) return st;
  const PlaneRef plane{gray, stride, width, height, 1};
  if ((st = check_plane_named(plane, "gray")) != RVK_OK) return st;
  rvk_ball_detect_params p = detect_defaults();
  if ((st = read_params_named(params, &p, "params")) != RVK_OK) return st;
  uint32_t size = 0;
  if (count != 0 && (st = result_size(results, &size, res_name)) != RVK_OK) return st;
  if (!params_ok(p))
    return fail(RVK_ERR_BAD_PARAM,
                "params: a field is out of its range (see rvk_ball_detect_params)");
  for (int32_t k = 0; k < count; ++k)
    if (!valid(cands[k]))
      return fail(
          RVK_ERR_BAD_PARAM,
          "%s[%d] = {cx %g, cy %g, radius %g}, allowed finite, |cx|, |cy| <= %d, radius > 0",
          cand_name, k, cands[k].cx, cands[k].cy, cands[k].radius, kMaxCoord);
  const int64_t need = 2 * static_cast<int64_t>(width) * height;
  if (scratch_bytes < need)
    return fail(RVK_ERR_BUFFER_TOO_SMALL,
                "scratch_bytes = %lld, allowed >= 2 * width * height = %lld",
                static_cast<long long>(scratch_bytes), static_cast<long long>(need));
  const int64_t gray_span = plane_span(plane);
  const int64_t cand_span = static_cast<int64_t>(sizeof *cands) * count;
  const int64_t par_span = params ? static_cast<int64_t>(sizeof *params) : 0;
  const int64_t tab_span = static_cast<int64_t>(sizeof *table);
  if (array_span(scratch, need, 1) < 0)
    return fail(RVK_ERR_SIZE_OVERFLOW, "scratch: %lld bytes do not fit the address space",
                static_cast<long long>(need));
  if (overlaps(scratch, need, gray, gray_span) || overlaps(scratch, need, table, tab_span) ||
      overlaps(scratch, need, cands, cand_span) || overlaps(scratch, need, params, par_span))
    return fail(RVK_ERR_OVERLAP, "scratch (%p, %lld bytes) overlaps %s", scratch,
                static_cast<long long>(need),
                overlaps(scratch, need, gray, gray_span)    ? "gray"
                : overlaps(scratch, need, table, tab_span)  ? "table"
                : overlaps(scratch, need, cands, cand_span) ? cand_name
                                                            : "params");
  if (count == 0) return RVK_OK;
  const int64_t span = array_span(results, size, count);
  if (span < 0)
    return fail(RVK_ERR_SIZE_OVERFLOW, "%s: %d of %u bytes do not fit the address space", res_name,
                count, size);
  if (overlaps(scratch, need, results, span) || overlaps(results, span, gray, gray_span) ||
      overlaps(results, span, table, tab_span) || overlaps(results, span, cands, cand_span) ||
      overlaps(results, span, params, par_span))
    return fail(RVK_ERR_OVERLAP, "%s overlaps %s", res_name,
                overlaps(scratch, need, results, span)      ? "scratch"
                : overlaps(results, span, gray, gray_span)  ? "gray"
                : overlaps(results, span, table, tab_span)  ? "table"
                : overlaps(results, span, cands, cand_span) ? cand_name
                                                            : "params");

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
  rvk::detail_begin("rvk_ball_fit_grid_count");
  if (!candidate || !count)
    return rvk::fail(RVK_ERR_NULL_POINTER, "%s is NULL", candidate ? "count" : "candidate");
  if (!rvk::valid(*candidate)) return rvk::fail_candidate("*candidate", *candidate);
  *count = rvk::grid_count(*candidate);
  return RVK_OK;
}

RVK_API int32_t rvk_ball_fit(const uint8_t* cns, int64_t cns_stride, int32_t width, int32_t height,
                             const rvk_ball_fit_candidate* candidate, rvk_ball_fit_result* result,
                             uint16_t* grid, int64_t grid_count) {
  rvk::detail_begin("rvk_ball_fit");
  if (!cns || !candidate || !result)
    return rvk::fail(RVK_ERR_NULL_POINTER, "%s is NULL",
                     !cns         ? "cns"
                     : !candidate ? "candidate"
                                  : "result");
  return rvk::run_fit(cns, cns_stride, width, height, candidate, 1, result, grid, grid_count, true);
}

RVK_API int32_t rvk_ball_fit_batch(const uint8_t* cns, int64_t cns_stride, int32_t width,
                                   int32_t height, const rvk_ball_fit_candidate* candidates,
                                   int32_t count, rvk_ball_fit_result* results) {
  rvk::detail_begin("rvk_ball_fit_batch");
  return rvk::run_fit(cns, cns_stride, width, height, candidates, count, results, nullptr, 0,
                      false);
}

RVK_API int32_t rvk_contour_fit(const uint8_t* cns, int64_t cns_stride, int32_t width,
                                int32_t height, const int16_t* offsets, const int8_t* normals,
                                int32_t count, int32_t x0, int32_t y0, int32_t half_window,
                                rvk_ball_fit_result* result, uint16_t* grid, int64_t grid_count) {
  using namespace rvk;
  using namespace rvk::fit_math;
  detail_begin("rvk_contour_fit");
  if (!cns || !offsets || !normals || !result)
    return fail(RVK_ERR_NULL_POINTER, "%s is NULL",
                !cns       ? "cns"
                : !offsets ? "offsets"
                : !normals ? "normals"
                           : "result");
  if (count < 1 || count > kMaxPoints)
    return fail(RVK_ERR_BAD_SIZE, "count = %d, allowed 1 ... %d", count, kMaxPoints);
  PlaneRef plane;
  int32_t st = check_cns(cns, cns_stride, width, height, &plane);
  if (st != RVK_OK) return st;
  uint32_t size = 0;
  if ((st = result_size(result, &size, "result")) != RVK_OK) return st;
  FitPoint pts[kMaxPoints];
  for (int32_t k = 0; k < count; ++k) {
    const int nx = normals[2 * k], ny = normals[2 * k + 1];
    if ((nx < 0 ? -nx : nx) + (ny < 0 ? -ny : ny) > 128)
      return fail(RVK_ERR_BAD_PARAM, "normals[%d] = (%d, %d), allowed |x| + |y| <= 128", k, nx, ny);
    pts[k] = FitPoint{offsets[2 * k], offsets[2 * k + 1], static_cast<int8_t>(nx),
                      static_cast<int8_t>(ny)};
  }
  if (contour_d(pts, count) < 1)
    return fail(
        RVK_ERR_BAD_PARAM,
        "offsets, normals: the contour's response divisor is < 1 (the normals sum to nothing)");
  if (!in_range(half_window, 0, kMaxWindow) || !in_range(x0, -kMaxCoord, kMaxCoord) ||
      !in_range(y0, -kMaxCoord, kMaxCoord))
    return fail(
        RVK_ERR_BAD_PARAM,
        "x0 = %d, y0 = %d, half_window = %d, allowed x0, y0 -%d ... %d, half_window 0 ... %d", x0,
        y0, half_window, kMaxCoord, kMaxCoord, kMaxWindow);
  const int64_t n = 2 * static_cast<int64_t>(half_window) + 1;
  if (grid && grid_count < n * n)
    return fail(RVK_ERR_BUFFER_TOO_SMALL,
                "grid_count = %lld, allowed >= (2 * half_window + 1)^2 = %lld",
                static_cast<long long>(grid_count), static_cast<long long>(n * n));
  const int64_t cns_span = plane_span(plane), grid_span = grid ? 2 * n * n : 0;
  if (overlaps(result, size, cns, cns_span) ||
      overlaps(result, size, offsets, 4 * int64_t{count}) ||
      overlaps(result, size, normals, 2 * int64_t{count}) ||
      overlaps(grid, grid_span, cns, cns_span) ||
      overlaps(grid, grid_span, offsets, 4 * int64_t{count}) ||
      overlaps(grid, grid_span, normals, 2 * int64_t{count}) ||
      overlaps(grid, grid_span, result, size))
    return fail(
        RVK_ERR_OVERLAP,
        "an output (result, grid) overlaps an input (cns, offsets, normals) or the other output");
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
  return rvk::write_defaults_named("rvk_ball_fit_camera_params_default", rvk::camera_defaults(),
                                   params, "params");
}

RVK_API int32_t rvk_ball_fit_camera(const uint8_t* cns, int64_t cns_stride, int32_t width,
                                    int32_t height, const rvk_camera* camera,
                                    const rvk_ball_candidate_3d* candidate,
                                    const rvk_ball_fit_camera_params* params,
                                    rvk_ball_fit_result* result, uint16_t* grid,
                                    int64_t grid_count) {
  using namespace rvk;
  using namespace rvk::fit_math;
  detail_begin("rvk_ball_fit_camera");
  if (!cns || !camera || !candidate || !result)
    return fail(RVK_ERR_NULL_POINTER, "%s is NULL",
                !cns         ? "cns"
                : !camera    ? "camera"
                : !candidate ? "candidate"
                             : "result");
  PlaneRef plane;
  int32_t st = check_cns(cns, cns_stride, width, height, &plane);
  if (st != RVK_OK) return st;
  uint32_t csize = 0;
  std::memcpy(&csize, camera, sizeof csize);
  if (csize != sizeof(rvk_camera))
    return fail(RVK_ERR_BAD_STRUCT_SIZE,
                "camera->struct_size = %u, allowed exactly sizeof(rvk_camera) = %u", csize,
                static_cast<unsigned>(sizeof(rvk_camera)));
  rvk_ball_fit_camera_params p = camera_defaults();
  if ((st = read_params_named(params, &p, "params")) != RVK_OK) return st;
  uint32_t size = 0;
  if ((st = result_size(result, &size, "result")) != RVK_OK) return st;
  if ((st = ball_check_camera_fields(camera)) != RVK_OK)  // rvk_ball_check_camera's rule
    return fail(st,
                "camera: allowed reserved 0, finite fx, fy > 0, finite cx, cy, cam_to_upright a "
                "rotation (orthonormal, det > 0)");
  const rvk_ball_candidate_3d& c = *candidate;
  if (!(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(c.radius) &&
        c.radius > 0.0 && c.z > c.radius))
    return fail(RVK_ERR_BAD_PARAM,
                "candidate = {x %g, y %g, z %g, radius %g}, allowed finite, radius > 0, z > radius",
                c.x, c.y, c.z, c.radius);
  if (!in_range(p.half_window, 0, kMaxWindow) || p.step_min > p.step_max ||
      static_cast<int64_t>(p.step_max) - p.step_min > fit_camera::kMaxSteps - 1)
    return fail(
        RVK_ERR_BAD_PARAM,
        "params: half_window = %d, step_min = %d, step_max = %d, allowed half_window 0 ... %d, "
        "step_min <= step_max, at most %d steps",
        p.half_window, p.step_min, p.step_max, kMaxWindow, static_cast<int>(fit_camera::kMaxSteps));
  fit_camera::Setup su;
  const double P[3] = {c.x, c.y, c.z};
  if ((st = fit_camera::setup(*camera, P, c.radius, &su)) != RVK_OK)
    return fail(st, "candidate: the ball does not project to a usable image circle through camera");
  const int32_t nsteps = p.step_max - p.step_min + 1;
  static_assert(fit_camera::kMaxSteps * 64 * sizeof(FitPoint) <= 32768, "stack use");
  FitPoint contours[fit_camera::kMaxSteps][64];
  int32_t counts[fit_camera::kMaxSteps];
  for (int32_t i = 0; i < nsteps; ++i) {
    counts[i] = fit_camera::contour(*camera, su, p.step_min + i, contours[i]);
    if (counts[i] < 0)
      return fail(RVK_ERR_BAD_PARAM, "params: the contour of step %d cannot be projected",
                  p.step_min + i);
  }
  const int64_t n = 2 * static_cast<int64_t>(p.half_window) + 1;
  if (grid && grid_count < nsteps * n * n)
    return fail(RVK_ERR_BUFFER_TOO_SMALL,
                "grid_count = %lld, allowed >= steps * (2 * half_window + 1)^2 = %lld",
                static_cast<long long>(grid_count), static_cast<long long>(nsteps * n * n));
  const int64_t cns_span = plane_span(plane), grid_span = grid ? 2 * nsteps * n * n : 0;
  if (overlaps(result, size, cns, cns_span) || overlaps(result, size, camera, sizeof *camera) ||
      overlaps(result, size, candidate, sizeof *candidate) ||
      overlaps(result, size, params, params ? sizeof *params : 0) ||
      overlaps(grid, grid_span, cns, cns_span) ||
      overlaps(grid, grid_span, camera, sizeof *camera) ||
      overlaps(grid, grid_span, candidate, sizeof *candidate) ||
      overlaps(grid, grid_span, params, params ? sizeof *params : 0) ||
      overlaps(grid, grid_span, result, size))
    return fail(RVK_ERR_OVERLAP,
                "an output (result, grid) overlaps an input (cns, camera, candidate, params) or "
                "the other output");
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
  return rvk::write_defaults_named("rvk_ball_detect_params_default", rvk::detect_defaults(), params,
                                   "params");
}

RVK_API int32_t rvk_ball_detect_plan(const rvk_ball_candidate* candidate,
                                     const rvk_ball_detect_params* params,
                                     rvk_ball_fit_candidate* fit, rvk_rect* rect) {
  using namespace rvk;
  detail_begin("rvk_ball_detect_plan");
  if (!candidate) return fail(RVK_ERR_NULL_POINTER, "candidate is NULL");
  if (!fit && !rect)
    return fail(RVK_ERR_NO_OUTPUT, "every output (fit, rect) is NULL: give at least one");
  rvk_ball_detect_params p = detect_defaults();
  const int32_t st = read_params_named(params, &p, "params");
  if (st != RVK_OK) return st;
  if (!params_ok(p))
    return fail(RVK_ERR_BAD_PARAM,
                "params: a field is out of its range (see rvk_ball_detect_params)");
  if (!valid(*candidate))
    return fail(
        RVK_ERR_BAD_PARAM,
        "candidate = {cx %g, cy %g, radius %g}, allowed finite, |cx|, |cy| <= %d, radius > 0",
        candidate->cx, candidate->cy, candidate->radius, kMaxCoord);
  const rvk_ball_fit_candidate fc = fit_candidate(*candidate, p);
  if (fit) *fit = fc;
  if (rect) *rect = cns_rect(fc);
  return RVK_OK;
}

RVK_API int32_t rvk_ball_detect_scratch_bytes(int32_t width, int32_t height, int64_t* bytes) {
  rvk::detail_begin("rvk_ball_detect_scratch_bytes");
  if (!bytes) return rvk::fail(RVK_ERR_NULL_POINTER, "bytes is NULL");
  if (width <= 0 || height <= 0) return rvk::check_size_named(width, height);
  *bytes = 2 * static_cast<int64_t>(width) * height;
  return RVK_OK;
}

RVK_API int32_t rvk_ball_detect(const uint8_t* gray, int64_t stride, int32_t width, int32_t height,
                                const struct rvk_ball_table* table,
                                const rvk_ball_candidate* candidate,
                                const rvk_ball_detect_params* params, void* scratch,
                                int64_t scratch_bytes, rvk_ball_detect_result* result) {
  rvk::detail_begin("rvk_ball_detect");
  if (!gray || !table || !candidate || !scratch || !result)
    return rvk::fail(RVK_ERR_NULL_POINTER, "%s is NULL",
                     !gray        ? "gray"
                     : !table     ? "table"
                     : !candidate ? "candidate"
                     : !scratch   ? "scratch"
                                  : "result");
  return rvk::detect_common(gray, stride, width, height, table, candidate, 1, params, scratch,
                            scratch_bytes, result, true);
}

RVK_API int32_t rvk_ball_detect_batch(const uint8_t* gray, int64_t stride, int32_t width,
                                      int32_t height, const struct rvk_ball_table* table,
                                      const rvk_ball_candidate* candidates, int32_t count,
                                      const rvk_ball_detect_params* params, void* scratch,
                                      int64_t scratch_bytes, rvk_ball_detect_result* results) {
  rvk::detail_begin("rvk_ball_detect_batch");
  return rvk::detect_common(gray, stride, width, height, table, candidates, count, params, scratch,
                            scratch_bytes, results, false);
}

}  // extern "C"
