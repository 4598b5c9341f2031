// Ball-pattern row kernel, avx512 instantiation of kernels/ball/row_kernel.h over the ball table
// primitives of kernels/avx512/simd.h (AVX-512 F/BW/VL, -mno-fma: 4-double vectors in single ymm
// registers with opmask compares; results equal the portable path bit for bit).
#include "kernels/avx512/simd.h"

#include "kernels/ball/generate.h"
#include "kernels/ball/row_kernel.h"

namespace rvk::avx512 {

void ball_pattern_row(const ball::RowContext& ctx, const double RxRy[9], uint32_t* out) {
  ball::RowKernel<Simd>::run(ctx, RxRy, out);
}

}  // namespace rvk::avx512
