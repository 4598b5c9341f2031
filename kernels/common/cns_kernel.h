// The CNS rows kernel of the x86 SIMD paths (SSSE3, AVX2, AVX-512), written once as templates
// over an ISA's primitive struct S (kernels/<isa>/simd.h, its `Cns` section, used as
// typename S::Cns). Each ISA file instantiates it: `cns_row`, `cns_rows` and `cns_g_values` are
// one-line definitions there.
//
// Row loop. Horizontal filters first, once per input row: for each column x of a chunk,
// a = (1 2 1) I, d = (-1 0 1) I and q = (1 2 1) I^2 (32 bits) of that row, kept for the last
// three input rows in a ring of stack buffers; an output row then only combines the three rows'
// values vertically at the same column:
//   sx = d(y-1) + 2 d(y) + d(y+1),  sy = a(y+1) - a(y-1),  S1 = a(y-1) + 2 a(y) + a(y+1),
//   S2 = q(y-1) + 2 q(y) + q(y+1),  V = 16 S2 - S1^2 + bias
// (every input row's horizontal work is done once, not three times), and g goes through g_pair.
// A frame call walks vertical strips of kSimdChunk columns, all rows of a strip in turn. The
// last partial block of input columns is staged through the stack (zero padded), the last
// partial block of outputs likewise (exactly the needed bytes copied out).
//
// Ranges (exact in the lanes used): |d| <= 255, a <= 1020 and |sx|, |sy| <= 1020, S1 <= 4080
// (16 bits); q <= 4 * 255^2, S2 <= 16 * 255^2 and S1^2 < 2^24, V < 2^25 (32 bits, cns.h).
//
// g. The float candidate + exact correction of kernels/common/cns.h, with the ISA's J
// (S::Cns::kJ: 8 on SSSE3, whose lane layout shares one 32-bit lane between u_x and u_y and
// needs no SSE4.1; 11 on AVX2 and AVX-512, whose blends and vpmulld / opmasks keep m and the
// fractions apart). The candidate layout and the correction are the ISA's documented primitives
// (candidates, any_frac_zero, correct, zero_where_v0, store_pairs), so each proof's operation
// order stays where it is stated; the order of the steps is written once here.
//
// NEON does not use this header (kernels/neon/cns.cc keeps its per-row kernel): its block of 16
// pixels keeps its 32-bit values in four q registers, not the (lo, hi) pair of unpacklo/hi
// halves that the x86 packs put back in order, its g rounds by a truncating float->int
// conversion and corrects in 64 bits (kernels/neon/simd_cns.h), and vst2q interleaves the
// outputs; its primitives would share no block shape with S::Cns.
//
// Everything here is a template over S (whose name is per ISA namespace), so no symbol is
// shared between objects compiled with different ISA flags.
#ifndef RVK_KERNELS_COMMON_CNS_KERNEL_H
#define RVK_KERNELS_COMMON_CNS_KERNEL_H

#include <cstdint>
#include <cstring>

#include "kernels/common/cns.h"

// The per-block steps are forced inline into the row loop (GCC left AVX-512's vertical<false>
// out of line otherwise: a call and spills per block).
#if defined(__GNUC__)
#define RVK_CNS_INLINE inline __attribute__((always_inline))
#else
#define RVK_CNS_INLINE inline
#endif

namespace rvk {
namespace cns_kernel {

template <class S>
struct Kernel {
  using P = typename S::Cns;
  using V = typename P::V;
  using F = typename P::F;
  using Cand = typename P::Cand;
  using G = cns_math::G<P::kJ>;
  static constexpr int32_t kPixels = P::kPixels;
  static constexpr int32_t kChunk = cns_math::kSimdChunk;
  static_assert(kChunk % kPixels == 0, "chunks are whole blocks");

  // A 32-bit quantity of one block: the (lo, hi) halves unpacklo16 / unpackhi16 give.
  struct V32 {
    V lo, hi;
  };

  // (x, y) pairs per pixel, one 32-bit lane each (V32 layout).
  static V32 interleave(V x, V y) { return {P::unpacklo16(x, y), P::unpackhi16(x, y)}; }
  // x*x + y*y per pixel, 32-bit (|x|, |y| < 2^15), by pmaddwd of the interleaved pairs.
  static V32 sum_sq(V x, V y) {
    const V32 p = interleave(x, y);
    return {P::madd16(p.lo, p.lo), P::madd16(p.hi, p.hi)};
  }
  static V32 add32(const V32& a, const V32& b) {
    return {P::add32(a.lo, b.lo), P::add32(a.hi, b.hi)};
  }
  static V32 sub32(const V32& a, const V32& b) {
    return {P::sub32(a.lo, b.lo), P::sub32(a.hi, b.hi)};
  }
  static V32 twice32(const V32& a) { return {P::add32(a.lo, a.lo), P::add32(a.hi, a.hi)}; }
  static V32 shl4_32(const V32& a) { return {P::shl4_32(a.lo), P::shl4_32(a.hi)}; }
  // x^2 per pixel as 32 bits, x unsigned 16-bit: low and high product halves interleaved.
  static V32 square_u16(V x) { return interleave(P::mullo16(x, x), P::mulhi_u16(x, x)); }
  static V twice(V a) { return P::add16(a, a); }
  // A V32 at p (lo, then hi; aligned to the vector) and back.
  static V32 load32(const int32_t* p) { return {P::loada(p), P::loada(p + kPixels / 2)}; }
  static void store32(int32_t* p, const V32& v) {
    P::storea(p, v.lo);
    P::storea(p + kPixels / 2, v.hi);
  }

  // g(sx, V), g(sy, V) of SPEC §3 for one block, exactly (scheme and proof in cns.h), as the
  // 2 kPixels output bytes at out. q: the (sx, sy) lanes. kZero: V may be 0 (min_contrast 0;
  // clamped to 1 for the float, masked at the end). kFix = false: no correction, returns non-zero
  // iff it was needed (rare: t + 1/2 within 2^-(J+1) of an integer; the caller then runs the
  // block again with kFix = true, so the common path carries no correction code).
  template <bool kZero, bool kFix>
  RVK_CNS_INLINE static int g_pair(const V32& q, const V32& v, uint8_t* out) {
    const F flo = P::template rsqrt_scaled<kZero>(v.lo, G::kRScale);
    const F fhi = P::template rsqrt_scaled<kZero>(v.hi, G::kRScale);
    Cand lo = P::template candidates<G>(P::abs16(q.lo), flo);
    Cand hi = P::template candidates<G>(P::abs16(q.hi), fhi);
    const int ambiguous = kFix ? 0 : P::any_frac_zero(lo, hi);
    if (kFix) {
      lo = P::correct(lo, q.lo, v.lo);
      hi = P::correct(hi, q.hi, v.hi);
    }
    if (kZero) {  // V = 0: g = 0 (m = 0)
      lo = P::zero_where_v0(lo, v.lo);
      hi = P::zero_where_v0(hi, v.hi);
    }
    P::store_pairs(out, lo, hi, q.lo, q.hi);
    return ambiguous;
  }

  // The horizontal filters of one input row over one chunk, block b at [b * kPixels, ...); q in
  // the V32 layout of each block (lo half, then hi half).
  struct HRow {
    alignas(64) int16_t a[kChunk];
    alignas(64) int16_t d[kChunk];
    alignas(64) int32_t q[kChunk];
  };

  // Input pixels x .. x + kPixels - 1 of one row r (bytes r[x-1 .. x+kPixels] are read): the
  // horizontal filters into block j of h.
  RVK_CNS_INLINE static void horizontal(const uint8_t* r, HRow* h, int32_t j) {
    const V l = P::load_u8(r - 1), c = P::load_u8(r), rt = P::load_u8(r + 1);
    P::storeu(h->a + j, P::add16(P::add16(l, rt), twice(c)));
    P::storeu(h->d + j, P::sub16(rt, l));
    store32(h->q + j, add32(sum_sq(l, c), sum_sq(c, rt)));
  }

  // Block j of the chunk's input columns for row r, x the block's first column: straight from
  // the row when its bytes [x-1, x+kPixels] lie inside [.., end), else staged (zero padded).
  static void horizontal_block(const uint8_t* r, int32_t x, int32_t end, HRow* h, int32_t j) {
    if (x + kPixels < end) return horizontal(r + x, h, j);
    uint8_t in[kPixels + 2] = {};
    if (end > x - 1) std::memcpy(in, r + x - 1, static_cast<size_t>(end - (x - 1)));
    horizontal(in + 1, h, j);
  }

  // Output block j of a row from the filters of rows y-1 (u) and y (m) and the input bytes of
  // row y+1 (at r, as for horizontal), whose filters go to w on the way; writes 2 kPixels bytes
  // at out.
  template <bool kZero>
  RVK_CNS_INLINE static void vertical(const HRow& u, const HRow& m, const uint8_t* r, HRow* w,
                                      int32_t j, int32_t bias, uint8_t* out) {
    const V l = P::load_u8(r - 1), c = P::load_u8(r), rt = P::load_u8(r + 1);
    const V aw = P::add16(P::add16(l, rt), twice(c)), dw = P::sub16(rt, l);
    const V32 qw = add32(sum_sq(l, c), sum_sq(c, rt));
    P::storeu(w->a + j, aw);
    P::storeu(w->d + j, dw);
    store32(w->q + j, qw);
    const V au = P::loadu(u.a + j);
    const V sx = P::add16(P::add16(P::loadu(u.d + j), dw), twice(P::loadu(m.d + j)));
    const V sy = P::sub16(aw, au);
    const V s1 = P::add16(P::add16(au, aw), twice(P::loadu(m.a + j)));
    const V32 s2 = add32(add32(load32(u.q + j), qw), twice32(load32(m.q + j)));
    const V32 v0 = sub32(shl4_32(s2), square_u16(s1));
    const V kb = P::set1_32(bias);
    const V32 v = {P::add32(v0.lo, kb), P::add32(v0.hi, kb)};
    const V32 q = interleave(sx, sy);
    if (__builtin_expect(g_pair<kZero, false>(q, v, out) != 0, 0))
      g_pair<kZero, true>(q, v, out);  // rare: again, corrected
  }

  // Output rows y0 .. y1-1, pixels [x0, x1), of the frame whose input row y is row(y) and whose
  // output row y starts at out(y) (pixel 0). Reads bytes [x0-1, max(x1+1, read_end)) of input
  // rows y0-1 .. y1.
  template <bool kZero, class RowIn, class RowOut>
  static void rows(RowIn row, RowOut out, int32_t y0, int32_t y1, int32_t x0, int32_t x1,
                   int32_t bias, int32_t read_end) {
    HRow ring[3];
    const int32_t end = read_end > x1 + 1 ? read_end : x1 + 1;  // readable bytes of each row
    for (int32_t xc = x0; xc < x1; xc += kChunk) {
      const int32_t n = x1 - xc < kChunk ? x1 - xc : kChunk;
      auto fill = [&](int32_t y) {
        HRow* h = &ring[(y + 3) % 3];  // y >= -1
        const uint8_t* r = row(y);
        for (int32_t j = 0; j < n; j += kPixels) horizontal_block(r, xc + j, end, h, j);
      };
      fill(y0 - 1);
      fill(y0);
      // whole blocks whose input bytes [x-1, x+kPixels] the rows hold
      const int32_t direct = end - kPixels - xc > 0 ? end - kPixels - xc : 0;
      for (int32_t y = y0; y < y1; ++y) {
        const HRow &u = ring[(y + 2) % 3], &m = ring[y % 3];
        HRow* w = &ring[(y + 1) % 3];
        const uint8_t* r = row(y + 1) + xc;
        uint8_t* o = out(y) + 2 * static_cast<int64_t>(xc);
        int32_t j = 0;
        for (; n - j >= kPixels && j < direct; j += kPixels)
          vertical<kZero>(u, m, r + j, w, j, bias, o + 2 * j);
        for (; j < n; j += kPixels) {  // the rest staged through the stack (inputs zero padded)
          uint8_t in[kPixels + 2] = {}, tmp[2 * kPixels];
          const int32_t x = xc + j;
          const int32_t stop = end < x + kPixels + 1 ? end : x + kPixels + 1;
          std::memcpy(in, r + j - 1, static_cast<size_t>(stop - (x - 1)));
          vertical<kZero>(u, m, in + 1, w, j, bias, tmp);
          const int32_t k = n - j < kPixels ? n - j : kPixels;
          std::memcpy(o + 2 * j, tmp, 2 * static_cast<size_t>(k));
        }
      }
    }
  }

  // CnsRowFn: one output row from three input rows.
  static void row(const uint8_t* r0, const uint8_t* r1, const uint8_t* r2, int32_t x0, int32_t x1,
                  const CnsRowParams& p, uint8_t* dst) {
    const uint8_t* r[3] = {r0, r1, r2};
    auto in = [&r](int32_t y) { return r[y + 1]; };  // output row 0 of three input rows
    auto out = [dst](int32_t) { return dst; };
    if (p.bias == 0) rows<true>(in, out, 0, 1, x0, x1, p.bias, p.read_end);
    else rows<false>(in, out, 0, 1, x0, x1, p.bias, p.read_end);
  }

  // CnsRowsFn: output rows [y0, y1) of a frame.
  static void frame_rows(const uint8_t* src, int64_t src_stride, int32_t y0, int32_t y1, int32_t x0,
                         int32_t x1, const CnsRowParams& p, uint8_t* dst, int64_t dst_stride) {
    auto in = [src, src_stride](int32_t y) { return src + y * src_stride; };
    auto out = [dst, dst_stride](int32_t y) { return dst + y * dst_stride; };
    if (p.bias == 0) rows<true>(in, out, y0, y1, x0, x1, p.bias, p.read_end);
    else rows<false>(in, out, y0, y1, x0, x1, p.bias, p.read_end);
  }

  // The test hook: the row kernel's g_pair on (s, V) directly (as both sx and sy; gx is kept).
  // A last partial block (n is a multiple of 16, AVX-512's block 32) is staged, padded with
  // (s, V) = (0, 1).
  static void g_values(const int16_t* s, const int32_t* v, int32_t n, int8_t* g) {
    for (int32_t i = 0; i < n; i += kPixels) {
      const int32_t k = n - i < kPixels ? n - i : kPixels;
      alignas(64) int16_t sb[kPixels] = {};
      alignas(64) int32_t vb[kPixels];
      for (int32_t j = 0; j < kPixels; ++j) vb[j] = j < k ? v[i + j] : 1;
      std::memcpy(sb, s + i, sizeof(int16_t) * static_cast<size_t>(k));
      const V sv = P::loadu(sb);
      V32 vv;
      P::load_v32(vb, &vv.lo, &vv.hi);
      const V32 q = interleave(sv, sv);
      uint8_t out[2 * kPixels];
      if (g_pair<true, false>(q, vv, out)) g_pair<true, true>(q, vv, out);
      for (int32_t j = 0; j < k; ++j) g[i + j] = static_cast<int8_t>(out[2 * j] - 128);
    }
  }
};

}  // namespace cns_kernel
}  // namespace rvk

#undef RVK_CNS_INLINE

#endif  // RVK_KERNELS_COMMON_CNS_KERNEL_H
