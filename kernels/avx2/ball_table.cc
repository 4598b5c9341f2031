// Ball-pattern row kernel, avx2 build of kernels/ball/row_kernel.inc (-mavx2 -mno-fma: the
// 4-double vectors are single AVX registers; results equal the portable path bit for bit).
#include <cmath>
#include <cstdint>

#include <immintrin.h>

#include "kernels/ball/generate.h"
#include "kernels/ball/samples.h"

namespace rvk {
namespace avx2 {

#pragma GCC diagnostic ignored "-Wpsabi"  // static inline helpers only: no ABI crossing
#define RVK_BALL_LANES 4
typedef double VD __attribute__((vector_size(32)));
typedef int64_t VL __attribute__((vector_size(32)));

// Square root of 4 doubles in one AVX register; correctly rounded like sqrt().
static inline VD vsqrt(VD v) { return reinterpret_cast<VD>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(v))); }

#include "kernels/ball/row_kernel.inc"

}  // namespace avx2
}  // namespace rvk
