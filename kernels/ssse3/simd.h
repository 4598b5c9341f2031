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
  // (end hcl)

  // ---- cns (kernels/common/cns_kernel.h) ----
  // (end cns)

  // ---- histogram (kernels/common/histogram_kernel.h) ----
  // (end histogram)

  // ---- ball table (kernels/ball/row_kernel.h) ----
  // (end ball table)

  // ---- ball fit (kernels/common/ball_fit_kernel.h) ----
  // pmaddubsw of the CNS bytes (unsigned) with the normal pair (signed) cannot saturate
  // (|(gx+128) nx + (gy+128) ny| <= 255 * 128 < 32768); minus 128 (nx + ny) gives v exactly;
  // pmulhw(v, v) = floor(v^2 / 65536) exactly (v^2 >= 0). 8 centres per vector, 16-bit sums.
  static constexpr int32_t kFitLanes = 8;
  static constexpr bool kFitMaskedAdd = false;  // no fit_add_widened: sums via a buffer
  using FitSq = __m128i;
  struct FitPt {
    __m128i nrm, corr;
  };
  // Both 16-bit patterns of a point built in a 32-bit register (a 16-bit store reloaded as 32
  // bits would stall store forwarding): the normal pair (nx, ny) as signed bytes, and
  // 128 (nx + ny) as int16, broadcast.
  static FitPt fit_point(int nx, int ny) {
    const uint32_t pair = static_cast<uint32_t>(nx & 0xFF) | (static_cast<uint32_t>(ny & 0xFF) << 8);
    const uint32_t corr = static_cast<uint32_t>(128 * (nx + ny)) & 0xFFFFu;
    return {_mm_set1_epi32(static_cast<int32_t>(pair | (pair << 16))),
            _mm_set1_epi32(static_cast<int32_t>(corr | (corr << 16)))};
  }
  static FitSq fit_sq_zero() { return _mm_setzero_si128(); }
  // floor(v^2 / 65536) of the 8 pixels (16 bytes) at p.
  static FitSq fit_squares(const uint8_t* p, const FitPt& pt) {
    const __m128i px = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
    const __m128i v = _mm_sub_epi16(_mm_maddubs_epi16(px, pt.nrm), pt.corr);
    return _mm_mulhi_epi16(v, v);
  }
  static FitSq fit_sq_add(FitSq a, FitSq b) { return _mm_add_epi16(a, b); }
  // The 8 unsigned 16-bit sums as uint32, in order.
  static void fit_store_widened(uint32_t* out, FitSq s) {
    const __m128i z = _mm_setzero_si128();
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm_unpacklo_epi16(s, z));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 4), _mm_unpackhi_epi16(s, z));
  }
  // (end ball fit)
};
}  // namespace ssse3
}  // namespace rvk

#endif  // RVK_KERNELS_SSSE3_SIMD_H
