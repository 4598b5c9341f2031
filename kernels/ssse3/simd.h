// Tiny SSSE3 primitives shared by the kernels of this folder (compiled with -mssse3 only).
// SSSE3 is the NAO's Atom: no SSE4.1 here (no pmulld, pblendvb, pminsd, ptest, roundps), so
// the helpers below build those operations from SSE2/SSSE3 instructions.
#ifndef RVK_KERNELS_SSSE3_SIMD_H
#define RVK_KERNELS_SSSE3_SIMD_H

#include <tmmintrin.h>

#include <cstdint>

#include "rvk/rvk.h"

namespace rvk {
namespace ssse3 {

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
  // Generic names (core candidates): V = 16 integer bytes, F = 4 floats, M = a byte mask
  // (here a vector whose bytes are all ones or zero). One 128-bit lane.
  using V = __m128i;
  using F = __m128;
  using M = __m128i;
  static constexpr int kLanes = 1;

  static inline void store(uint8_t* p, V x) { _mm_storeu_si128(reinterpret_cast<V*>(p), x); }
  // A 16-byte table that the caller keeps 16-byte aligned (shuffle masks).
  static inline V load_table(const int8_t* p) {
    return _mm_load_si128(reinterpret_cast<const V*>(p));
  }
  // The split's block of 32 input bytes: a = bytes 0-15, b = bytes 16-31.
  static inline void load_block(const uint8_t* in, V& a, V& b) {
    a = _mm_loadu_si128(reinterpret_cast<const V*>(in));
    b = _mm_loadu_si128(reinterpret_cast<const V*>(in + 16));
  }
  // The Y bytes of a block of the split in pixel order (shuf_y: the format's per-lane mask that
  // puts a lane's 8 Y bytes into its bytes 0-7): load_block, shuffle, unpack.
  static inline V gray_of_block(const uint8_t* in, V shuf_y) {
    V a, b;
    load_block(in, a, b);
    return unpacklo_u64(shuffle_u8(a, shuf_y), shuffle_u8(b, shuf_y));
  }
  static inline V set1_u8(uint8_t x) { return _mm_set1_epi8(static_cast<char>(x)); }
  static inline V set1_u32(uint32_t x) { return _mm_set1_epi32(static_cast<int>(x)); }
  static inline F set1_f32(float x) { return _mm_set1_ps(x); }
  static inline V shuffle_u8(V x, V m) { return _mm_shuffle_epi8(x, m); }  // pshufb per lane
  static inline V unpacklo_u64(V a, V b) { return _mm_unpacklo_epi64(a, b); }
  static inline V or_bits(V a, V b) { return _mm_or_si128(a, b); }
  static inline V and_bits(V a, V b) { return _mm_and_si128(a, b); }
  static inline V sub_u8(V a, V b) { return _mm_sub_epi8(a, b); }  // mod 256
  static inline F cvt_i32_f32(V x) { return _mm_cvtepi32_ps(x); }
  static inline V cvtt_f32_i32(F x) { return _mm_cvttps_epi32(x); }  // NaN, out of range: INT32_MIN
  static inline F mul_f32(F a, F b) { return _mm_mul_ps(a, b); }
  static inline F add_f32(F a, F b) { return _mm_add_ps(a, b); }
  static inline F min_f32(F a, F b) { return _mm_min_ps(a, b); }
  static inline V packs_i32_i16(V a, V b) { return _mm_packs_epi32(a, b); }   // per lane
  static inline V packus_i16_u8(V a, V b) { return _mm_packus_epi16(a, b); }  // per lane

  // Unsigned bytes a <= b (all ones / zero per byte): SSE has only signed byte compares, but a
  // saturating a - b is zero exactly when a <= b.
  static inline M le_u8(V a, V b) {
    return _mm_cmpeq_epi8(_mm_subs_epu8(a, b), _mm_setzero_si128());
  }
  static inline M mask_and(M a, M b) { return _mm_and_si128(a, b); }
  static inline M mask_all(bool on) { return _mm_set1_epi8(static_cast<char>(on ? -1 : 0)); }
  // The class bytes: uncoloured ? (black ? BLACK : WHITE) : (field ? FIELD : NONE). No
  // pblendvb before SSE4.1: and/andnot/or. WHITE - black is 1 or 2 (black bytes are -1).
  static inline V split_classes(M uncoloured, M black, M field) {
    const V white_black = _mm_sub_epi8(_mm_set1_epi8(RVK_CLASS_WHITE), black);
    const V field_none = _mm_and_si128(field, _mm_set1_epi8(RVK_CLASS_FIELD));
    return _mm_or_si128(_mm_and_si128(uncoloured, white_black),
                        _mm_andnot_si128(uncoloured, field_none));
  }

  // 1/d with one Newton step from rcpps: r1 = r0 (2 - d r0). rcpps has relative error at most
  // 1.5 * 2^-12 (Intel and AMD manuals); r1's relative error is at most e0^2 plus three float
  // roundings, below 5.3 * 2^-24 (the split's saturation proof needs exactly this bound).
  // d = 0 gives NaN (0 * inf).
  static inline F rcp_nr(F d) {
    const F r0 = _mm_rcp_ps(d);
    return _mm_mul_ps(r0, _mm_sub_ps(_mm_set1_ps(2.0f), _mm_mul_ps(d, r0)));
  }

  // The split's table lookup: the entries t[i] (t = split_math::kPairTable.e) of the four pairs
  // whose indices i = U | V << 8 are the 32-bit lanes of idx (high halves zero). SSSE3 has no
  // gather: four pextrw, four scalar loads (movd) and three unpacks.
  static inline V lookup(const uint32_t* t, V idx) {
    auto at = [t](int i) { return _mm_cvtsi32_si128(static_cast<int>(t[i])); };
    const V e0 = at(_mm_extract_epi16(idx, 0)), e1 = at(_mm_extract_epi16(idx, 2));
    const V e2 = at(_mm_extract_epi16(idx, 4)), e3 = at(_mm_extract_epi16(idx, 6));
    return _mm_unpacklo_epi64(_mm_unpacklo_epi32(e0, e1), _mm_unpacklo_epi32(e2, e3));
  }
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
}  // namespace ssse3
}  // namespace rvk

#endif  // RVK_KERNELS_SSSE3_SIMD_H
