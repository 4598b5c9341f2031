// Portable reference of the histogram row kernel: 8 bytes per step as one 64-bit word, byte j
// of the word counted in bank j, the last width % 8 bytes one at a time into bank 0.
#include <cstring>

#include "kernels/common/histogram.h"

namespace rvk {
namespace portable {

void histogram_row(const uint8_t* src, int32_t width, HistogramBanks* banks) {
  uint32_t(*b)[kHistogramBankStride] = banks->bin;
  int32_t x = 0;
  for (; x + 8 <= width; x += 8) {
    uint64_t w;
    std::memcpy(&w, src + x, 8);  // byte order does not matter: any byte may go to any bank
    count_word(w, b);
  }
  for (; x < width; ++x) ++b[0][src[x]];
}

}  // namespace portable
}  // namespace rvk
