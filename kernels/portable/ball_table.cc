// Ball-pattern row kernel, portable build of kernels/ball/row_kernel.inc (baseline flags:
// 2-double vectors, one SSE2 register).
#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "kernels/ball/generate.h"
#include "kernels/ball/samples.h"

namespace rvk {
namespace portable {

#pragma GCC diagnostic ignored "-Wpsabi"  // static inline helpers only: no ABI crossing
#define RVK_BALL_LANES 2
typedef double VD __attribute__((vector_size(16)));
typedef int64_t VL __attribute__((vector_size(16)));

// Square root of 2 doubles, correctly rounded like sqrt(): one SSE2 sqrtpd on x86-64, else
// per lane.
static inline VD vsqrt(VD v) {
#if defined(__SSE2__)
  return reinterpret_cast<VD>(_mm_sqrt_pd(reinterpret_cast<__m128d>(v)));
#else
  for (int l = 0; l < RVK_BALL_LANES; ++l) v[l] = std::sqrt(v[l]);
  return v;
#endif
}

#include "kernels/ball/row_kernel.inc"

}  // namespace portable
}  // namespace rvk
