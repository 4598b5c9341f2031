// The pair-table histogram (see kernels/common/histogram.h): zero the table, count each row's
// 16-bit words, then fold the table into 256 counts (row sums + column sums). Baseline code for
// every ISA (the folding loops are left to the compiler's auto-vectoriser).
#include <cstring>

#include "kernels/common/histogram.h"

namespace rvk {
namespace {

inline uint32_t load16(const uint8_t* p) {
  uint16_t v;
  std::memcpy(&v, p, 2);  // either byte order: a cell counts both of its bytes
  return v;
}

// The width (>= 1) bytes at src: pairs into t, an odd last byte into single. Reads exactly
// those bytes.
void count_row(const uint8_t* src, int32_t width, uint32_t* t, uint32_t* single) {
  int32_t x = 0;
  for (; x + 16 <= width; x += 16) {
    ++t[load16(src + x)];
    ++t[load16(src + x + 2)];
    ++t[load16(src + x + 4)];
    ++t[load16(src + x + 6)];
    ++t[load16(src + x + 8)];
    ++t[load16(src + x + 10)];
    ++t[load16(src + x + 12)];
    ++t[load16(src + x + 14)];
  }
  for (; x + 2 <= width; x += 2) ++t[load16(src + x)];
  if (x < width) ++single[src[x]];
}

}  // namespace

void histogram_region_pairs(const uint8_t* src, int64_t stride, int32_t width, int32_t height,
                            void* scratch, uint32_t hist[256]) {
  const uintptr_t base = (reinterpret_cast<uintptr_t>(scratch) + 63) & ~uintptr_t{63};
  uint32_t* t = reinterpret_cast<uint32_t*>(base);  // [i * 256 + j]
  std::memset(t, 0, sizeof(uint32_t) * kPairCells);
  uint32_t single[256] = {};
  if (width > 0)
    for (int32_t y = 0; y < height; ++y) count_row(src + y * stride, width, t, single);
  uint32_t column[256] = {};
  for (int i = 0; i < 256; ++i) {
    const uint32_t* row = t + i * 256;
    uint32_t sum = 0;
    for (int j = 0; j < 256; ++j) {
      sum += row[j];
      column[j] += row[j];
    }
    hist[i] = single[i] + sum;
  }
  for (int v = 0; v < 256; ++v) hist[v] += column[v];
}

}  // namespace rvk
