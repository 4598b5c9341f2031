// The AVX-512 primitives (compiled with -mavx512f -mavx512bw -mavx512vl -mno-fma only; never
// reached on a NAO: dispatch offers AVX-512 only when CPUID reports F, BW and VL and XGETBV says
// the OS saves the opmask and zmm state). 64-byte vectors; byte shuffles, packs and unpacks work
// inside each 128-bit lane, as on AVX2.
#ifndef RVK_KERNELS_AVX512_SIMD_H
#define RVK_KERNELS_AVX512_SIMD_H

#include <immintrin.h>

#include <cstdint>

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
  // (end split)

  // ---- hcl (kernels/common/hcl_kernel.h) ----
  // Used by kernels/common/hcl_kernel.h. 16-bit lanes unless the name says otherwise; F/BW/VL
  // only. Compares give opmasks (M16), so selects are masked moves and masked adds. Float is
  // used for exactly two things, each proven exact below and checked on all 2^24 colours.
  using V = __m512i;      // integer lanes
  using M16 = __mmask32;  // a 16-bit-lane mask (one bit per lane)
  using Count = __m128i;  // a shift count (low 64 bits)
  static constexpr int kBytes = 64;
  // All-lanes masks for the maskz_ forms of intrinsics whose plain GCC 12 forms read an
  // "undefined" source and warn (-Wuninitialized, GCC PR 105593); the code is the same.
  static constexpr __mmask16 kAll32 = 0xFFFF;
  static constexpr __mmask8 kAll64 = 0xFF;
  static inline V zero() { return _mm512_setzero_si512(); }
  static inline V set1_8(uint8_t x) { return _mm512_set1_epi8(static_cast<char>(x)); }
  static inline V set1_16(int16_t x) { return _mm512_set1_epi16(x); }
  static inline V set1_32(int32_t x) { return _mm512_set1_epi32(x); }
  static inline V loadu(const void* p) { return _mm512_loadu_si512(p); }
  static inline void storeu(void* p, V x) { _mm512_storeu_si512(p, x); }
  static inline V and_(V a, V b) { return _mm512_and_si512(a, b); }
  static inline V or_(V a, V b) { return _mm512_or_si512(a, b); }
  static inline V add16(V a, V b) { return _mm512_add_epi16(a, b); }
  static inline V sub16(V a, V b) { return _mm512_sub_epi16(a, b); }
  static inline V sub8(V a, V b) { return _mm512_sub_epi8(a, b); }
  static inline V subs_u8(V a, V b) { return _mm512_subs_epu8(a, b); }  // unsigned saturating
  static inline V max16(V a, V b) { return _mm512_max_epi16(a, b); }  // signed
  static inline V min16(V a, V b) { return _mm512_min_epi16(a, b); }  // signed
  static inline V avg_u16(V a, V b) { return _mm512_avg_epu16(a, b); }  // (a + b + 1) >> 1
  static inline V mullo16(V a, V b) { return _mm512_mullo_epi16(a, b); }
  static inline V madd16(V a, V b) { return _mm512_madd_epi16(a, b); }  // vpmaddwd
  static inline V unpacklo16(V a, V b) { return _mm512_unpacklo_epi16(a, b); }  // in-lane
  static inline V unpackhi16(V a, V b) { return _mm512_unpackhi_epi16(a, b); }  // in-lane
  static inline V zext_lo16(V x) { return _mm512_unpacklo_epi16(x, _mm512_setzero_si512()); }
  static inline V zext_hi16(V x) { return _mm512_unpackhi_epi16(x, _mm512_setzero_si512()); }
  static inline V packs32(V a, V b) { return _mm512_packs_epi32(a, b); }  // undoes zext_lo/hi16
  static inline V packus16(V a, V b) { return _mm512_packus_epi16(a, b); }  // in-lane
  static inline V shuffle8(V x, V s) { return _mm512_shuffle_epi8(x, s); }  // vpshufb, in-lane
  static inline Count count(int32_t n) { return _mm_cvtsi32_si128(n); }
  static inline V srl16(V x, Count n) { return _mm512_srl_epi16(x, n); }
  static inline V sll16(V x, Count n) { return _mm512_sll_epi16(x, n); }
  static inline V srl32(V x, Count n) { return _mm512_maskz_srl_epi32(kAll32, x, n); }
  static inline M16 eq16(V a, V b) { return _mm512_cmpeq_epi16_mask(a, b); }
  static inline M16 lt0_16(V x) { return _mm512_cmplt_epi16_mask(x, _mm512_setzero_si512()); }
  static inline M16 andnot_m16(M16 a, M16 b) { return _kandn_mask32(a, b); }  // ~a & b
  static inline V select16(M16 m, V yes, V no) { return _mm512_mask_blend_epi16(m, no, yes); }
  static inline V add16_where(M16 m, V a, V b) { return _mm512_mask_add_epi16(a, m, a, b); }
  // Per byte: miss == 0 ? yes : no.
  static inline V select8_where_zero(V miss, V yes, V no) {
    return _mm512_mask_mov_epi8(no, _mm512_testn_epi8_mask(miss, miss), yes);
  }
  // round(sqrt(a)) for 32-bit a in [0, 65025]: the float root is correctly rounded and a root
  // of an integer is >= 1/2048 away from a half-integer, far more than float's error below 256.
  static inline V round_sqrt32(V a) {
    const __m512 s = _mm512_maskz_sqrt_ps(kAll32, _mm512_maskz_cvtepi32_ps(kAll32, a));
    return _mm512_maskz_cvttps_epi32(kAll32, _mm512_add_ps(s, _mm512_set1_ps(0.5f)));
  }
  // floor(n / m) for 32-bit 0 <= n < 2^19, 1 <= m <= 1530: the float quotient is correctly
  // rounded (error < 2^-15, the quotient is at most 256) and a non-integer quotient is >= 1/m
  // below the next integer, so truncation is exact.
  static inline V floor_div32(V n, V m) {
    const __m512 q = _mm512_div_ps(_mm512_maskz_cvtepi32_ps(kAll32, n),
                                   _mm512_maskz_cvtepi32_ps(kAll32, m));
    return _mm512_maskz_cvttps_epi32(kAll32, q);
  }
  // packus16(h0, h1) of the build's halves leaves the 8-byte groups as [0, 4 | 1, 5 | 2, 6 |
  // 3, 7]: one permute of the class bytes restores cell order.
  static inline V cell_order(V x) {
    return _mm512_maskz_permutexvar_epi64(kAll64, _mm512_set_epi64(7, 5, 3, 1, 6, 4, 2, 0), x);
  }
  // A 16-byte pattern into every 128-bit lane.
  static inline V broadcast_lane(const uint8_t* p) {
    const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
    return _mm512_maskz_broadcast_i32x4(kAll32, x);
  }
  // Apply looks its cells up with gathers (gather_cells), not with stored indices and scalar
  // loads as SSSE3 / AVX2 do: on this project's Sapphire Rapids class Xeon, 640x480 real frame,
  // best of 100: 79 vs 119 us (6/6/6 table; AVX2 94 us), and 64 indices stored as 128-bit
  // quarters and read back by scalar loads were slower than AVX2.
  static constexpr bool kGatherCells = true;
  // The 32 cells table[i] of hcl_indices' i0, i1 (per 128-bit lane L: i0 has pixels 8L + 0-3,
  // i1 8L + 4-7) to dst[0 ... 31] in pixel order. Each cell is read as the aligned 4-byte word
  // that holds it (vpgatherdd, scale 4) and shifted down: a word never crosses a page, so the
  // gather can touch bytes next to the table but never a page the table does not lie in.
  static inline void gather_cells(const uint8_t* table, V i0, V i1, uint8_t* dst) {
    const uintptr_t t = reinterpret_cast<uintptr_t>(table);
    const void* base = reinterpret_cast<const void*>(t & ~uintptr_t{3});
    const V mis = _mm512_set1_epi32(static_cast<int32_t>(t & 3));
    const V order[2] = {_mm512_set_epi64(11, 10, 3, 2, 9, 8, 1, 0),
                        _mm512_set_epi64(15, 14, 7, 6, 13, 12, 5, 4)};
    for (int h = 0; h < 2; ++h) {  // pixels 0-15, 16-31
      const V off = _mm512_add_epi32(_mm512_permutex2var_epi64(i0, order[h], i1), mis);
      const V word = _mm512_mask_i32gather_epi32(_mm512_setzero_si512(), kAll32,
                                                 _mm512_maskz_srli_epi32(kAll32, off, 2), base, 4);
      const V low2 = _mm512_and_si512(off, _mm512_set1_epi32(3));
      const V bits = _mm512_maskz_slli_epi32(kAll32, low2, 3);  // 8 (off mod 4)
      const V cell = _mm512_maskz_srlv_epi32(kAll32, word, bits);  // the cell in the low byte
      _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + 16 * h),
                       _mm512_maskz_cvtepi32_epi8(kAll32, cell));
    }
  }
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
