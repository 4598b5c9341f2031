// SSSE3 histogram row kernel: two 16-byte loads per 32-pixel block, split into 64-bit words
// with movq (simd.h, histogram section).
// Row loop: kernels/common/histogram_kernel.h.
#include "kernels/ssse3/simd.h"
#include "kernels/common/histogram_kernel.h"

namespace rvk::ssse3 {

void histogram_row(const uint8_t* src, int32_t width, HistogramBanks* banks) {
  histogram_row_t<Simd>(src, width, banks);
}

}  // namespace rvk::ssse3
