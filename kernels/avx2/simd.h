// Tiny AVX2 primitives shared by the kernels of this folder (compiled with -mavx2 -mno-fma).
// AVX2 byte shuffles, packs and unpacks work inside each 128-bit lane; kernels load their
// lanes (load_2x128) so that those per-lane operations keep bytes in memory order.
#ifndef RVK_KERNELS_AVX2_SIMD_H
#define RVK_KERNELS_AVX2_SIMD_H

#include <immintrin.h>

#include <cstdint>

namespace rvk {
namespace avx2 {
namespace simd {

using V = __m256i;  // integer lanes
using F = __m256;   // 8 x float

inline void store(uint8_t* p, V x) { _mm256_storeu_si256(reinterpret_cast<V*>(p), x); }
// 16 bytes at lo into the low 128-bit lane, 16 bytes at hi into the high one.
inline V load_2x128(const uint8_t* lo, const uint8_t* hi) {
  return _mm256_inserti128_si256(
      _mm256_castsi128_si256(_mm_loadu_si128(reinterpret_cast<const __m128i*>(lo))),
      _mm_loadu_si128(reinterpret_cast<const __m128i*>(hi)), 1);
}
// A 16-byte table (16-byte aligned) repeated in both lanes: a per-lane shuffle mask.
inline V load_table(const int8_t* p) {
  return _mm256_broadcastsi128_si256(_mm_load_si128(reinterpret_cast<const __m128i*>(p)));
}

inline V mullo32(V a, V b) { return _mm256_mullo_epi32(a, b); }

// The low / high 16-bit half of each 32-bit lane, sign-extended.
inline V lo16_to_32(V x) { return _mm256_srai_epi32(_mm256_slli_epi32(x, 16), 16); }
inline V hi16_to_32(V x) { return _mm256_srai_epi32(x, 16); }
// All ones in the 32-bit lanes that are negative.
inline V sign_mask32(V x) { return _mm256_srai_epi32(x, 31); }
inline V abs32(V x) { return _mm256_abs_epi32(x); }

// Each 32-bit element of the low / high half of each 128-bit lane twice.
inline V dup_lo32(V x) { return _mm256_unpacklo_epi32(x, x); }
inline V dup_hi32(V x) { return _mm256_unpackhi_epi32(x, x); }

// trunc(n / d) per lane with vcvttps2dq (truncation whatever the MXCSR mode). Lanes whose
// quotient is NaN, infinite or out of int32 range give INT32_MIN (the "integer indefinite").
inline V div_trunc(F n, F d) { return _mm256_cvttps_epi32(_mm256_div_ps(n, d)); }

// Int32 lanes to bytes with unsigned saturation (negative -> 0, > 255 -> 255), per 128-bit
// lane: lane j of the result is (a, b, c, d)'s lanes j packed in that order.
inline V pack_u8(V a, V b, V c, V d) {
  return _mm256_packus_epi16(_mm256_packs_epi32(a, b), _mm256_packs_epi32(c, d));
}

// Unsigned bytes a <= b (all ones / zero per byte): a saturating a - b is zero exactly then.
inline V le_u8(V a, V b) {
  return _mm256_cmpeq_epi8(_mm256_subs_epu8(a, b), _mm256_setzero_si256());
}

// mask ? a : b per byte (mask bytes all ones or zero).
inline V select(V mask, V a, V b) { return _mm256_blendv_epi8(b, a, mask); }

// Unsigned 16-bit a >= b per lane (all ones / zero): a saturating b - a is zero exactly then.
inline V ge_u16(V a, V b) {
  return _mm256_cmpeq_epi16(_mm256_subs_epu16(b, a), _mm256_setzero_si256());
}

}  // namespace simd
}  // namespace avx2
}  // namespace rvk

#endif  // RVK_KERNELS_AVX2_SIMD_H
