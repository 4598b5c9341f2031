// The SIMD histogram row kernel (SPEC §4), written once as a template over an ISA's primitive
// struct S (the "histogram" section of kernels/<isa>/simd.h; NEON's in kernels/neon/histogram.cc).
// A histogram is a scatter of increments, so the vector unit only feeds the scalar increments:
// S::words32(p, q) splits one 32-byte block into four 64-bit words in memory order, and byte j
// of each word is counted in bank j (count_word). Row loop and tail: count_row_in_blocks
// (kernels/common/histogram.h). Each ISA's histogram.cc instantiates it:
//   void histogram_row(...) { histogram_row_t<Simd>(...); }
#ifndef RVK_KERNELS_COMMON_HISTOGRAM_KERNEL_H
#define RVK_KERNELS_COMMON_HISTOGRAM_KERNEL_H

#include <cstdint>

#include "kernels/common/histogram.h"

namespace rvk {
namespace {

template <class S>
void histogram_row_t(const uint8_t* src, int32_t width, HistogramBanks* banks) {
  static_assert(kHistogramBlock == 32, "S::words32 splits 32-byte blocks");
  // A lambda, not a function pointer, so the block step is inlined into the loop.
  count_row_in_blocks(src, width, banks->bin,
                      [](const uint8_t* p, uint32_t(*b)[kHistogramBankStride]) {
                        uint64_t q[4];
                        S::words32(p, q);
                        count_word(q[0], b);
                        count_word(q[1], b);
                        count_word(q[2], b);
                        count_word(q[3], b);
                      });
}

}  // namespace
}  // namespace rvk

#endif  // RVK_KERNELS_COMMON_HISTOGRAM_KERNEL_H
