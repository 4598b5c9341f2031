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

// Unsigned bytes a <= b (all ones / zero per byte): SSE has only signed byte compares, but a
// saturating a - b is zero exactly when a <= b.
inline V le_u8(V a, V b) { return _mm_cmpeq_epi8(_mm_subs_epu8(a, b), _mm_setzero_si128()); }

// mask ? a : b per bit (no pblendvb before SSE4.1).
inline V select(V mask, V a, V b) {
  return _mm_or_si128(_mm_and_si128(mask, a), _mm_andnot_si128(mask, b));
}

// 1/d with one Newton step from rcpps: r1 = r0 (2 - d r0). rcpps has relative error at most
// 1.5 * 2^-12 (Intel and AMD manuals); r1's relative error is at most e0^2 plus three float
// roundings, below 5.3 * 2^-24. d = 0 gives NaN (0 * inf).
inline F rcp_nr(F d) {
  const F r0 = _mm_rcp_ps(d);
  return _mm_mul_ps(r0, _mm_sub_ps(_mm_set1_ps(2.0f), _mm_mul_ps(d, r0)));
}

}  // namespace simd

// The primitive layer of this ISA: every kernel's block math and row loop is written once in
// kernels/common/ as templates over a primitive struct (template <class S>), and each ISA file
// instantiates it with its own Simd. All x86 Simd structs have the same members with the same
// semantics (16-byte vectors); what only one ISA can do is a documented primitive whose operation
// order the exactness proofs rely on. Members are static and inline; the struct's name is
// per ISA namespace, so no inline symbol is shared between objects compiled with different
// flags.
struct Simd {
  // ---- core: loads, stores, lane arithmetic shared by several kernels ----
  // (end core)

  // ---- split (kernels/common/split_kernel.h) ----
  // (end split)

  // ---- hcl (kernels/common/hcl_kernel.h) ----
  // Used by kernels/common/hcl_kernel.h. 16-bit lanes unless the name says otherwise; only
  // SSE2/SSSE3 instructions (no pblendvb, pmulld, packusdw, roundps): selects are and/andnot/or.
  using V = __m128i;      // integer lanes
  using M16 = __m128i;    // a 16-bit-lane mask (all ones / zero per lane)
  using Count = __m128i;  // a shift count (low 64 bits)
  static constexpr int kBytes = 16;
  static inline V zero() { return _mm_setzero_si128(); }
  static inline V set1_8(uint8_t x) { return _mm_set1_epi8(static_cast<char>(x)); }
  static inline V set1_16(int16_t x) { return _mm_set1_epi16(x); }
  static inline V set1_32(int32_t x) { return _mm_set1_epi32(x); }
  static inline V loadu(const void* p) { return _mm_loadu_si128(static_cast<const V*>(p)); }
  static inline void storeu(void* p, V x) { _mm_storeu_si128(static_cast<V*>(p), x); }
  static inline V and_(V a, V b) { return _mm_and_si128(a, b); }
  static inline V or_(V a, V b) { return _mm_or_si128(a, b); }
  static inline V add16(V a, V b) { return _mm_add_epi16(a, b); }
  static inline V sub16(V a, V b) { return _mm_sub_epi16(a, b); }
  static inline V sub8(V a, V b) { return _mm_sub_epi8(a, b); }
  static inline V subs_u8(V a, V b) { return _mm_subs_epu8(a, b); }  // unsigned saturating
  static inline V max16(V a, V b) { return _mm_max_epi16(a, b); }  // signed
  static inline V min16(V a, V b) { return _mm_min_epi16(a, b); }  // signed
  static inline V avg_u16(V a, V b) { return _mm_avg_epu16(a, b); }  // (a + b + 1) >> 1
  static inline V mullo16(V a, V b) { return _mm_mullo_epi16(a, b); }
  static inline V madd16(V a, V b) { return _mm_madd_epi16(a, b); }  // pmaddwd
  static inline V unpacklo16(V a, V b) { return _mm_unpacklo_epi16(a, b); }  // in-lane
  static inline V unpackhi16(V a, V b) { return _mm_unpackhi_epi16(a, b); }  // in-lane
  static inline V zext_lo16(V x) { return _mm_unpacklo_epi16(x, _mm_setzero_si128()); }
  static inline V zext_hi16(V x) { return _mm_unpackhi_epi16(x, _mm_setzero_si128()); }
  static inline V packs32(V a, V b) { return _mm_packs_epi32(a, b); }  // undoes zext_lo/hi16
  static inline V packus16(V a, V b) { return _mm_packus_epi16(a, b); }  // in-lane
  static inline V shuffle8(V x, V s) { return _mm_shuffle_epi8(x, s); }  // pshufb, in-lane
  static inline Count count(int32_t n) { return _mm_cvtsi32_si128(n); }
  static inline V srl16(V x, Count n) { return _mm_srl_epi16(x, n); }
  static inline V sll16(V x, Count n) { return _mm_sll_epi16(x, n); }
  static inline V srl32(V x, Count n) { return _mm_srl_epi32(x, n); }
  static inline M16 eq16(V a, V b) { return _mm_cmpeq_epi16(a, b); }
  static inline M16 lt0_16(V x) { return _mm_cmpgt_epi16(_mm_setzero_si128(), x); }
  static inline M16 andnot_m16(M16 a, M16 b) { return _mm_andnot_si128(a, b); }  // ~a & b
  static inline V select16(M16 m, V yes, V no) {
    return _mm_or_si128(_mm_and_si128(m, yes), _mm_andnot_si128(m, no));
  }
  static inline V add16_where(M16 m, V a, V b) { return _mm_add_epi16(a, _mm_and_si128(m, b)); }
  // Per byte: miss == 0 ? yes : no.
  static inline V select8_where_zero(V miss, V yes, V no) {
    const V m = _mm_cmpeq_epi8(miss, _mm_setzero_si128());
    return _mm_or_si128(_mm_and_si128(m, yes), _mm_andnot_si128(m, no));
  }
  // round(sqrt(a)) for 32-bit a in [0, 65025]: the float root is correctly rounded and a root
  // of an integer is >= 1/2048 away from a half-integer, far more than float's error below 256.
  static inline V round_sqrt32(V a) {
    const __m128 s = _mm_sqrt_ps(_mm_cvtepi32_ps(a));
    return _mm_cvttps_epi32(_mm_add_ps(s, _mm_set1_ps(0.5f)));
  }
  // floor(n / m) for 32-bit 0 <= n < 2^19, 1 <= m <= 1530: the float quotient is correctly
  // rounded (error < 2^-15, the quotient is at most 256) and a non-integer quotient is >= 1/m
  // below the next integer, so truncation is exact.
  static inline V floor_div32(V n, V m) {
    return _mm_cvttps_epi32(_mm_div_ps(_mm_cvtepi32_ps(n), _mm_cvtepi32_ps(m)));
  }
  // packus16(h0, h1) of the build's two halves is already in cell order.
  static inline V cell_order(V x) { return x; }
  // A 16-byte pattern into every 128-bit lane.
  static inline V broadcast_lane(const uint8_t* p) { return loadu(p); }
  // Apply stores its indices and reads the cells with scalar loads (no gathers: SSSE3 has
  // none).
  static constexpr bool kGatherCells = false;
  // The 8 indices of hcl_indices (i0: pixels 0-3, i1: 4-7) to idx in pixel order.
  static inline void store_indices(uint32_t* idx, V i0, V i1) {
    storeu(idx, i0);
    storeu(idx + 4, i1);
  }
  // (end hcl)

  // ---- cns (kernels/common/cns_kernel.h) ----
  // (end cns)

  // ---- histogram (kernels/common/histogram_kernel.h) ----
  // Used by kernels/common/histogram_kernel.h.
  // The 32 bytes at p as four 64-bit words in memory order: two 16-byte loads, movq of each
  // half (pextrq would need SSE4.1).
  static inline void words32(const uint8_t* p, uint64_t q[4]) {
    const __m128i v0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
    const __m128i v1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 16));
    q[0] = static_cast<uint64_t>(_mm_cvtsi128_si64(v0));
    q[1] = static_cast<uint64_t>(_mm_cvtsi128_si64(_mm_unpackhi_epi64(v0, v0)));
    q[2] = static_cast<uint64_t>(_mm_cvtsi128_si64(v1));
    q[3] = static_cast<uint64_t>(_mm_cvtsi128_si64(_mm_unpackhi_epi64(v1, v1)));
  }
  // (end histogram)

  // ---- ball table (kernels/ball/row_kernel.h) ----
  // (end ball table)

  // ---- ball fit (kernels/common/ball_fit_kernel.h) ----
  // (end ball fit)
};
}  // namespace ssse3
}  // namespace rvk

#endif  // RVK_KERNELS_SSSE3_SIMD_H
