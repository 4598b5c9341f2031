// The AVX-512 primitives (compiled with -mavx512f -mavx512bw -mavx512vl -mno-fma only; never
// reached on a NAO: dispatch offers AVX-512 only when CPUID reports F, BW and VL and XGETBV says
// the OS saves the opmask and zmm state). 64-byte vectors; byte shuffles, packs and unpacks work
// inside each 128-bit lane, as on AVX2.
#ifndef RVK_KERNELS_AVX512_SIMD_H
#define RVK_KERNELS_AVX512_SIMD_H

#include <immintrin.h>

#include <cstdint>

#include "rvk/rvk.h"

namespace rvk {
namespace avx512 {

// The primitive layer of this ISA: every kernel's block math and row loop is written once in
// kernels/common/ as templates over a primitive struct (template <class S>), and each ISA file
// instantiates it with its own Simd. All x86 Simd structs have the same members with the same
// semantics (64-byte vectors); what only one ISA can do is a documented primitive whose operation
// order the exactness proofs rely on. Members are static and inline; the struct's name is
// per ISA namespace, so no inline symbol is shared between objects compiled with different
// flags.
struct Simd {
  // ---- core: loads, stores, lane arithmetic shared by several kernels ----
  // (end core)

  // ---- split (kernels/common/split_kernel.h) ----
  // Generic names (core candidates): V = 64 integer bytes, F = 16 floats, M = a byte mask, here
  // an opmask register (bit i for byte i). Four 128-bit lanes. F, BW and VL only (no VBMI:
  // dispatch has no CPUID check for it).
  using V = __m512i;
  using F = __m512;
  using M = __mmask64;
  static constexpr int kLanes = 4;

  static inline void store(uint8_t* p, V x) { _mm512_storeu_si512(p, x); }
  // A 64-byte table that the caller keeps 64-byte aligned (per-lane shuffle masks, all four
  // lanes stored).
  static inline V load_table(const int8_t* p) { return _mm512_load_si512(p); }
  // The split's block of 128 input bytes: lane k of a = bytes 32k ... 32k + 15, lane k of b =
  // bytes 32k + 16 ... 32k + 31: two loads and two vshufi64x2.
  static inline void load_block(const uint8_t* in, V& a, V& b) {
    const V x = _mm512_loadu_si512(in), y = _mm512_loadu_si512(in + 64);
    a = _mm512_shuffle_i64x2(x, y, _MM_SHUFFLE(2, 0, 2, 0));
    b = _mm512_shuffle_i64x2(x, y, _MM_SHUFFLE(3, 1, 3, 1));
  }
  // The Y bytes of a block of the split in pixel order (shuf_y: the format's per-lane mask that
  // puts a lane's 8 Y bytes into its bytes 0-7). Here without load_block's lane reordering: the
  // two plain 64-byte loads are shuffled, then one vpermt2q gathers the low qwords in order.
  static inline V gray_of_block(const uint8_t* in, V shuf_y) {
    const V x = _mm512_shuffle_epi8(_mm512_loadu_si512(in), shuf_y);
    const V y = _mm512_shuffle_epi8(_mm512_loadu_si512(in + 64), shuf_y);
    return _mm512_permutex2var_epi64(x, _mm512_set_epi64(14, 12, 10, 8, 6, 4, 2, 0), y);
  }
  static inline V set1_u8(uint8_t x) { return _mm512_set1_epi8(static_cast<char>(x)); }
  static inline V set1_u32(uint32_t x) { return _mm512_set1_epi32(static_cast<int>(x)); }
  static inline F set1_f32(float x) { return _mm512_set1_ps(x); }
  static inline V shuffle_u8(V x, V m) { return _mm512_shuffle_epi8(x, m); }  // per lane
  static inline V unpacklo_u64(V a, V b) { return _mm512_unpacklo_epi64(a, b); }  // per lane
  static inline V or_bits(V a, V b) { return _mm512_or_si512(a, b); }
  static inline V and_bits(V a, V b) { return _mm512_and_si512(a, b); }
  static inline V sub_u8(V a, V b) { return _mm512_sub_epi8(a, b); }  // mod 256
  static inline F cvt_i32_f32(V x) { return _mm512_cvtepi32_ps(x); }
  static inline V cvtt_f32_i32(F x) { return _mm512_cvttps_epi32(x); }  // NaN, out of range: INT32_MIN
  static inline F mul_f32(F a, F b) { return _mm512_mul_ps(a, b); }
  static inline F add_f32(F a, F b) { return _mm512_add_ps(a, b); }
  static inline F min_f32(F a, F b) { return _mm512_min_ps(a, b); }
  static inline V packs_i32_i16(V a, V b) { return _mm512_packs_epi32(a, b); }   // per lane
  static inline V packus_i16_u8(V a, V b) { return _mm512_packus_epi16(a, b); }  // per lane

  // Unsigned bytes a <= b, as an opmask.
  static inline M le_u8(V a, V b) { return _mm512_cmple_epu8_mask(a, b); }
  static inline M mask_and(M a, M b) { return a & b; }
  static inline M mask_all(bool on) { return on ? ~M{0} : M{0}; }
  // The class bytes: uncoloured ? (black ? BLACK : WHITE) : (field ? FIELD : NONE), with
  // opmask blends.
  static inline V split_classes(M uncoloured, M black, M field) {
    const V white_black = _mm512_mask_blend_epi8(black, _mm512_set1_epi8(RVK_CLASS_WHITE),
                                                 _mm512_set1_epi8(RVK_CLASS_BLACK));
    const V field_none = _mm512_maskz_mov_epi8(field, _mm512_set1_epi8(RVK_CLASS_FIELD));
    return _mm512_mask_blend_epi8(uncoloured, field_none, white_black);
  }

  // 1/d with one Newton step from vrcp14ps: r1 = r0 (2 - d r0). vrcp14ps has relative error
  // below 2^-14 (Intel SDM), so r1's relative error is at most e0^2 = 2^-28 plus three float
  // roundings, below 3.1 * 2^-24: inside the 5.3 * 2^-24 that the split's saturation proof
  // (kernels/ssse3/split.cc) needs. d = 0 gives NaN (0 * inf), as with rcpps.
  static inline F rcp_nr(F d) {
    const F r0 = _mm512_rcp14_ps(d);
    return _mm512_mul_ps(r0, _mm512_sub_ps(_mm512_set1_ps(2.0f), _mm512_mul_ps(d, r0)));
  }

  // The split's table lookup: the entries t[i] (t = split_math::kPairTable.e) of the sixteen
  // pairs whose indices i = U | V << 8 are the 32-bit lanes of idx: one 16-lane vpgatherdd.
  static inline V lookup(const uint32_t* t, V idx) { return _mm512_i32gather_epi32(idx, t, 4); }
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

}  // namespace avx512
}  // namespace rvk

#endif  // RVK_KERNELS_AVX512_SIMD_H
