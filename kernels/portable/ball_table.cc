// Ball-pattern row kernel, portable instantiation of kernels/ball/row_kernel.h (baseline flags:
// 2-double vectors, one SSE2 register).
#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "kernels/ball/generate.h"
#include "kernels/ball/row_kernel.h"

namespace rvk::portable {
namespace {

// The ball table primitives of kernels/ball/row_kernel.h for the baseline (there is no portable
// Simd struct: the portable paths are plain C++).
struct BallSimd {
  static constexpr int kBallLanes = 2;
  typedef double BallVD __attribute__((vector_size(16)));
  typedef int64_t BallVL __attribute__((vector_size(16)));
  // Square root of 2 doubles, correctly rounded like sqrt(): one SSE2 sqrtpd on x86-64, else
  // per lane.
  static BallVD ball_sqrt(BallVD v) {
#if defined(__SSE2__)
    return reinterpret_cast<BallVD>(_mm_sqrt_pd(reinterpret_cast<__m128d>(v)));
#else
    for (int l = 0; l < kBallLanes; ++l) v[l] = std::sqrt(v[l]);
    return v;
#endif
  }
};

}  // namespace

void ball_pattern_row(const ball::RowContext& ctx, const double RxRy[9], uint32_t* out) {
  ball::RowKernel<BallSimd>::run(ctx, RxRy, out);
}

}  // namespace rvk::portable
