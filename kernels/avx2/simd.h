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

// The primitive layer of this ISA (32-byte vectors): every kernel's block math and row loop is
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
  using V = __m256i;
  using F = __m256;
  static constexpr int kLanes = 2;
  static constexpr int kBytes = 32;
  static inline F set1_f32(float x) { return _mm256_set1_ps(x); }
  static inline V unpacklo_u64(V a, V b) { return _mm256_unpacklo_epi64(a, b); }  // per lane
  static inline F cvt_i32_f32(V x) { return _mm256_cvtepi32_ps(x); }
  static inline V cvtt_f32_i32(F x) {
    return _mm256_cvttps_epi32(x);
  }  // NaN, out of range: INT32_MIN
  static inline F mul_f32(F a, F b) { return _mm256_mul_ps(a, b); }
  static inline F add_f32(F a, F b) { return _mm256_add_ps(a, b); }
  static inline F min_f32(F a, F b) { return _mm256_min_ps(a, b); }
  static inline V zero() { return _mm256_setzero_si256(); }
  static inline V set1_8(uint8_t x) { return _mm256_set1_epi8(static_cast<char>(x)); }
  static inline V set1_16(int16_t x) { return _mm256_set1_epi16(x); }
  static inline V set1_32(int32_t x) { return _mm256_set1_epi32(x); }
  static inline V loadu(const void* p) { return _mm256_loadu_si256(static_cast<const V*>(p)); }
  static inline void storeu(void* p, V x) { _mm256_storeu_si256(static_cast<V*>(p), x); }
  static inline V and_(V a, V b) { return _mm256_and_si256(a, b); }
  static inline V or_(V a, V b) { return _mm256_or_si256(a, b); }
  static inline V add16(V a, V b) { return _mm256_add_epi16(a, b); }
  static inline V sub16(V a, V b) { return _mm256_sub_epi16(a, b); }
  static inline V sub8(V a, V b) { return _mm256_sub_epi8(a, b); }
  static inline V subs_u8(V a, V b) { return _mm256_subs_epu8(a, b); }  // unsigned saturating
  static inline V max16(V a, V b) { return _mm256_max_epi16(a, b); }    // signed
  static inline V min16(V a, V b) { return _mm256_min_epi16(a, b); }    // signed
  static inline V avg_u16(V a, V b) { return _mm256_avg_epu16(a, b); }  // (a + b + 1) >> 1
  static inline V mullo16(V a, V b) { return _mm256_mullo_epi16(a, b); }
  static inline V madd16(V a, V b) { return _mm256_madd_epi16(a, b); }          // vpmaddwd
  static inline V unpacklo16(V a, V b) { return _mm256_unpacklo_epi16(a, b); }  // in-lane
  static inline V unpackhi16(V a, V b) { return _mm256_unpackhi_epi16(a, b); }  // in-lane
  static inline V packs32(V a, V b) { return _mm256_packs_epi32(a, b); }    // undoes zext_lo/hi16
  static inline V packus16(V a, V b) { return _mm256_packus_epi16(a, b); }  // in-lane
  static inline V shuffle8(V x, V s) { return _mm256_shuffle_epi8(x, s); }  // vpshufb, in-lane
  static inline V loada(const void* p) { return _mm256_load_si256(static_cast<const V*>(p)); }
  static inline void storea(void* p, V v) { _mm256_store_si256(static_cast<V*>(p), v); }
  static inline V add32(V a, V b) { return _mm256_add_epi32(a, b); }
  static inline V sub32(V a, V b) { return _mm256_sub_epi32(a, b); }
  static inline V mulhi_u16(V a, V b) { return _mm256_mulhi_epu16(a, b); }
  static inline V abs16(V a) { return _mm256_abs_epi16(a); }
};

struct Simd : Core {
  // (core: struct Core above)

  // ---- split (kernels/common/split_kernel.h) ----
  // Generic names (core candidates): V = 32 integer bytes, F = 8 floats, M = a byte mask
  // (here a vector whose bytes are all ones or zero). Two 128-bit lanes.
  using M = __m256i;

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
    return unpacklo_u64(shuffle8(a, shuf_y), shuffle8(b, shuf_y));
  }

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
  // Used by kernels/common/hcl_kernel.h. 16-bit lanes unless the name says otherwise (no FMA:
  // the file is built with -mavx2 -mno-fma). Float is used for exactly two things, each proven
  // exact below and checked on all 2^24 colours.
  using M16 = __m256i;    // a 16-bit-lane mask (all ones / zero per lane)
  using Count = __m128i;  // a shift count (low 64 bits)
  static inline V zext_lo16(V x) { return _mm256_unpacklo_epi16(x, _mm256_setzero_si256()); }
  static inline V zext_hi16(V x) { return _mm256_unpackhi_epi16(x, _mm256_setzero_si256()); }
  static inline Count count(int32_t n) { return _mm_cvtsi32_si128(n); }
  static inline V srl16(V x, Count n) { return _mm256_srl_epi16(x, n); }
  static inline V sll16(V x, Count n) { return _mm256_sll_epi16(x, n); }
  static inline V srl32(V x, Count n) { return _mm256_srl_epi32(x, n); }
  static inline M16 eq16(V a, V b) { return _mm256_cmpeq_epi16(a, b); }
  static inline M16 lt0_16(V x) { return _mm256_cmpgt_epi16(_mm256_setzero_si256(), x); }
  static inline M16 andnot_m16(M16 a, M16 b) { return _mm256_andnot_si256(a, b); }  // ~a & b
  static inline V select16(M16 m, V yes, V no) { return _mm256_blendv_epi8(no, yes, m); }
  static inline V add16_where(M16 m, V a, V b) {
    return _mm256_add_epi16(a, _mm256_and_si256(m, b));
  }
  // Per byte: miss == 0 ? yes : no.
  static inline V select8_where_zero(V miss, V yes, V no) {
    return _mm256_blendv_epi8(no, yes, _mm256_cmpeq_epi8(miss, _mm256_setzero_si256()));
  }
  // round(sqrt(a)) for 32-bit a in [0, 65025]: the float root is correctly rounded and a root
  // of an integer is >= 1/2048 away from a half-integer, far more than float's error below 256.
  static inline V round_sqrt32(V a) {
    const __m256 s = _mm256_sqrt_ps(_mm256_cvtepi32_ps(a));
    return _mm256_cvttps_epi32(_mm256_add_ps(s, _mm256_set1_ps(0.5f)));
  }
  // floor(n / m) for 32-bit 0 <= n < 2^19, 1 <= m <= 1530: the float quotient is correctly
  // rounded (error < 2^-15, the quotient is at most 256) and a non-integer quotient is >= 1/m
  // below the next integer, so truncation is exact.
  static inline V floor_div32(V n, V m) {
    return _mm256_cvttps_epi32(_mm256_div_ps(_mm256_cvtepi32_ps(n), _mm256_cvtepi32_ps(m)));
  }
  // packus16(h0, h1) of the build's halves leaves the 8-byte groups as [0, 2 | 1, 3]: one
  // permute of the class bytes restores cell order.
  static inline V cell_order(V x) { return _mm256_permute4x64_epi64(x, 0xD8); }
  // A 16-byte pattern into every 128-bit lane.
  static inline V broadcast_lane(const uint8_t* p) {
    return _mm256_broadcastsi128_si256(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
  }
  // Apply stores its indices and reads the cells with scalar loads (no gathers: measured
  // slower, see hcl.cc).
  static constexpr bool kGatherCells = false;
  // The 16 indices of hcl_indices (i0: pixels 0-3 | 8-11, i1: 4-7 | 12-15) to idx in pixel
  // order, as 128-bit halves (measured faster than 256-bit stores read back 32 bits at a time).
  static inline void store_indices(uint32_t* idx, V i0, V i1) {
    __m128i* q = reinterpret_cast<__m128i*>(idx);
    _mm_storeu_si128(q + 0, _mm256_castsi256_si128(i0));
    _mm_storeu_si128(q + 1, _mm256_castsi256_si128(i1));
    _mm_storeu_si128(q + 2, _mm256_extracti128_si256(i0, 1));
    _mm_storeu_si128(q + 3, _mm256_extracti128_si256(i1, 1));
  }
  // (end hcl)

  // ---- cns (kernels/common/cns_kernel.h) ----
  // The CNS primitives (struct Cns, so its generic names stay inside the family until they are
  // hoisted into core). V: 16 pixels of 16 bits in order, or 8 lanes of 32 bits; a block's
  // 32-bit halves come in the in-lane order unpacklo/unpackhi give (lo: pixels 0-3 and 8-11,
  // hi: 4-7 and 12-15), which packs restores. The exact-rounding scheme is J = 11
  // (kernels/common/cns.h): m_x | m_y << 16 per lane, the fractions apart (Cand).
  struct Cns : Core {
    static constexpr int kPixels = 16;  // pixels per block (one V of 16-bit lanes)
    static constexpr int kJ = 11;       // fraction bits of the g scheme (cns_math::G<11>)
    struct Cand {  // one half block: m_x | m_y << 16; low halves frac_x, frac_y << 5
      V m, fx, fy;
    };

    // 16 bytes at p, zero-extended to 16 bits.
    static V load_u8(const uint8_t* p) {
      return _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
    }
    static V shl4_32(V a) { return _mm256_slli_epi32(a, 4); }

    // kScale / sqrt(max(v, 1) if kZero else v) approximately: vrsqrtps (relative error <= 1.5 *
    // 2^-12), one Newton step without its 1/2 (folded into kScale), in the operation order of
    // the proof in cns.h: y0 * scale * (3 - x * y0 * y0). No FMA (-mno-fma).
    template <bool kZero>
    static F rsqrt_scaled(V v, float scale) {
      F x = _mm256_cvtepi32_ps(v);
      if (kZero) x = _mm256_max_ps(x, _mm256_set1_ps(1.0f));
      const F y0 = _mm256_rsqrt_ps(x);
      const F e = _mm256_sub_ps(_mm256_set1_ps(3.0f), _mm256_mul_ps(_mm256_mul_ps(x, y0), y0));
      return _mm256_mul_ps(_mm256_mul_ps(y0, _mm256_set1_ps(scale)), e);
    }
    // The lane (|sx| | |sy| << 16) of a pixel times f, rounded by the magic adds of cns.h
    // (G = cns_math::G<11>; no conversion back, no pack): m_x | m_y << 16, the low half frac_x,
    // the low half frac_y << 5 (the high halves of fx, fy are not fractions).
    template <class G>
    static Cand candidates(V a, F f) {
      const F x = _mm256_cvtepi32_ps(_mm256_and_si256(a, _mm256_set1_epi32(0xFFFF)));
      const F y = _mm256_cvtepi32_ps(_mm256_andnot_si256(_mm256_set1_epi32(0xFFFF), a));
      const V ux =
          _mm256_castps_si256(_mm256_add_ps(_mm256_mul_ps(x, f), _mm256_set1_ps(G::kMagic)));
      const V uy =
          _mm256_castps_si256(_mm256_add_ps(_mm256_mul_ps(y, f), _mm256_set1_ps(G::kMagicY)));
      Cand c;
      c.fy = _mm256_slli_epi32(uy, 16 - G::kJ);
      c.fx = _mm256_and_si256(ux, _mm256_set1_epi32(G::kFracMask));
      c.m = _mm256_blend_epi16(_mm256_srli_epi32(ux, G::kJ), c.fy, 0xAA);
      return c;
    }
    // Non-zero iff some fraction of the block (low halves of fx, fy) is 0.
    static int any_frac_zero(const Cand& lo, const Cand& hi) {
      const V mn = _mm256_min_epu16(_mm256_min_epu16(lo.fx, lo.fy), _mm256_min_epu16(hi.fx, hi.fy));
      return _mm256_movemask_epi8(_mm256_cmpeq_epi16(mn, _mm256_setzero_si256())) & 0x33333333;
    }
    // m of one half block minus 1 where the fraction is 0 and (2m-1)^2 V > 131072 s^2 (exact;
    // see cns.h). q: the (sx, sy) lanes, v: V, same layout. Rare.
    static Cand correct(const Cand& c, V q, V v) {
      const V lo16 = _mm256_set1_epi32(0xFFFF);
      const V d = _mm256_sub_epi16(_mm256_add_epi16(c.m, c.m), _mm256_set1_epi16(1));
      const V d2 = _mm256_mullo_epi16(d, d);  // (2m-1)^2 <= 255^2 < 2^16: exact as unsigned
      // 131072 s^2 mod 2^32 = ((2 s^2) mod 2^16) * 2^16; vpmulld keeps the low 32 bits of
      // (2m-1)^2 V
      const V s2 = _mm256_slli_epi16(_mm256_mullo_epi16(q, q), 1);
      const V rx = _mm256_sub_epi32(_mm256_slli_epi32(s2, 16),
                                    _mm256_mullo_epi32(v, _mm256_and_si256(d2, lo16)));
      const V ry = _mm256_sub_epi32(_mm256_andnot_si256(lo16, s2),
                                    _mm256_mullo_epi32(v, _mm256_srli_epi32(d2, 16)));
      // R < 0 as 1 in the half of its m, where the fraction is 0
      const V below =
          _mm256_blend_epi16(_mm256_srli_epi32(rx, 31), _mm256_srli_epi32(ry, 15), 0xAA);
      const V zero = _mm256_setzero_si256();
      const V amb = _mm256_blend_epi16(_mm256_cmpeq_epi16(c.fx, zero),
                                       _mm256_slli_epi32(_mm256_cmpeq_epi16(c.fy, zero), 16), 0xAA);
      return {_mm256_sub_epi16(c.m, _mm256_and_si256(below, amb)), c.fx, c.fy};
    }
    // m = 0 where V = 0 (g = 0 there).
    static Cand zero_where_v0(const Cand& c, V v) {
      return {_mm256_andnot_si256(_mm256_cmpeq_epi32(v, _mm256_setzero_si256()), c.m), c.fx, c.fy};
    }
    // 32 output bytes (gx + 128, gy + 128) in pixel order from m and the (sx, sy) lanes q of the
    // same layout: the in-lane packs of the lo and hi halves restore pixel order, their signed
    // saturation is min(m, 127), vpsignb gives the signs of s.
    static void store_pairs(uint8_t* out, const Cand& lo, const Cand& hi, V qlo, V qhi) {
      const V g = _mm256_sign_epi8(_mm256_packs_epi16(lo.m, hi.m), _mm256_packs_epi16(qlo, qhi));
      _mm256_storeu_si256(reinterpret_cast<V*>(out), _mm256_xor_si256(g, _mm256_set1_epi8(-128)));
    }
    // 16 int32 in pixel order at p as the (lo, hi) halves of a block (lo: 0-3 and 8-11).
    static void load_v32(const int32_t* p, V* lo, V* hi) {
      const V v0 = loadu(p), v1 = loadu(p + 8);
      *lo = _mm256_permute2x128_si256(v0, v1, 0x20);
      *hi = _mm256_permute2x128_si256(v0, v1, 0x31);
    }
  };
  // (end cns)

  // ---- histogram (kernels/common/histogram_kernel.h) ----
  // Used by kernels/common/histogram_kernel.h.
  // The 32 bytes at p as four 64-bit words in memory order: two 16-byte loads, vmovq /
  // vpextrq of each (one 32-byte load split with vextracti128 measured ~8 % slower here).
  static inline void words32(const uint8_t* p, uint64_t q[4]) {
    const __m128i v0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
    const __m128i v1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 16));
    q[0] = static_cast<uint64_t>(_mm_cvtsi128_si64(v0));
    q[1] = static_cast<uint64_t>(_mm_extract_epi64(v0, 1));
    q[2] = static_cast<uint64_t>(_mm_cvtsi128_si64(v1));
    q[3] = static_cast<uint64_t>(_mm_extract_epi64(v1, 1));
  }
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
    const uint32_t pair =
        static_cast<uint32_t>(nx & 0xFF) | (static_cast<uint32_t>(ny & 0xFF) << 8);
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
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out),
                        _mm256_cvtepu16_epi32(_mm256_castsi256_si128(s)));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + 8),
                        _mm256_cvtepu16_epi32(_mm256_extracti128_si256(s, 1)));
  }
  // (end ball fit)
};
}  // namespace avx2
}  // namespace rvk

#endif  // RVK_KERNELS_AVX2_SIMD_H
