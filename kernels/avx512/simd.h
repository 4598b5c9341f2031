// The AVX-512 primitives (compiled with -mavx512f -mavx512bw -mavx512vl -mno-fma only; never
// reached on a NAO: dispatch offers AVX-512 only when CPUID reports F, BW and VL and XGETBV says
// the OS saves the opmask and zmm state). 64-byte vectors; byte shuffles, packs and unpacks work
// inside each 128-bit lane, as on AVX2.
#ifndef RVK_KERNELS_AVX512_SIMD_H
#define RVK_KERNELS_AVX512_SIMD_H

// GCC 12's AVX-512 intrinsics (_mm512_shuffle_i64x2, _mm512_unpacklo_epi64, ...) build their
// unmasked forms on _mm512_undefined_*(), a self-initialised variable, and -Wuninitialized /
// -Wmaybe-uninitialized then warn at every inlined use (GCC bug 105593, fixed in GCC 13): a false
// positive of the header. Off here, once, for every file of this folder (all include this one).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <immintrin.h>

#include <cstdint>

#include "rvk/rvk.h"

namespace rvk {
namespace avx512 {

// The primitive layer of this ISA (64-byte vectors): every kernel's block math and row loop is
// written once in kernels/common/ (kernels/ball/ for the ball table) as templates over a
// primitive struct (template <class S>), and each ISA file instantiates them with its Simd.
//   Core   the generic part: loads, stores, set1, bitwise, 8/16/32-bit lane arithmetic, packs,
//          shuffles, float arithmetic. The same names and semantics on every x86 ISA.
//   Simd   Core plus one section per kernel family: the steps only that family uses, and the
//          ones only one ISA can do (gathers vs scalar loads, opmask vs byte-mask selects, the
//          rounding schemes of CNS): documented primitives whose operation order the exactness
//          proofs rely on. A family with many same-named helpers nests them (Simd::Cns : Core).
// Members are static and inline; the structs are per ISA namespace, so no inline symbol is
// shared between objects compiled with different flags (tests/isa_symbols.cmake checks that).
struct Core {
  using V = __m512i;
  using F = __m512;
  static constexpr int kLanes = 4;
  static constexpr int kBytes = 64;
  static inline F set1_f32(float x) { return _mm512_set1_ps(x); }
  static inline V unpacklo_u64(V a, V b) { return _mm512_unpacklo_epi64(a, b); }  // per lane
  static inline F cvt_i32_f32(V x) { return _mm512_cvtepi32_ps(x); }
  static inline V cvtt_f32_i32(F x) {
    return _mm512_cvttps_epi32(x);
  }  // NaN, out of range: INT32_MIN
  static inline F mul_f32(F a, F b) { return _mm512_mul_ps(a, b); }
  static inline F add_f32(F a, F b) { return _mm512_add_ps(a, b); }
  static inline F min_f32(F a, F b) { return _mm512_min_ps(a, b); }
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
  static inline V max16(V a, V b) { return _mm512_max_epi16(a, b); }    // signed
  static inline V min16(V a, V b) { return _mm512_min_epi16(a, b); }    // signed
  static inline V avg_u16(V a, V b) { return _mm512_avg_epu16(a, b); }  // (a + b + 1) >> 1
  static inline V mullo16(V a, V b) { return _mm512_mullo_epi16(a, b); }
  static inline V madd16(V a, V b) { return _mm512_madd_epi16(a, b); }          // vpmaddwd
  static inline V unpacklo16(V a, V b) { return _mm512_unpacklo_epi16(a, b); }  // in-lane
  static inline V unpackhi16(V a, V b) { return _mm512_unpackhi_epi16(a, b); }  // in-lane
  static inline V packs32(V a, V b) { return _mm512_packs_epi32(a, b); }    // undoes zext_lo/hi16
  static inline V packus16(V a, V b) { return _mm512_packus_epi16(a, b); }  // in-lane
  static inline V shuffle8(V x, V s) { return _mm512_shuffle_epi8(x, s); }  // vpshufb, in-lane
  static inline V loada(const void* p) { return _mm512_load_si512(p); }
  static inline void storea(void* p, V v) { _mm512_store_si512(p, v); }
  static inline V add32(V a, V b) { return _mm512_add_epi32(a, b); }
  static inline V sub32(V a, V b) { return _mm512_sub_epi32(a, b); }
  static inline V mulhi_u16(V a, V b) { return _mm512_mulhi_epu16(a, b); }
  static inline V abs16(V a) { return _mm512_abs_epi16(a); }
};

struct Simd : Core {
  // (core: struct Core above)

  // ---- split (kernels/common/split_kernel.h) ----
  // Generic names (core candidates): V = 64 integer bytes, F = 16 floats, M = a byte mask, here
  // an opmask register (bit i for byte i). Four 128-bit lanes. F, BW and VL only (no VBMI:
  // dispatch has no CPUID check for it).
  using M = __mmask64;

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
  // Used by kernels/common/hcl_kernel.h. 16-bit lanes unless the name says otherwise; F/BW/VL
  // only. Compares give opmasks (M16), so selects are masked moves and masked adds. Float is
  // used for exactly two things, each proven exact below and checked on all 2^24 colours.
  using M16 = __mmask32;  // a 16-bit-lane mask (one bit per lane)
  using Count = __m128i;  // a shift count (low 64 bits)
  // All-lanes masks for the maskz_ forms of intrinsics whose plain GCC 12 forms read an
  // "undefined" source and warn (-Wuninitialized, GCC PR 105593); the code is the same.
  static constexpr __mmask16 kAll32 = 0xFFFF;
  static constexpr __mmask8 kAll64 = 0xFF;
  static inline V zext_lo16(V x) { return _mm512_unpacklo_epi16(x, _mm512_setzero_si512()); }
  static inline V zext_hi16(V x) { return _mm512_unpackhi_epi16(x, _mm512_setzero_si512()); }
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
    const __m512 q =
        _mm512_div_ps(_mm512_maskz_cvtepi32_ps(kAll32, n), _mm512_maskz_cvtepi32_ps(kAll32, m));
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
  // gather can touch bytes next to the table but never a page the table does not lie in; the
  // row kernel calls it only for a 4-byte aligned table, where no word reaches outside it.
  // The same indices to idx[0 ... 31] in pixel order (for a table that is not 4-byte aligned,
  // whose cells are read with scalar loads instead).
  static inline void store_indices(uint32_t* idx, V i0, V i1) {
    const V order[2] = {_mm512_set_epi64(11, 10, 3, 2, 9, 8, 1, 0),
                        _mm512_set_epi64(15, 14, 7, 6, 13, 12, 5, 4)};
    for (int h = 0; h < 2; ++h)
      _mm512_storeu_si512(idx + 16 * h, _mm512_permutex2var_epi64(i0, order[h], i1));
  }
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
      const V bits = _mm512_maskz_slli_epi32(kAll32, low2, 3);     // 8 (off mod 4)
      const V cell = _mm512_maskz_srlv_epi32(kAll32, word, bits);  // the cell in the low byte
      _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + 16 * h),
                       _mm512_maskz_cvtepi32_epi8(kAll32, cell));
    }
  }
  // (end hcl)

  // ---- cns (kernels/common/cns_kernel.h) ----
  // The CNS primitives (struct Cns, so its generic names stay inside the family until they are
  // hoisted into core). V: 32 pixels of 16 bits in order, or 16 lanes of 32 bits; a block's
  // 32-bit halves come in the in-lane order unpacklo/unpackhi give (lo: pixels 0-3, 8-11,
  // 16-19, 24-27; hi: the others), which packs restores. The exact-rounding scheme is J = 11
  // (kernels/common/cns.h), as on AVX2: m_x | m_y << 16 per lane; the fraction tests are opmasks
  // (Cand). F/BW/VL only (no DQ, no VBMI).
  struct Cns : Core {
    static constexpr int kPixels = 32;  // pixels per block (one V of 16-bit lanes)
    static constexpr int kJ = 11;       // fraction bits of the g scheme (cns_math::G<11>)
    struct Cand {  // one half block: m_x | m_y << 16; lanes whose frac_x, frac_y is 0
      V m;
      __mmask16 ax, ay;
    };

    // 32 bytes at p, zero-extended to 16 bits.
    static V load_u8(const uint8_t* p) {
      return _mm512_cvtepu8_epi16(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)));
    }
    static V shl4_32(V a) { return _mm512_slli_epi32(a, 4); }

    // kScale / sqrt(max(v, 1) if kZero else v) approximately: vrsqrt14ps (relative error <
    // 2^-14, inside the 1.5 * 2^-12 the proof in cns.h allows), one Newton step without its 1/2
    // (folded into kScale), in the proof's operation order: y0 * scale * (3 - x * y0 * y0).
    template <bool kZero>
    static F rsqrt_scaled(V v, float scale) {
      F x = _mm512_cvtepi32_ps(v);
      if (kZero) x = _mm512_max_ps(x, _mm512_set1_ps(1.0f));
      const F y0 = _mm512_rsqrt14_ps(x);
      const F e = _mm512_sub_ps(_mm512_set1_ps(3.0f), _mm512_mul_ps(_mm512_mul_ps(x, y0), y0));
      return _mm512_mul_ps(_mm512_mul_ps(y0, _mm512_set1_ps(scale)), e);
    }
    // The lane (|sx| | |sy| << 16) of a pixel times f, rounded by the magic adds of cns.h
    // (G = cns_math::G<11>): m_x | m_y << 16 (x bits >> 11 below, y bits << 5 above), and the
    // lanes whose fractions (the low J bits of each float's bits) are 0.
    template <class G>
    static Cand candidates(V a, F f) {
      const V lo16 = _mm512_set1_epi32(0xFFFF), frac = _mm512_set1_epi32(G::kFracMask);
      const F x = _mm512_cvtepi32_ps(_mm512_and_si512(a, lo16));
      const F y = _mm512_cvtepi32_ps(_mm512_andnot_si512(lo16, a));
      const V ux =
          _mm512_castps_si512(_mm512_add_ps(_mm512_mul_ps(x, f), _mm512_set1_ps(G::kMagic)));
      const V uy =
          _mm512_castps_si512(_mm512_add_ps(_mm512_mul_ps(y, f), _mm512_set1_ps(G::kMagicY)));
      const V m = _mm512_mask_blend_epi16(0xAAAAAAAAu, _mm512_srli_epi32(ux, G::kJ),
                                          _mm512_slli_epi32(uy, 16 - G::kJ));
      return {m, _mm512_testn_epi32_mask(ux, frac), _mm512_testn_epi32_mask(uy, frac)};
    }
    // Non-zero iff some fraction of the block is 0.
    static int any_frac_zero(const Cand& lo, const Cand& hi) {
      return (lo.ax | lo.ay | hi.ax | hi.ay) != 0;
    }
    // m of one half block minus 1 where the fraction is 0 and (2m-1)^2 V > 131072 s^2 (exact;
    // see cns.h; m >= 1 there, so no borrow crosses the halves). q: the (sx, sy) lanes, v: V,
    // same layout. Rare.
    static Cand correct(const Cand& c, V q, V v) {
      const V lo16 = _mm512_set1_epi32(0xFFFF), zero = _mm512_setzero_si512();
      const V d = _mm512_sub_epi16(_mm512_add_epi16(c.m, c.m), _mm512_set1_epi16(1));
      const V d2 = _mm512_mullo_epi16(d, d);  // (2m-1)^2 <= 255^2 < 2^16: exact as unsigned
      // 131072 s^2 mod 2^32 = ((2 s^2) mod 2^16) * 2^16; vpmulld keeps the low 32 bits of
      // (2m-1)^2 V
      const V s2 = _mm512_slli_epi16(_mm512_mullo_epi16(q, q), 1);
      const V rx = _mm512_sub_epi32(_mm512_slli_epi32(s2, 16),
                                    _mm512_mullo_epi32(v, _mm512_and_si512(d2, lo16)));
      const V ry = _mm512_sub_epi32(_mm512_andnot_si512(lo16, s2),
                                    _mm512_mullo_epi32(v, _mm512_srli_epi32(d2, 16)));
      const __mmask16 bx = _mm512_mask_cmplt_epi32_mask(c.ax, rx, zero);
      const __mmask16 by = _mm512_mask_cmplt_epi32_mask(c.ay, ry, zero);
      V m = _mm512_mask_sub_epi32(c.m, bx, c.m, _mm512_set1_epi32(1));
      m = _mm512_mask_sub_epi32(m, by, m, _mm512_set1_epi32(0x10000));
      return {m, c.ax, c.ay};
    }
    // m = 0 where V = 0 (g = 0 there).
    static Cand zero_where_v0(const Cand& c, V v) {
      return {_mm512_maskz_mov_epi32(_mm512_test_epi32_mask(v, v), c.m), c.ax, c.ay};
    }
    // 64 output bytes (gx + 128, gy + 128) in pixel order from m and the (sx, sy) lanes q of the
    // same layout: the in-lane packs of the lo and hi halves restore pixel order, their signed
    // saturation is min(m, 127); where s < 0 the byte is 128 - m, else m ^ 128 (= m + 128).
    // (No vpsignb in AVX-512; s = 0 has m = 0 either way.)
    static void store_pairs(uint8_t* out, const Cand& lo, const Cand& hi, V qlo, V qhi) {
      const V m = _mm512_packs_epi16(lo.m, hi.m);
      const __mmask64 neg = _mm512_movepi8_mask(_mm512_packs_epi16(qlo, qhi));
      const V bias = _mm512_set1_epi8(-128);
      _mm512_storeu_si512(out, _mm512_mask_sub_epi8(_mm512_xor_si512(m, bias), neg, bias, m));
    }
    // 32 int32 in pixel order at p as the (lo, hi) halves of a block (lo: 0-3, 8-11, ...).
    static void load_v32(const int32_t* p, V* lo, V* hi) {
      const V v0 = loadu(p), v1 = loadu(p + 16);
      *lo = _mm512_shuffle_i32x4(v0, v1, 0x88);  // 128-bit lanes 0, 2 of v0, then of v1
      *hi = _mm512_shuffle_i32x4(v0, v1, 0xDD);  // lanes 1, 3
    }
  };
  // (end cns)

  // ---- histogram (kernels/common/histogram_kernel.h) ----
  // (end histogram)

  // ---- ball table (kernels/ball/row_kernel.h) ----
  // 4 doubles / int64s as GCC vector types (one ymm each: the c padding ball::kLanes is 4, so
  // 8-double vectors would need a wider padding); AVX-512VL lets the compiler use opmask
  // compares and blends on them. -mno-fma: no contraction.
  static constexpr int kBallLanes = 4;
  typedef double BallVD __attribute__((vector_size(32)));
  typedef int64_t BallVL __attribute__((vector_size(32)));
  // Square root of 4 doubles (vsqrtpd), correctly rounded like sqrt().
  static BallVD ball_sqrt(BallVD v) {
    return reinterpret_cast<BallVD>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(v)));
  }
  // (end ball table)

  // ---- ball fit (kernels/common/ball_fit_kernel.h) ----
  // The SSSE3 scheme on 64 bytes (AVX-512BW vpmaddubsw of the CNS bytes with the normal pair,
  // minus 128 (nx + ny), vpmulhw(v, v) = floor(v^2 / 65536) exactly). 32 centres per vector,
  // 16-bit sums (the 15/16-point block bound is per lane), widened in order with vpmovzxwd of
  // each 256-bit half.
  static constexpr int32_t kFitLanes = 32;
  static constexpr bool kFitMaskedAdd = true;  // fit_add_widened below
  using FitSq = __m512i;
  struct FitPt {
    __m512i nrm, corr;
  };
  // Both 16-bit patterns of a point built in a 32-bit register (a 16-bit store reloaded as 32
  // bits would stall store forwarding): the normal pair (nx, ny) as signed bytes, and
  // 128 (nx + ny) as int16, broadcast.
  static FitPt fit_point(int nx, int ny) {
    const uint32_t pair =
        static_cast<uint32_t>(nx & 0xFF) | (static_cast<uint32_t>(ny & 0xFF) << 8);
    const uint32_t corr = static_cast<uint32_t>(128 * (nx + ny)) & 0xFFFFu;
    return {_mm512_set1_epi32(static_cast<int32_t>(pair | (pair << 16))),
            _mm512_set1_epi32(static_cast<int32_t>(corr | (corr << 16)))};
  }
  static FitSq fit_sq_zero() { return _mm512_setzero_si512(); }
  // floor(v^2 / 65536) of the 32 pixels (64 bytes) at p.
  static FitSq fit_squares(const uint8_t* p, const FitPt& pt) {
    const __m512i px = _mm512_loadu_si512(p);
    const __m512i v = _mm512_sub_epi16(_mm512_maddubs_epi16(px, pt.nrm), pt.corr);
    return _mm512_mulhi_epi16(v, v);
  }
  static FitSq fit_sq_add(FitSq a, FitSq b) { return _mm512_add_epi16(a, b); }
  // The 32 unsigned 16-bit sums as uint32, in order. (The maskz forms with all lanes set are
  // the plain vpmovzxwd / vextracti64x4; GCC 12's unmasked forms merge into an "undefined"
  // vector that -Wmaybe-uninitialized reports.)
  static void fit_store_widened(uint32_t* out, FitSq s) {
    _mm512_storeu_si512(
        out, _mm512_maskz_cvtepu16_epi32(0xFFFF, _mm512_maskz_extracti64x4_epi64(0xFF, s, 0)));
    _mm512_storeu_si512(
        out + 16, _mm512_maskz_cvtepu16_epi32(0xFFFF, _mm512_maskz_extracti64x4_epi64(0xFF, s, 1)));
  }
  // R[i] += sum i for i < lanes (1 ... 32): each 16-sum half widened (vpmovzxwd) and added to R
  // with a masked load and store (masked-off lanes are neither read nor written, so R may end
  // anywhere: no fault, no store to a neighbour).
  static void fit_add_widened(uint32_t* R, FitSq s, int32_t lanes) {
    const __mmask16 m0 =
        lanes >= 16 ? __mmask16(0xFFFF) : static_cast<__mmask16>((1u << lanes) - 1);
    const __m512i lo =
        _mm512_maskz_cvtepu16_epi32(0xFFFF, _mm512_maskz_extracti64x4_epi64(0xFF, s, 0));
    _mm512_mask_storeu_epi32(R, m0, _mm512_add_epi32(_mm512_maskz_loadu_epi32(m0, R), lo));
    if (lanes <= 16) return;
    const __mmask16 m1 =
        lanes >= 32 ? __mmask16(0xFFFF) : static_cast<__mmask16>((1u << (lanes - 16)) - 1);
    const __m512i hi =
        _mm512_maskz_cvtepu16_epi32(0xFFFF, _mm512_maskz_extracti64x4_epi64(0xFF, s, 1));
    _mm512_mask_storeu_epi32(R + 16, m1,
                             _mm512_add_epi32(_mm512_maskz_loadu_epi32(m1, R + 16), hi));
  }
  // (end ball fit)
};

}  // namespace avx512
}  // namespace rvk

#endif  // RVK_KERNELS_AVX512_SIMD_H
