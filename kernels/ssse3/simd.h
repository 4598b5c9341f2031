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

// The primitive layer of this ISA (16-byte vectors): every kernel's block math and row loop is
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
  using V = __m128i;
  using F = __m128;
  static constexpr int kLanes = 1;
  static constexpr int kBytes = 16;
  static inline F set1_f32(float x) { return _mm_set1_ps(x); }
  static inline V unpacklo_u64(V a, V b) { return _mm_unpacklo_epi64(a, b); }
  static inline F cvt_i32_f32(V x) { return _mm_cvtepi32_ps(x); }
  static inline V cvtt_f32_i32(F x) { return _mm_cvttps_epi32(x); }  // NaN, out of range: INT32_MIN
  static inline F mul_f32(F a, F b) { return _mm_mul_ps(a, b); }
  static inline F add_f32(F a, F b) { return _mm_add_ps(a, b); }
  static inline F min_f32(F a, F b) { return _mm_min_ps(a, b); }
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
  static inline V max16(V a, V b) { return _mm_max_epi16(a, b); }    // signed
  static inline V min16(V a, V b) { return _mm_min_epi16(a, b); }    // signed
  static inline V avg_u16(V a, V b) { return _mm_avg_epu16(a, b); }  // (a + b + 1) >> 1
  static inline V mullo16(V a, V b) { return _mm_mullo_epi16(a, b); }
  static inline V madd16(V a, V b) { return _mm_madd_epi16(a, b); }          // pmaddwd
  static inline V unpacklo16(V a, V b) { return _mm_unpacklo_epi16(a, b); }  // in-lane
  static inline V unpackhi16(V a, V b) { return _mm_unpackhi_epi16(a, b); }  // in-lane
  static inline V packs32(V a, V b) { return _mm_packs_epi32(a, b); }        // undoes zext_lo/hi16
  static inline V packus16(V a, V b) { return _mm_packus_epi16(a, b); }      // in-lane
  static inline V shuffle8(V x, V s) { return _mm_shuffle_epi8(x, s); }      // pshufb, in-lane
  static inline V loada(const void* p) { return _mm_load_si128(static_cast<const V*>(p)); }
  static inline void storea(void* p, V v) { _mm_store_si128(static_cast<V*>(p), v); }
  static inline V add32(V a, V b) { return _mm_add_epi32(a, b); }
  static inline V sub32(V a, V b) { return _mm_sub_epi32(a, b); }
  static inline V mulhi_u16(V a, V b) { return _mm_mulhi_epu16(a, b); }
  static inline V abs16(V a) { return _mm_abs_epi16(a); }
};

struct Simd : Core {
  // (core: struct Core above)

  // ---- split (kernels/common/split_kernel.h) ----
  // Generic names (core candidates): V = 16 integer bytes, F = 4 floats, M = a byte mask
  // (here a vector whose bytes are all ones or zero). One 128-bit lane.
  using M = __m128i;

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
    return unpacklo_u64(shuffle8(a, shuf_y), shuffle8(b, shuf_y));
  }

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
  // Used by kernels/common/hcl_kernel.h. 16-bit lanes unless the name says otherwise; only
  // SSE2/SSSE3 instructions (no pblendvb, pmulld, packusdw, roundps): selects are and/andnot/or.
  using M16 = __m128i;    // a 16-bit-lane mask (all ones / zero per lane)
  using Count = __m128i;  // a shift count (low 64 bits)
  static inline V zext_lo16(V x) { return _mm_unpacklo_epi16(x, _mm_setzero_si128()); }
  static inline V zext_hi16(V x) { return _mm_unpackhi_epi16(x, _mm_setzero_si128()); }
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
  // The CNS primitives (struct Cns, so its generic names stay inside the family until they are
  // hoisted into core). V: 8 pixels of 16 bits, or 4 lanes of 32 bits; F: 4 floats. The
  // exact-rounding scheme is J = 8 (kernels/common/cns.h): u_x and u_y share one 32-bit lane as
  // u_x + u_y * 2^16, the candidate m in bytes 1 and 3 (Cand); no SSE4.1 (no pmulld, no blend).
  struct Cns : Core {
    static constexpr int kPixels = 8;  // pixels per block (one V of 16-bit lanes)
    static constexpr int kJ = 8;       // fraction bits of the g scheme (cns_math::G<8>)
    struct Cand {                      // u_x + u_y * 2^16 per pixel of one half block
      V z;
    };

    // 8 bytes at p, zero-extended to 16 bits.
    static V load_u8(const uint8_t* p) {
      return _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const V*>(p)), _mm_setzero_si128());
    }
    // 16-byte aligned (the row ring's 32-bit sums; movdqa: no split-load risk on the Atom)
    static V shl4_32(V a) { return _mm_slli_epi32(a, 4); }

    // kScale / sqrt(max(v, 1) if kZero else v) approximately: rsqrtps (relative error <= 1.5 *
    // 2^-12 on every x86 CPU), one Newton step without its 1/2 (folded into kScale), in the
    // operation order of the proof in cns.h: y0 * scale * (3 - x * y0 * y0).
    template <bool kZero>
    static F rsqrt_scaled(V v, float scale) {
      F x = _mm_cvtepi32_ps(v);
      if (kZero) x = _mm_max_ps(x, _mm_set1_ps(1.0f));
      const F y0 = _mm_rsqrt_ps(x);
      const F e = _mm_sub_ps(_mm_set1_ps(3.0f), _mm_mul_ps(_mm_mul_ps(x, y0), y0));
      return _mm_mul_ps(_mm_mul_ps(y0, _mm_set1_ps(scale)), e);
    }
    // The lane (|sx| | |sy| << 16) of a pixel, times f, rounded by the magic adds of cns.h
    // (G = cns_math::G<8>) to u_x + u_y * 2^16 (u = round(2^22 |s| f) + 128 in 16 bits each, no
    // conversion, no pack).
    template <class G>
    static Cand candidates(V a, F f) {
      const F x = _mm_cvtepi32_ps(_mm_and_si128(a, _mm_set1_epi32(0xFFFF)));
      const F y = _mm_cvtepi32_ps(_mm_andnot_si128(_mm_set1_epi32(0xFFFF), a));  // |sy| 2^16
      const V ux = _mm_castps_si128(_mm_add_ps(_mm_mul_ps(x, f), _mm_set1_ps(G::kMagic)));
      const V uy = _mm_castps_si128(_mm_add_ps(_mm_mul_ps(y, f), _mm_set1_ps(G::kMagicY)));
      return {_mm_add_epi32(ux, _mm_slli_epi32(uy, 16))};
    }
    // Non-zero iff the fraction byte (bytes 0 and 2 of each lane) of some u of the block is 0.
    static int any_frac_zero(const Cand& lo, const Cand& hi) {
      const V z = _mm_cmpeq_epi8(_mm_min_epu8(lo.z, hi.z), _mm_setzero_si128());
      return _mm_movemask_epi8(z) & 0x5555;
    }
    // (a * b) mod 2^32 for 32-bit lanes a (any) and b < 2^16 given as b16 = b in both 16-bit
    // halves of each lane: a = ah*2^16 + al, a*b = al*b + (ah*b mod 2^16)*2^16 (mod 2^32);
    // pmullw gives lo(al*b) and lo(ah*b) in place, pmulhuw gives hi(al*b), 16 bits up.
    static V mul_lo32_u16(V a, V b16) {
      return _mm_add_epi32(_mm_mullo_epi16(a, b16), _mm_slli_epi32(_mm_mulhi_epu16(a, b16), 16));
    }
    // The candidates of one half block with m - 1 where u's fraction is 0 and (2m-1)^2 V >
    // 131072 s^2 (exact; see cns.h). q: the (sx, sy) lanes, v: V, same layout. Rare.
    static Cand correct(const Cand& c, V q, V v) {
      const V zero = _mm_setzero_si128(), lo16 = _mm_set1_epi32(0xFFFF);
      const V m = _mm_srli_epi16(c.z, 8);  // m_x, m_y in the 16-bit halves
      const V d = _mm_sub_epi16(_mm_add_epi16(m, m), _mm_set1_epi16(1));
      const V d2 = _mm_mullo_epi16(d, d);  // (2m-1)^2 <= 255^2 < 2^16: exact as unsigned
      // (2m-1)^2 of x, of y, in both halves of the lane (what mul_lo32_u16 takes)
      const V d2x = _mm_shufflehi_epi16(_mm_shufflelo_epi16(d2, 0xA0), 0xA0);
      const V d2y = _mm_shufflehi_epi16(_mm_shufflelo_epi16(d2, 0xF5), 0xF5);
      // 131072 s^2 mod 2^32 = ((2 s^2) mod 2^16) * 2^16
      const V s2 = _mm_slli_epi16(_mm_mullo_epi16(q, q), 1);
      const V rx = _mm_sub_epi32(_mm_slli_epi32(s2, 16), mul_lo32_u16(v, d2x));
      const V ry = _mm_sub_epi32(_mm_andnot_si128(lo16, s2), mul_lo32_u16(v, d2y));
      const V ax = _mm_cmpeq_epi32(_mm_slli_epi32(c.z, 24), zero);  // fraction bytes 0
      const V ay = _mm_cmpeq_epi32(_mm_and_si128(c.z, _mm_set1_epi32(0xFF0000)), zero);
      const V dx = _mm_and_si128(_mm_and_si128(_mm_srai_epi32(rx, 31), ax), _mm_set1_epi32(0x100));
      const V dy =
          _mm_and_si128(_mm_and_si128(_mm_srai_epi32(ry, 31), ay), _mm_set1_epi32(0x1000000));
      return {_mm_sub_epi32(c.z, _mm_or_si128(dx, dy))};
    }
    // m = 0 where V = 0 (g = 0 there).
    static Cand zero_where_v0(const Cand& c, V v) {
      return {_mm_andnot_si128(_mm_cmpeq_epi32(v, _mm_setzero_si128()), c.z)};
    }
    // 16 output bytes (gx + 128, gy + 128) in pixel order from the candidates (m in bytes 1 and
    // 3) and the (sx, sy) lanes q of the same layout: packs restores pixel order, its signed
    // saturation is min(m, 127), psignb gives the signs of s.
    static void store_pairs(uint8_t* out, const Cand& lo, const Cand& hi, V qlo, V qhi) {
      const V m = _mm_packs_epi16(_mm_srli_epi16(lo.z, 8), _mm_srli_epi16(hi.z, 8));
      const V g = _mm_sign_epi8(m, _mm_packs_epi16(qlo, qhi));
      _mm_storeu_si128(reinterpret_cast<V*>(out), _mm_xor_si128(g, _mm_set1_epi8(-128)));
    }
    // 8 int32 in pixel order at p as the (lo, hi) halves of a block.
    static void load_v32(const int32_t* p, V* lo, V* hi) {
      *lo = loadu(p);
      *hi = loadu(p + 4);
    }
  };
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
    const uint32_t pair =
        static_cast<uint32_t>(nx & 0xFF) | (static_cast<uint32_t>(ny & 0xFF) << 8);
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
