// AVX2 histogram row kernel: one 32-byte load per block, split into four 64-bit words
// (simd.h, histogram section). AVX2 has gathers but no scatter: no vector form of the increments.
// Row loop: kernels/common/histogram_kernel.h.
#include "kernels/avx2/simd.h"
#include "kernels/common/histogram_kernel.h"

namespace rvk::avx2 {

void histogram_row(const uint8_t* src, int32_t width, HistogramBanks* banks) {
  histogram_row_t<Simd>(src, width, banks);
}

}  // namespace rvk::avx2
