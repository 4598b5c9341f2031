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
// A 32-byte table that the caller keeps 32-byte aligned (per-lane shuffle masks, both lanes
// stored).
inline V load_table(const int8_t* p) { return _mm256_load_si256(reinterpret_cast<const V*>(p)); }

// Unsigned bytes a <= b (all ones / zero per byte): a saturating a - b is zero exactly then.
inline V le_u8(V a, V b) {
  return _mm256_cmpeq_epi8(_mm256_subs_epu8(a, b), _mm256_setzero_si256());
}

// mask ? a : b per byte (mask bytes all ones or zero).
inline V select(V mask, V a, V b) { return _mm256_blendv_epi8(b, a, mask); }

// 1/d with one Newton step from vrcpps: r1 = r0 (2 - d r0), as in kernels/ssse3/simd.h
// (vrcpps has the same relative error bound as rcpps, 1.5 * 2^-12): relative error below
// 5.3 * 2^-24. d = 0 gives NaN (0 * inf).
inline F rcp_nr(F d) {
  const F r0 = _mm256_rcp_ps(d);
  return _mm256_mul_ps(r0, _mm256_sub_ps(_mm256_set1_ps(2.0f), _mm256_mul_ps(d, r0)));
}

}  // namespace simd

// The primitive layer of this ISA: every kernel's block math and row loop is written once in
// kernels/common/ as templates over a primitive struct (template <class S>), and each ISA file
// instantiates it with its own Simd. All x86 Simd structs have the same members with the same
// semantics (32-byte vectors); what only one ISA can do is a documented primitive whose operation
// order the exactness proofs rely on. Members are static and inline; the struct's name is
// per ISA namespace, so no inline symbol is shared between objects compiled with different
// flags.
struct Simd {
  // ---- core: loads, stores, lane arithmetic shared by several kernels ----
  // (end core)

  // ---- split (kernels/common/split_kernel.h) ----
  // (end split)

  // ---- hcl (kernels/common/hcl_kernel.h) ----
  // (end hcl)

  // ---- cns (kernels/common/cns_kernel.h) ----
  // (end cns)

  // ---- histogram (kernels/common/histogram_kernel.h) ----
  // (end histogram)

  // ---- ball table (kernels/ball/row_kernel.h) ----
  // (end ball table)

  // ---- ball fit (kernels/common/ball_fit_kernel.h) ----
  // (end ball fit)
};
}  // namespace avx2
}  // namespace rvk

#endif  // RVK_KERNELS_AVX2_SIMD_H
