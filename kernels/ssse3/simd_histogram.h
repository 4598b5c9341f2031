// Tiny SSSE3 primitives shared by the kernels of this folder (compiled with -mssse3 only: no
// SSE4.1, the NAO V5 Atom lacks it).
#ifndef RVK_KERNELS_SSSE3_SIMD_HISTOGRAM_H
#define RVK_KERNELS_SSSE3_SIMD_HISTOGRAM_H

#include <tmmintrin.h>

#include <cstdint>

namespace rvk {
namespace ssse3 {
namespace simd_histogram {

using V = __m128i;  // integer lanes

inline V load(const uint8_t* p) { return _mm_loadu_si128(reinterpret_cast<const V*>(p)); }

// Bytes 0-7 / 8-15 of x as one 64-bit integer (movq; pextrq would need SSE4.1).
inline uint64_t low_u64(V x) { return static_cast<uint64_t>(_mm_cvtsi128_si64(x)); }
inline uint64_t high_u64(V x) { return low_u64(_mm_unpackhi_epi64(x, x)); }

}  // namespace simd_histogram
}  // namespace ssse3
}  // namespace rvk

#endif  // RVK_KERNELS_SSSE3_SIMD_HISTOGRAM_H
