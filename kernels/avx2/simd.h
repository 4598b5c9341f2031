// Tiny AVX2 primitives shared by the kernels of this folder (compiled with -mavx2 -mno-fma).
// AVX2 byte shuffles, packs and unpacks work inside each 128-bit lane; kernels load their
// lanes (load_2x128) so that those per-lane operations keep bytes in memory order.
#ifndef RVK_KERNELS_AVX2_SIMD_H
#define RVK_KERNELS_AVX2_SIMD_H

#include <immintrin.h>

#include <cstdint>

#include "rvk/rvk.h"

namespace rvk {
namespace avx2 {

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
  // Generic names (core candidates): V = 32 integer bytes, F = 8 floats, M = a byte mask
  // (here a vector whose bytes are all ones or zero). Two 128-bit lanes.
  using V = __m256i;
  using F = __m256;
  using M = __m256i;
  static constexpr int kLanes = 2;

  static inline void store(uint8_t* p, V x) { _mm256_storeu_si256(reinterpret_cast<V*>(p), x); }
  // A 32-byte table that the caller keeps 32-byte aligned (per-lane shuffle masks, both lanes
  // stored).
  static inline V load_table(const int8_t* p) {
    return _mm256_load_si256(reinterpret_cast<const V*>(p));
  }
  // 16 bytes at lo into the low 128-bit lane, 16 bytes at hi into the high one.
  static inline V load_2x128(const uint8_t* lo, const uint8_t* hi) {
    return _mm256_inserti128_si256(
        _mm256_castsi128_si256(_mm_loadu_si128(reinterpret_cast<const __m128i*>(lo))),
        _mm_loadu_si128(reinterpret_cast<const __m128i*>(hi)), 1);
  }
  // The split's block of 64 input bytes: a = bytes 0-15 | 32-47, b = bytes 16-31 | 48-63.
  static inline void load_block(const uint8_t* in, V& a, V& b) {
    a = load_2x128(in, in + 32);
    b = load_2x128(in + 16, in + 48);
  }
  // The Y bytes of a block of the split in pixel order (shuf_y: the format's per-lane mask that
  // puts a lane's 8 Y bytes into its bytes 0-7): load_block, shuffle, unpack.
  static inline V gray_of_block(const uint8_t* in, V shuf_y) {
    V a, b;
    load_block(in, a, b);
    return unpacklo_u64(shuffle_u8(a, shuf_y), shuffle_u8(b, shuf_y));
  }
  static inline V set1_u8(uint8_t x) { return _mm256_set1_epi8(static_cast<char>(x)); }
  static inline V set1_u32(uint32_t x) { return _mm256_set1_epi32(static_cast<int>(x)); }
  static inline F set1_f32(float x) { return _mm256_set1_ps(x); }
  static inline V shuffle_u8(V x, V m) { return _mm256_shuffle_epi8(x, m); }  // per lane
  static inline V unpacklo_u64(V a, V b) { return _mm256_unpacklo_epi64(a, b); }  // per lane
  static inline V or_bits(V a, V b) { return _mm256_or_si256(a, b); }
  static inline V and_bits(V a, V b) { return _mm256_and_si256(a, b); }
  static inline V sub_u8(V a, V b) { return _mm256_sub_epi8(a, b); }  // mod 256
  static inline F cvt_i32_f32(V x) { return _mm256_cvtepi32_ps(x); }
  static inline V cvtt_f32_i32(F x) { return _mm256_cvttps_epi32(x); }  // NaN, out of range: INT32_MIN
  static inline F mul_f32(F a, F b) { return _mm256_mul_ps(a, b); }
  static inline F add_f32(F a, F b) { return _mm256_add_ps(a, b); }
  static inline F min_f32(F a, F b) { return _mm256_min_ps(a, b); }
  static inline V packs_i32_i16(V a, V b) { return _mm256_packs_epi32(a, b); }   // per lane
  static inline V packus_i16_u8(V a, V b) { return _mm256_packus_epi16(a, b); }  // per lane

  // Unsigned bytes a <= b (all ones / zero per byte): a saturating a - b is zero exactly then.
  static inline M le_u8(V a, V b) {
    return _mm256_cmpeq_epi8(_mm256_subs_epu8(a, b), _mm256_setzero_si256());
  }
  static inline M mask_and(M a, M b) { return _mm256_and_si256(a, b); }
  static inline M mask_all(bool on) { return _mm256_set1_epi8(static_cast<char>(on ? -1 : 0)); }
  // The class bytes: uncoloured ? (black ? BLACK : WHITE) : (field ? FIELD : NONE).
  // WHITE - black is 1 or 2 (black bytes are -1).
  static inline V split_classes(M uncoloured, M black, M field) {
    const V white_black = _mm256_sub_epi8(_mm256_set1_epi8(RVK_CLASS_WHITE), black);
    const V field_none = _mm256_and_si256(field, _mm256_set1_epi8(RVK_CLASS_FIELD));
    return _mm256_blendv_epi8(field_none, white_black, uncoloured);
  }

  // 1/d with one Newton step from vrcpps: r1 = r0 (2 - d r0), as in kernels/ssse3/simd.h
  // (vrcpps has the same relative error bound as rcpps, 1.5 * 2^-12): relative error below
  // 5.3 * 2^-24, the bound the split's saturation proof needs. d = 0 gives NaN (0 * inf).
  // (vdivps, one per 8 pixels, made the split row divider-bound: about 12 % slower.)
  static inline F rcp_nr(F d) {
    const F r0 = _mm256_rcp_ps(d);
    return _mm256_mul_ps(r0, _mm256_sub_ps(_mm256_set1_ps(2.0f), _mm256_mul_ps(d, r0)));
  }

  // The split's table lookup: the entries t[i] (t = split_math::kPairTable.e) of the eight
  // pairs whose indices i = U | V << 8 are the 32-bit lanes of idx: one vpgatherdd.
  static inline V lookup(const uint32_t* t, V idx) {
    return _mm256_i32gather_epi32(reinterpret_cast<const int*>(t), idx, 4);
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
}  // namespace avx2
}  // namespace rvk

#endif  // RVK_KERNELS_AVX2_SIMD_H
