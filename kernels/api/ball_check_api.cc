// rvk_ball_check*: validate everything (nothing written on an error), then run the portable
// check (kernels/ball/check.cc) per candidate.
#include <cmath>
#include <cstring>
#include <type_traits>

#include "kernels/api/error_detail.h"
#include "kernels/api/validate.h"
#include "kernels/ball/check.h"
#include "kernels/ball/table.h"

namespace rvk {

// Portable only: see rvk.h.
uint32_t ball_check_isa_paths() { return RVK_ISA_PORTABLE; }

namespace {

rvk_ball_check_params ball_check_defaults() {
  rvk_ball_check_params p;
  std::memset(&p, 0, sizeof p);  // padding after struct_size too: every byte handed over is set
  p.struct_size = sizeof p;
  p.brightness_bonus = 1.5;  // SPEC §5
  p.min_contrast = 0.4;
  return p;
}

struct CheckSetup {
  double bonus;
  double min_contrast;
  uint32_t result_size;
};

// Pointers, sizes, strides and parameters shared by every entry point (order of rvk.h).
int32_t check_common(const uint8_t* gray, int64_t stride, int32_t width, int32_t height,
                     const rvk_ball_table* table, const void* candidates,
                     const rvk_ball_check_result* results, int32_t count,
                     const rvk_ball_check_params* params, const rvk_camera* camera,
                     CheckSetup* setup) {
  if (!gray || !table) return fail(RVK_ERR_NULL_POINTER, "%s is NULL", gray ? "table" : "gray");
  if (count != 0 && (!candidates || !results))
    return fail(RVK_ERR_NULL_POINTER, "%s is NULL", candidates ? "results" : "candidates");
  int32_t st = check_size_named(width, height);
  if (st != RVK_OK) return st;
  if (count < 0) return fail(RVK_ERR_BAD_SIZE, "count = %d, allowed >= 0", count);
  const PlaneRef plane{gray, stride, width, height, 1};
  if ((st = check_plane_named(plane, "gray")) != RVK_OK) return st;
  rvk_ball_check_params p = ball_check_defaults();
  if ((st = read_params_named(params, &p, "params")) != RVK_OK) return st;
  setup->result_size = 0;
  if (count != 0) {
    uint32_t size = 0;
    std::memcpy(&size, results, sizeof size);
    if (size < sizeof(uint32_t) || size > sizeof(rvk_ball_check_result) || size % 4 != 0)
      return fail(RVK_ERR_BAD_STRUCT_SIZE,
                  "%s->struct_size = %u, allowed a multiple of 4 from 4 up to %u",
                  count == 1 ? "result" : "results", size,
                  static_cast<unsigned>(sizeof(rvk_ball_check_result)));
    setup->result_size = size;
  }
  if (camera) {  // the camera's fields are checked with the other parameters (check_camera)
    uint32_t size = 0;
    std::memcpy(&size, camera, sizeof size);
    if (size != sizeof(rvk_camera))
      return fail(RVK_ERR_BAD_STRUCT_SIZE,
                  "camera->struct_size = %u, allowed exactly sizeof(rvk_camera) = %u", size,
                  static_cast<unsigned>(sizeof(rvk_camera)));
  }
  if (!(p.brightness_bonus >= 0.0 && p.brightness_bonus <= 1000.0))
    return fail(RVK_ERR_BAD_PARAM, "params->brightness_bonus = %g, allowed 0 ... 1000",
                p.brightness_bonus);
  if (!std::isfinite(p.min_contrast))
    return fail(RVK_ERR_BAD_PARAM, "params->min_contrast = %g, allowed any finite value",
                p.min_contrast);
  setup->bonus = p.brightness_bonus;
  setup->min_contrast = p.min_contrast;
  return RVK_OK;
}

int32_t check_camera(const rvk_camera* cam) {
  uint32_t size = 0;
  std::memcpy(&size, cam, sizeof size);
  if (size != sizeof(rvk_camera)) return RVK_ERR_BAD_STRUCT_SIZE;
  if (cam->reserved != 0) return RVK_ERR_BAD_PARAM;
  if (!(std::isfinite(cam->fx) && cam->fx > 0.0 && std::isfinite(cam->fy) && cam->fy > 0.0 &&
        std::isfinite(cam->cx) && std::isfinite(cam->cy)))
    return RVK_ERR_BAD_PARAM;
  const double* U = cam->cam_to_upright;
  for (int k = 0; k < 9; ++k)
    if (!std::isfinite(U[k])) return RVK_ERR_BAD_PARAM;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double dot =
          U[3 * i] * U[3 * j] + U[3 * i + 1] * U[3 * j + 1] + U[3 * i + 2] * U[3 * j + 2];
      if (!(std::fabs(dot - (i == j ? 1.0 : 0.0)) <= 1e-4)) return RVK_ERR_BAD_PARAM;
    }
  const double det = U[0] * (U[4] * U[8] - U[5] * U[7]) - U[1] * (U[3] * U[8] - U[5] * U[6]) +
                     U[2] * (U[3] * U[7] - U[4] * U[6]);
  return det > 0.0 ? RVK_OK : RVK_ERR_BAD_PARAM;
}

bool valid(const rvk_ball_candidate& c) {
  return std::isfinite(c.cx) && std::isfinite(c.cy) && std::isfinite(c.radius) && c.radius > 0.0;
}

bool valid(const rvk_ball_candidate_3d& c) {
  return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) &&
         std::isfinite(c.radius) && c.z > 0.0 && c.radius > 0.0;
}

bool overlaps_range(const void* a, int64_t an, const void* b, int64_t bn) {
  if (!a || !b || an <= 0 || bn <= 0) return false;
  const uintptr_t a0 = reinterpret_cast<uintptr_t>(a), b0 = reinterpret_cast<uintptr_t>(b);
  return a0 < b0 + static_cast<uintptr_t>(bn) && b0 < a0 + static_cast<uintptr_t>(an);
}

// Results array span, or -1 if it does not fit the address space.
int64_t results_span(const void* results, uint32_t size, int32_t count) {
  const int64_t n = static_cast<int64_t>(size) * count;  // < 2^39
  return range_fits(results, static_cast<uint64_t>(n)) ? n : -1;
}

// Copies bytes [4, size) of the full result into the caller's element.
inline void store(const rvk_ball_check_result& r, void* dst, uint32_t size) {
  std::memcpy(static_cast<uint8_t*>(dst) + 4, reinterpret_cast<const uint8_t*>(&r) + 4, size - 4);
}

template <class Cand>
int32_t run(const uint8_t* gray, int64_t stride, int32_t width, int32_t height,
            const rvk_ball_table* table, const rvk_camera* camera, const Cand* cands, int32_t count,
            const rvk_ball_check_params* params, rvk_ball_check_result* results) {
  using namespace ball;
  ScopedDefaultFloatEnv fenv;  // the checks (camera rotation test) and the check itself
  CheckSetup setup{};
  int32_t st = check_common(gray, stride, width, height, table, cands, results, count, params,
                            camera, &setup);
  if (st != RVK_OK) return st;
  if (camera && (st = check_camera(camera)) != RVK_OK)
    return fail(
        st,
        "camera: allowed reserved 0, finite fx, fy > 0, finite cx, cy, cam_to_upright a rotation "
        "(orthonormal, det > 0)");
  for (int32_t k = 0; k < count; ++k)
    if (!valid(cands[k]))
      return fail(RVK_ERR_BAD_PARAM,
                  "candidate %d: a coordinate is not finite or the radius is not > 0", k);
  if (count == 0) return RVK_OK;
  const int64_t span = results_span(results, setup.result_size, count);
  if (span < 0)
    return fail(RVK_ERR_SIZE_OVERFLOW, "results: %d of %u bytes do not fit the address space",
                count, setup.result_size);
  const PlaneRef plane{gray, stride, width, height, 1};
  const int64_t gray_span = plane_span(plane);
  if (overlaps_range(results, span, gray, gray_span) ||
      overlaps_range(results, span, cands, static_cast<int64_t>(sizeof(Cand)) * count) ||
      overlaps_range(results, span, params, params ? static_cast<int64_t>(sizeof *params) : 0) ||
      overlaps_range(results, span, camera, camera ? static_cast<int64_t>(sizeof *camera) : 0) ||
      overlaps_range(results, span, table, static_cast<int64_t>(sizeof *table)))
    return fail(RVK_ERR_OVERLAP, "%s overlaps an input (gray, candidates, params, camera or table)",
                count == 1 ? "result" : "results");

  const PatternSet& set = table->set;
  uint8_t* out = reinterpret_cast<uint8_t*>(results);
  rvk_ball_check_result r;
  if constexpr (std::is_same<Cand, rvk_ball_candidate>::value) {
    const BonusFactors f = image_bonus_factors(setup.bonus);
    for (int32_t k = 0; k < count; ++k) {
      const PlacedSamples s = place_image(cands[k], width, height);
      check_placed(gray, stride, s, f, setup.min_contrast, set, &r);
      store(r, out + static_cast<int64_t>(k) * setup.result_size, setup.result_size);
    }
  } else {
    for (int32_t k = 0; k < count; ++k) {
      BonusFactors f;
      const PlacedSamples s = place_camera(*camera, cands[k], setup.bonus, width, height, &f);
      check_placed(gray, stride, s, f, setup.min_contrast, set, &r);
      store(r, out + static_cast<int64_t>(k) * setup.result_size, setup.result_size);
    }
  }
  return RVK_OK;
}

}  // namespace

// The camera checks of rvk_ball_check_camera, for the camera-model fit (ball_fit_api.cc).
int32_t ball_check_camera_fields(const rvk_camera* camera) { return check_camera(camera); }

}  // namespace rvk

extern "C" {

RVK_API int32_t rvk_ball_check_params_default(rvk_ball_check_params* params) {
  return rvk::write_defaults_named("rvk_ball_check_params_default", rvk::ball_check_defaults(),
                                   params, "params");
}

RVK_API int32_t rvk_ball_check(const uint8_t* gray, int64_t stride, int32_t width, int32_t height,
                               const struct rvk_ball_table* table,
                               const rvk_ball_candidate* candidate,
                               const rvk_ball_check_params* params, rvk_ball_check_result* result) {
  rvk::detail_begin("rvk_ball_check");
  if (!candidate || !result)
    return rvk::fail(RVK_ERR_NULL_POINTER, "%s is NULL", candidate ? "result" : "candidate");
  return rvk::run(gray, stride, width, height, table, static_cast<const rvk_camera*>(nullptr),
                  candidate, 1, params, result);
}

RVK_API int32_t rvk_ball_check_batch(const uint8_t* gray, int64_t stride, int32_t width,
                                     int32_t height, const struct rvk_ball_table* table,
                                     const rvk_ball_candidate* candidates, int32_t count,
                                     const rvk_ball_check_params* params,
                                     rvk_ball_check_result* results) {
  rvk::detail_begin("rvk_ball_check_batch");
  return rvk::run(gray, stride, width, height, table, static_cast<const rvk_camera*>(nullptr),
                  candidates, count, params, results);
}

RVK_API int32_t rvk_ball_check_camera(const uint8_t* gray, int64_t stride, int32_t width,
                                      int32_t height, const struct rvk_ball_table* table,
                                      const rvk_camera* camera,
                                      const rvk_ball_candidate_3d* candidate,
                                      const rvk_ball_check_params* params,
                                      rvk_ball_check_result* result) {
  rvk::detail_begin("rvk_ball_check_camera");
  if (!camera || !candidate || !result)
    return rvk::fail(RVK_ERR_NULL_POINTER, "%s is NULL",
                     !camera      ? "camera"
                     : !candidate ? "candidate"
                                  : "result");
  return rvk::run(gray, stride, width, height, table, camera, candidate, 1, params, result);
}

RVK_API int32_t rvk_ball_check_camera_batch(const uint8_t* gray, int64_t stride, int32_t width,
                                            int32_t height, const struct rvk_ball_table* table,
                                            const rvk_camera* camera,
                                            const rvk_ball_candidate_3d* candidates, int32_t count,
                                            const rvk_ball_check_params* params,
                                            rvk_ball_check_result* results) {
  rvk::detail_begin("rvk_ball_check_camera_batch");
  if (!camera) return rvk::fail(RVK_ERR_NULL_POINTER, "camera is NULL");
  return rvk::run(gray, stride, width, height, table, camera, candidates, count, params, results);
}

}  // extern "C"
