// An independent restatement of SPEC §1 for tests: long-double formulas written from the SPEC's
// words, not from the library's integer shortcuts (isqrt, floor((Q + Y) / 2Y)).
#ifndef RVK_TESTS_SUPPORT_SPLIT_REFERENCE_H
#define RVK_TESTS_SUPPORT_SPLIT_REFERENCE_H

#include <cstdint>
#include <vector>

#include "rvk/rvk.h"

namespace rvk_test {

// min(255, round(256 * sqrt(2r) / Y)), 0 for Y = 0, in long double.
uint8_t ref_saturation(int y, int U, int V);
// The SPEC's exact form: the largest s in [0, 255] with s = 0 or ((2s-1)Y)^2 <= 524288 r.
uint8_t ref_saturation_exact(int y, int U, int V);
// round(atan2(v, u) * 128 / pi) mod 256, 0 for u = v = 0, in long double.
uint8_t ref_hue(int U, int V);
// Distance of atan2(v, u) * 128 / pi from the nearest half-integer (for the SPEC's margin claim).
long double ref_hue_margin(int U, int V);
uint8_t ref_class(int y, uint8_t sat, uint8_t hue, const rvk_split_params& p);

struct RefPlanes {
  std::vector<uint8_t> gray, cls, sat, hue;  // width * height each, no padding
};
// The four planes of a packed 4:2:2 frame (stride = 2 * width), by the restatement above.
RefPlanes ref_split(const uint8_t* src, int32_t width, int32_t height, int32_t format,
                    const rvk_split_params& p);

}  // namespace rvk_test

#endif
