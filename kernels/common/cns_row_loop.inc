// The CNS row loop of the SSSE3 and AVX2 paths, written once: column transforms of a chunk into a
// stack buffer, the horizontal filters and V per block, g through the ISA's g_pair, and the
// chunk's last partial blocks staged through the stack (inputs zero padded, outputs copied).
// Only the vector width and g_pair differ between the two ISAs.
//
// Included by kernels/{ssse3,avx2}/cns.cc inside namespace rvk::<isa>, after `using namespace
// cns_simd;`, so it compiles with that ISA's flags. Requires from the including file: <cstring>,
// kernels/common/cns.h, the cns_simd primitives (V16, V32, kPixels, load_u8, load16, store16,
// add, sub, twice, interleave, sum_sq, add32, twice32) and
//   template <bool kZero, bool kFix> int g_pair(const V32& q, const V32& v, uint8_t* out);
// (kFix = false returns non-zero iff the block needs the corrected rerun). Defines cns_row in the
// including namespace.

static_assert(cns_math::kSimdChunk % kPixels == 0, "chunks are whole blocks");

namespace {

// Column transforms v0 = u + 2m + d, v1 = d - u, v2 = u - 2m + d of one chunk (cns.h), column j
// of the buffer being input column (chunk start - 1 + j).
constexpr int32_t kCols = cns_math::kSimdChunk + kPixels;
struct Cols {
  int16_t v[3][kCols];
};

// Columns j .. j+kPixels-1 from kPixels bytes at u, m, d (the same columns of rows y-1, y, y+1).
inline void columns(const uint8_t* u, const uint8_t* m, const uint8_t* d, Cols* c, int32_t j) {
  const V16 a = load_u8(u), b = load_u8(m), e = load_u8(d);
  const V16 ae = add(a, e), b2 = twice(b);
  store16(c->v[0] + j, add(ae, b2));
  store16(c->v[1] + j, sub(e, a));
  store16(c->v[2] + j, sub(ae, b2));
}

// Output pixels i .. i+kPixels-1 of the chunk from buffer columns i .. i+kPixels+1; writes
// 2 kPixels bytes at out.
template <bool kZero, bool kFix>
inline int pixels(const Cols& c, int32_t i, int32_t bias, uint8_t* out) {
  // h0 = (1 2 1), h1 = (-1 0 1), h2 = (1 -2 1) across v0, v1, v2: p_ij = h_i(v_j)
  const int16_t *c0 = c.v[0] + i, *c1 = c.v[1] + i, *c2 = c.v[2] + i;
  const V16 l0 = load16(c0), m0 = load16(c0 + 1), r0 = load16(c0 + 2);
  const V16 l1 = load16(c1), m1 = load16(c1 + 1), r1 = load16(c1 + 2);
  const V16 l2 = load16(c2), m2 = load16(c2 + 1), r2 = load16(c2 + 2);
  const V16 sx = sub(r0, l0), p20 = sub(add(l0, r0), twice(m0));
  const V16 e1 = add(l1, r1), t1 = twice(m1);
  const V16 sy = add(e1, t1), p21 = sub(e1, t1), p11x2 = twice(sub(r1, l1));
  const V16 e2 = add(l2, r2), t2 = twice(m2);
  const V16 p02 = add(e2, t2), p22 = sub(e2, t2), p12 = sub(r2, l2);
  // V = 2 (sx^2 + sy^2 + p21^2 + p12^2) + p20^2 + p22^2 + p02^2 + (2 p11)^2 + bias; the
  // (sx, sy) pairs feed g too
  const V32 q = interleave(sx, sy);
  const V32 v = add32(add32(twice32(add32(sum_sq(q), sum_sq(p21, p12))),
                            add32(sum_sq(p20, p22), sum_sq(p02, p11x2))),
                      bias);
  return g_pair<kZero, kFix>(q, v, out);
}

template <bool kZero>
void row(const uint8_t* r0, const uint8_t* r1, const uint8_t* r2, int32_t x0, int32_t x1,
         int32_t bias, int32_t read_end, uint8_t* dst) {
  Cols c;
  for (int32_t xc = x0; xc < x1; xc += cns_math::kSimdChunk) {
    const int32_t n = x1 - xc < cns_math::kSimdChunk ? x1 - xc : cns_math::kSimdChunk;
    const int32_t need = (n + kPixels - 1) / kPixels * kPixels + 2;  // columns pixels() reads
    const int32_t avail = (read_end > x1 + 1 ? read_end : x1 + 1) - (xc - 1);  // readable columns
    const int32_t base = xc - 1;
    // whole blocks of columns where the row holds all their bytes, then the rest staged
    const int32_t direct = need < avail - kPixels + 1 ? need : avail - kPixels + 1;
    int32_t j = 0;
    for (; j < direct; j += kPixels) columns(r0 + base + j, r1 + base + j, r2 + base + j, &c, j);
    for (; j < need; j += kPixels) {  // the last partial block, through the stack (zero padded)
      uint8_t in[3][kPixels] = {};
      if (avail > j) {
        const size_t k = static_cast<size_t>(avail - j);
        std::memcpy(in[0], r0 + base + j, k);
        std::memcpy(in[1], r1 + base + j, k);
        std::memcpy(in[2], r2 + base + j, k);
      }
      columns(in[0], in[1], in[2], &c, j);
    }
    int32_t i = 0;
    for (; n - i >= kPixels; i += kPixels)
      if (__builtin_expect(pixels<kZero, false>(c, i, bias, dst + 2 * (xc + i)) != 0, 0))
        pixels<kZero, true>(c, i, bias, dst + 2 * (xc + i));  // rare: again, corrected
    if (i < n) {  // the last partial block of outputs, corrected, staged through the stack
      uint8_t out[2 * kPixels];
      pixels<kZero, true>(c, i, bias, out);
      std::memcpy(dst + 2 * (xc + i), out, 2 * static_cast<size_t>(n - i));
    }
  }
}

}  // namespace

void cns_row(const uint8_t* r0, const uint8_t* r1, const uint8_t* r2, int32_t x0, int32_t x1,
             const CnsRowParams& p, uint8_t* dst) {
  if (p.bias == 0)
    row<true>(r0, r1, r2, x0, x1, p.bias, p.read_end, dst);
  else
    row<false>(r0, r1, r2, x0, x1, p.bias, p.read_end, dst);
}

