// Tiny SSSE3 primitives shared by the kernels of this folder (compiled with -mssse3 only).
// SSSE3 is the NAO's Atom: no SSE4.1 here (no pmulld, pblendvb, pminsd, ptest, roundps), so
// the helpers below build those operations from SSE2/SSSE3 instructions.
#ifndef RVK_KERNELS_SSSE3_SIMD_H
#define RVK_KERNELS_SSSE3_SIMD_H

#include <tmmintrin.h>

#include <cstdint>

namespace rvk {
namespace ssse3 {
namespace simd {

using V = __m128i;  // integer lanes
using F = __m128;   // 4 x float

inline V load(const uint8_t* p) { return _mm_loadu_si128(reinterpret_cast<const V*>(p)); }
inline void store(uint8_t* p, V x) { _mm_storeu_si128(reinterpret_cast<V*>(p), x); }
// A 16-byte table that the caller keeps 16-byte aligned (shuffle masks).
inline V load_table(const int8_t* p) { return _mm_load_si128(reinterpret_cast<const V*>(p)); }

// Low 32 bits of a * b per 32-bit lane (pmulld): two pmuludq on the even and the odd lanes,
// then the low halves of the four 64-bit products gathered back in order.
inline V mullo32(V a, V b) {
  const V even = _mm_mul_epu32(a, b);
  const V odd = _mm_mul_epu32(_mm_srli_epi64(a, 32), _mm_srli_epi64(b, 32));
  return _mm_unpacklo_epi32(_mm_shuffle_epi32(even, _MM_SHUFFLE(0, 0, 2, 0)),
                            _mm_shuffle_epi32(odd, _MM_SHUFFLE(0, 0, 2, 0)));
}

// The low / high 16-bit half of each 32-bit lane, sign-extended.
inline V lo16_to_32(V x) { return _mm_srai_epi32(_mm_slli_epi32(x, 16), 16); }
inline V hi16_to_32(V x) { return _mm_srai_epi32(x, 16); }
// All ones in the 32-bit lanes that are negative.
inline V sign_mask32(V x) { return _mm_srai_epi32(x, 31); }
inline V abs32(V x) { return _mm_abs_epi32(x); }

// Each 32-bit lane of the low / high half twice: (a0 a0 a1 a1) / (a2 a2 a3 a3).
inline V dup_lo32(V x) { return _mm_unpacklo_epi32(x, x); }
inline V dup_hi32(V x) { return _mm_unpackhi_epi32(x, x); }

// trunc(n / d) per lane with cvttps2dq (truncation whatever the MXCSR mode). Lanes whose
// quotient is NaN, infinite or out of int32 range give INT32_MIN (the "integer indefinite").
inline V div_trunc(F n, F d) { return _mm_cvttps_epi32(_mm_div_ps(n, d)); }

// Sixteen int32 lanes (in order a, b, c, d) to sixteen bytes with unsigned saturation
// (negative -> 0, > 255 -> 255), via signed-saturating 16-bit packing.
inline V pack_u8(V a, V b, V c, V d) {
  return _mm_packus_epi16(_mm_packs_epi32(a, b), _mm_packs_epi32(c, d));
}

// Unsigned bytes a <= b (all ones / zero per byte): SSE has only signed byte compares, but a
// saturating a - b is zero exactly when a <= b.
inline V le_u8(V a, V b) { return _mm_cmpeq_epi8(_mm_subs_epu8(a, b), _mm_setzero_si128()); }

// mask ? a : b per bit (no pblendvb before SSE4.1).
inline V select(V mask, V a, V b) {
  return _mm_or_si128(_mm_and_si128(mask, a), _mm_andnot_si128(mask, b));
}

// mask ? a : b per bit, for float lanes.
inline F select_ps(F mask, F a, F b) {
  return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b));
}

// 1/d with one Newton step from rcpps: r1 = r0 (2 - d r0). rcpps has relative error at most
// 1.5 * 2^-12 (Intel and AMD manuals); r1's relative error is at most e0^2 plus three float
// roundings, below 5.3 * 2^-24. d = 0 gives NaN (0 * inf).
inline F rcp_nr(F d) {
  const F r0 = _mm_rcp_ps(d);
  return _mm_mul_ps(r0, _mm_sub_ps(_mm_set1_ps(2.0f), _mm_mul_ps(d, r0)));
}

// Unsigned 16-bit a >= b per lane (all ones / zero): a saturating b - a is zero exactly then.
inline V ge_u16(V a, V b) { return _mm_cmpeq_epi16(_mm_subs_epu16(b, a), _mm_setzero_si128()); }

}  // namespace simd
}  // namespace ssse3
}  // namespace rvk

#endif  // RVK_KERNELS_SSSE3_SIMD_H
