// AVX-512 (F/BW/VL) SPEC §7 response rows: the ball fit primitives of kernels/avx512/simd.h
// (vpmaddubsw, vpmulhw on zmm; 32 centres per vector) over the row loop written once in
// kernels/common/ball_fit_kernel.h.
#include "kernels/avx512/simd.h"

#include "kernels/common/ball_fit.h"
#include "kernels/common/ball_fit_kernel.h"

namespace rvk::avx512 {

void fit_rows(const CnsView& cns, const FitPoint* pts, int32_t K, int32_t cx, int32_t cy, int32_t n,
              int32_t m, uint32_t* R) {
  fit_kernel::fit_rows_kernel<Simd>(cns, pts, K, cx, cy, n, m, R);
}

}  // namespace rvk::avx512
