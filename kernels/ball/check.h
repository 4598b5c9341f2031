// The ball check (SPEC §5 steps 1-5): sample placement for the image and camera models, and
// the brightness / Otsu / contrast / pattern steps. Portable only (20 samples per candidate:
// nothing for SIMD lanes to win). The ABI layer (kernels/api/ball_check_api.cc) validates
// every argument before calling these; the formulas are documented in rvk.h.
#ifndef RVK_KERNELS_BALL_CHECK_H
#define RVK_KERNELS_BALL_CHECK_H

#include <cstdint>

#include "kernels/ball/samples.h"
#include "kernels/ball/table.h"
#include "rvk/rvk.h"

namespace rvk {
namespace ball {

// The samples of one candidate after step 1.
struct PlacedSamples {
  int32_t px[kSampleCount];  // saturated to int32; INT32_MIN behind the camera
  int32_t py[kSampleCount];
  bool inside;  // every sample inside the image
};

// Step-2 factors f_i = 1 + (1 - h_i) * bonus, so that b_i = min(255, floor(I_i * f_i)).
struct BonusFactors {
  double f[kSampleCount];
};

// Image model: the factors do not depend on the candidate (h_i = -y_i).
BonusFactors image_bonus_factors(double bonus);
PlacedSamples place_image(const rvk_ball_candidate& c, int32_t width, int32_t height);

// Camera model: places the samples and computes the candidate's factors.
PlacedSamples place_camera(const rvk_camera& cam, const rvk_ball_candidate_3d& c, double bonus,
                           int32_t width, int32_t height, BonusFactors* factors);

// Steps 2-5 on placed samples; fills every field of *out except struct_size.
void check_placed(const uint8_t* gray, int64_t stride, const PlacedSamples& s,
                  const BonusFactors& f, double min_contrast, const PatternSet& table,
                  rvk_ball_check_result* out);

}  // namespace ball
}  // namespace rvk

#endif  // RVK_KERNELS_BALL_CHECK_H
