// SSSE3 histogram row kernel. A histogram has no vector form worth having (scatter-increments),
// so the vector unit only feeds the scalar increments: two 16-byte loads per 32-pixel block,
// split into 64-bit words with movq, byte j of each word counted in bank j.
// Row loop and tail: count_row_in_blocks (kernels/common/histogram.h).
#include "kernels/common/histogram.h"
#include "kernels/ssse3/simd_histogram.h"

namespace rvk {
namespace ssse3 {
namespace {

inline void count_block(const uint8_t* p, uint32_t (*b)[kHistogramBankStride]) {
  const simd_histogram::V v0 = simd_histogram::load(p), v1 = simd_histogram::load(p + 16);
  count_word(simd_histogram::low_u64(v0), b);
  count_word(simd_histogram::high_u64(v0), b);
  count_word(simd_histogram::low_u64(v1), b);
  count_word(simd_histogram::high_u64(v1), b);
}

}  // namespace

void histogram_row(const uint8_t* src, int32_t width, HistogramBanks* banks) {
  // A lambda, not the function pointer, so the block step is inlined into the loop.
  count_row_in_blocks(src, width, banks->bin,
                      [](const uint8_t* p, uint32_t (*b)[kHistogramBankStride]) { count_block(p, b); });
}

}  // namespace ssse3
}  // namespace rvk
