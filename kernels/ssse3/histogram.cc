// SSSE3 histogram row kernel. A histogram has no vector form worth having (scatter-increments),
// so the vector unit only feeds the scalar increments: two 16-byte loads per 32-pixel block,
// split into 64-bit words with movq, byte j of each word counted in bank j.
// Tail: the last width % 32 bytes are staged in a zeroed block; its padding zeros are counted
// too and then taken back from bin 0.
#include <cstring>

#include "kernels/common/histogram.h"
#include "kernels/ssse3/simd_histogram.h"

namespace rvk {
namespace ssse3 {
namespace {

constexpr int kBlock = 32;

inline void count_block(const uint8_t* p, uint32_t (*b)[kHistogramBankStride]) {
  const simd_histogram::V v0 = simd_histogram::load(p), v1 = simd_histogram::load(p + 16);
  count_word(simd_histogram::low_u64(v0), b);
  count_word(simd_histogram::high_u64(v0), b);
  count_word(simd_histogram::low_u64(v1), b);
  count_word(simd_histogram::high_u64(v1), b);
}

}  // namespace

void histogram_row(const uint8_t* src, int32_t width, HistogramBanks* banks) {
  uint32_t(*b)[kHistogramBankStride] = banks->bin;
  int32_t x = 0;
  for (; x + kBlock <= width; x += kBlock) count_block(src + x, b);
  const int32_t rest = width - x;
  if (rest > 0) {
    alignas(16) uint8_t tail[kBlock] = {};
    std::memcpy(tail, src + x, static_cast<size_t>(rest));
    count_block(tail, b);
    b[0][0] -= static_cast<uint32_t>(kBlock - rest);  // the padding zeros
  }
}

}  // namespace ssse3
}  // namespace rvk
