// AVX2 histogram row kernel. A histogram has no vector form worth having (it is a scatter of
// increments, and AVX2 has gathers but no scatter), so the vector unit only feeds the scalar
// increments: one 32-byte load per block, split into four 64-bit words, byte j of each word
// counted in bank j.
// Row loop and tail: count_row_in_blocks (kernels/common/histogram.h).
#include "kernels/avx2/simd_histogram.h"
#include "kernels/common/histogram.h"

namespace rvk {
namespace avx2 {
namespace {

inline void count_block(const uint8_t* p, uint32_t (*b)[kHistogramBankStride]) {
  uint64_t q[4];
  simd_histogram::split_u64(simd_histogram::load(p), q);
  for (uint64_t w : q) count_word(w, b);
}

}  // namespace

void histogram_row(const uint8_t* src, int32_t width, HistogramBanks* banks) {
  // A lambda, not the function pointer, so the block step is inlined into the loop.
  count_row_in_blocks(src, width, banks->bin,
                      [](const uint8_t* p, uint32_t (*b)[kHistogramBankStride]) { count_block(p, b); });
}

}  // namespace avx2
}  // namespace rvk
