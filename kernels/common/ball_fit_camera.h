// SPEC §7 camera-model contour: the rim of the tangent cone of a ball at P·(1 + s/rho_img),
// projected with SPEC §5's pinhole model (formulas in rvk.h, rvk_ball_fit_camera).
#ifndef RVK_KERNELS_COMMON_BALL_FIT_CAMERA_H
#define RVK_KERNELS_COMMON_BALL_FIT_CAMERA_H

#include <cstdint>

#include "kernels/common/ball_fit.h"
#include "rvk/rvk.h"

namespace rvk {
namespace fit_camera {

constexpr double kMaxOffset = 8192;  // |offset| of a camera-model contour point, pixels
constexpr int32_t kMaxSteps = 64;    // distance steps per search

struct Setup {
  double P[3];
  double rho;
  double rho_img;  // fx rho / sqrt(|P|^2 - rho^2)
  int32_t x0, y0;  // rounded projection of P
};

// RVK_ERR_BAD_PARAM if the ball is not wholly in front of the camera (P.z <= rho) or its
// projection is beyond the coordinate limit.
int32_t setup(const rvk_camera& cam, const double P[3], double rho, Setup* out);
// The contour of distance step s into pts (>= 64 entries); K, or -1 if the step is invalid
// (ball not in front, image radius outside [2, 512] after rounding, an offset beyond kMaxOffset).
int32_t contour(const rvk_camera& cam, const Setup& su, int32_t s, FitPoint* pts);

}  // namespace fit_camera
}  // namespace rvk

#endif  // RVK_KERNELS_COMMON_BALL_FIT_CAMERA_H
