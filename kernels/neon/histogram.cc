// NEON histogram row kernel. A histogram is a scatter of increments and NEON has neither
// gather nor scatter (and its table look-ups reach 64 bytes), so there is no vector form worth
// having: the vector unit only feeds the scalar increments, as in the x86 paths. Two 16-byte
// loads per 32-pixel block, split into 64-bit words (UMOV from lane 0 / 1), byte j of each word
// counted in bank j. Not timed (no Arm hardware here); only the sum over banks is defined.
// Row loop and tail: count_row_in_blocks (kernels/common/histogram.h).
#include <arm_neon.h>

#include "kernels/common/histogram.h"

namespace rvk {
namespace neon {
namespace {

inline void count_block(const uint8_t* p, uint32_t (*b)[kHistogramBankStride]) {
  const uint64x2_t v0 = vreinterpretq_u64_u8(vld1q_u8(p)), v1 = vreinterpretq_u64_u8(vld1q_u8(p + 16));
  count_word(vgetq_lane_u64(v0, 0), b);
  count_word(vgetq_lane_u64(v0, 1), b);
  count_word(vgetq_lane_u64(v1, 0), b);
  count_word(vgetq_lane_u64(v1, 1), b);
}

}  // namespace

void histogram_row(const uint8_t* src, int32_t width, HistogramBanks* banks) {
  // A lambda, not the function pointer, so the block step is inlined into the loop.
  count_row_in_blocks(src, width, banks->bin,
                      [](const uint8_t* p, uint32_t (*b)[kHistogramBankStride]) { count_block(p, b); });
}

}  // namespace neon
}  // namespace rvk
