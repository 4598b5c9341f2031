// AVX-512 histogram row kernel: one 32-byte load per block (VL), split into 64-bit words
// (simd.h, histogram section).
// Row loop: kernels/common/histogram_kernel.h.
#include "kernels/avx512/simd.h"
#include "kernels/common/histogram_kernel.h"

namespace rvk::avx512 {

void histogram_row(const uint8_t* src, int32_t width, HistogramBanks* banks) {
  histogram_row_t<Simd>(src, width, banks);
}

}  // namespace rvk::avx512
