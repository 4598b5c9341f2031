// AVX2 histogram row kernel. A histogram has no vector form worth having (it is a scatter of
// increments, and AVX2 has gathers but no scatter), so the vector unit only feeds the scalar
// increments: one 32-byte load per block, split into four 64-bit words, byte j of each word
// counted in bank j.
// Tail: the last width % 32 bytes are staged in a zeroed block; its padding zeros are counted
// too and then taken back from bin 0.
#include <cstring>

#include "kernels/avx2/simd_histogram.h"
#include "kernels/common/histogram.h"

namespace rvk {
namespace avx2 {
namespace {

constexpr int kBlock = 32;

inline void count_block(const uint8_t* p, uint32_t (*b)[kHistogramBankStride]) {
  uint64_t q[4];
  simd_histogram::split_u64(simd_histogram::load(p), q);
  for (uint64_t w : q) count_word(w, b);
}

}  // namespace

void histogram_row(const uint8_t* src, int32_t width, HistogramBanks* banks) {
  uint32_t(*b)[kHistogramBankStride] = banks->bin;
  int32_t x = 0;
  for (; x + kBlock <= width; x += kBlock) count_block(src + x, b);
  const int32_t rest = width - x;
  if (rest > 0) {
    alignas(32) uint8_t tail[kBlock] = {};
    std::memcpy(tail, src + x, static_cast<size_t>(rest));
    count_block(tail, b);
    b[0][0] -= static_cast<uint32_t>(kBlock - rest);  // the padding zeros
  }
}

}  // namespace avx2
}  // namespace rvk
