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
  // 4 doubles / int64s as GCC vector types (one AVX register each; -mno-fma: no contraction).
  static constexpr int kBallLanes = 4;
  typedef double BallVD __attribute__((vector_size(32)));
  typedef int64_t BallVL __attribute__((vector_size(32)));
  // Square root of 4 doubles (vsqrtpd), correctly rounded like sqrt().
  static BallVD ball_sqrt(BallVD v) {
    return reinterpret_cast<BallVD>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(v)));
  }
  // (end ball table)

  // ---- ball fit (kernels/common/ball_fit_kernel.h) ----
  // The SSSE3 scheme on 32 bytes (vpmaddubsw of the CNS bytes with the normal pair, minus
  // 128 (nx + ny), vpmulhw(v, v) = floor(v^2 / 65536) exactly). 16 centres per vector, 16-bit
  // sums, widened in order with vpmovzxwd of each half.
  static constexpr int32_t kFitLanes = 16;
  static constexpr bool kFitMaskedAdd = false;  // no fit_add_widened: sums via a buffer
  using FitSq = __m256i;
  struct FitPt {
    __m256i nrm, corr;
  };
  // Both 16-bit patterns of a point built in a 32-bit register (a 16-bit store reloaded as 32
  // bits would stall store forwarding): the normal pair (nx, ny) as signed bytes, and
  // 128 (nx + ny) as int16, broadcast.
  static FitPt fit_point(int nx, int ny) {
    const uint32_t pair = static_cast<uint32_t>(nx & 0xFF) | (static_cast<uint32_t>(ny & 0xFF) << 8);
    const uint32_t corr = static_cast<uint32_t>(128 * (nx + ny)) & 0xFFFFu;
    return {_mm256_set1_epi32(static_cast<int32_t>(pair | (pair << 16))),
            _mm256_set1_epi32(static_cast<int32_t>(corr | (corr << 16)))};
  }
  static FitSq fit_sq_zero() { return _mm256_setzero_si256(); }
  // floor(v^2 / 65536) of the 16 pixels (32 bytes) at p.
  static FitSq fit_squares(const uint8_t* p, const FitPt& pt) {
    const __m256i px = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
    const __m256i v = _mm256_sub_epi16(_mm256_maddubs_epi16(px, pt.nrm), pt.corr);
    return _mm256_mulhi_epi16(v, v);
  }
  static FitSq fit_sq_add(FitSq a, FitSq b) { return _mm256_add_epi16(a, b); }
  // The 16 unsigned 16-bit sums as uint32, in order.
  static void fit_store_widened(uint32_t* out, FitSq s) {
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm256_cvtepu16_epi32(_mm256_castsi256_si128(s)));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + 8),
                        _mm256_cvtepu16_epi32(_mm256_extracti128_si256(s, 1)));
  }
  // (end ball fit)
};
}  // namespace avx2
}  // namespace rvk

#endif  // RVK_KERNELS_AVX2_SIMD_H
