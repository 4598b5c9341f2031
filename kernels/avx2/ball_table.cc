// Ball-pattern row kernel, avx2 instantiation of kernels/ball/row_kernel.h over the ball table
// primitives of kernels/avx2/simd.h (-mavx2 -mno-fma: the 4-double vectors are single AVX
// registers; results equal the portable path bit for bit).
#include "kernels/avx2/simd.h"

#include "kernels/ball/generate.h"
#include "kernels/ball/row_kernel.h"

namespace rvk::avx2 {

void ball_pattern_row(const ball::RowContext& ctx, const double RxRy[9], uint32_t* out) {
  ball::RowKernel<Simd>::run(ctx, RxRy, out);
}

}  // namespace rvk::avx2
