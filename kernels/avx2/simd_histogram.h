// Tiny AVX2 primitives shared by the kernels of this folder (compiled with -mavx2 -mno-fma).
#ifndef RVK_KERNELS_AVX2_SIMD_HISTOGRAM_H
#define RVK_KERNELS_AVX2_SIMD_HISTOGRAM_H

#include <immintrin.h>

#include <cstdint>

namespace rvk {
namespace avx2 {
namespace simd_histogram {

using V = __m256i;  // integer lanes

inline V load(const uint8_t* p) { return _mm256_loadu_si256(reinterpret_cast<const V*>(p)); }

// The four 64-bit quarters of x as integers, in memory order (the compiler picks vmovq /
// vpextrq; either is off the critical path, which is the scalar increments).
inline void split_u64(V x, uint64_t q[4]) {
  const __m128i lo = _mm256_castsi256_si128(x), hi = _mm256_extracti128_si256(x, 1);
  q[0] = static_cast<uint64_t>(_mm_cvtsi128_si64(lo));
  q[1] = static_cast<uint64_t>(_mm_cvtsi128_si64(_mm_unpackhi_epi64(lo, lo)));
  q[2] = static_cast<uint64_t>(_mm_cvtsi128_si64(hi));
  q[3] = static_cast<uint64_t>(_mm_cvtsi128_si64(_mm_unpackhi_epi64(hi, hi)));
}

}  // namespace simd_histogram
}  // namespace avx2
}  // namespace rvk

#endif  // RVK_KERNELS_AVX2_SIMD_HISTOGRAM_H
