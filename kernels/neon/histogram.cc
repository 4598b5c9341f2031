// NEON histogram row kernel, the template of kernels/common/histogram_kernel.h over a NEON
// block split. A histogram is a scatter of increments and NEON has neither gather nor scatter
// (and its table look-ups reach 64 bytes), so the vector unit only feeds the scalar increments,
// as in the x86 paths: two 16-byte loads per 32-pixel block, split into 64-bit words (UMOV from
// lane 0 / 1). Not timed (no Arm hardware here); only the sum over banks is defined.
#include <arm_neon.h>

#include "kernels/common/histogram_kernel.h"

namespace rvk {
namespace neon {
namespace {

// The histogram primitives of this ISA (kernels/neon has no Simd struct yet).
struct HistogramSimd {
  // The 32 bytes at p as four 64-bit words in memory order.
  static inline void words32(const uint8_t* p, uint64_t q[4]) {
    const uint64x2_t v0 = vreinterpretq_u64_u8(vld1q_u8(p));
    const uint64x2_t v1 = vreinterpretq_u64_u8(vld1q_u8(p + 16));
    q[0] = vgetq_lane_u64(v0, 0);
    q[1] = vgetq_lane_u64(v0, 1);
    q[2] = vgetq_lane_u64(v1, 0);
    q[3] = vgetq_lane_u64(v1, 1);
  }
};

}  // namespace

void histogram_row(const uint8_t* src, int32_t width, HistogramBanks* banks) {
  histogram_row_t<HistogramSimd>(src, width, banks);
}

}  // namespace neon
}  // namespace rvk
