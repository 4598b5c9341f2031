// The CNS row loop of the SSSE3 and AVX2 paths, written once. Horizontal filters first, once per
// input row: for each column x of a chunk, a = (1 2 1) I, d = (-1 0 1) I and q = (1 2 1) I^2
// (32 bits) of that row, kept for the last three input rows in a ring of stack buffers; an output
// row then only combines the three rows' values vertically at the same column:
//   sx = d(y-1) + 2 d(y) + d(y+1),  sy = a(y+1) - a(y-1),  S1 = a(y-1) + 2 a(y) + a(y+1),
//   S2 = q(y-1) + 2 q(y) + q(y+1),  V = 16 S2 - S1^2 + bias
// (every input row's horizontal work is done once, not three times), and g goes through the ISA's
// g_pair. A frame call walks vertical strips of kSimdChunk columns, all rows of a strip in turn.
// The last partial block of input columns is staged through the stack (zero padded), the last
// partial block of outputs likewise (exactly the needed bytes copied out).
//
// Ranges (exact in the lanes used): |d| <= 255, a <= 1020 and |sx|, |sy| <= 1020, S1 <= 4080
// (16 bits); q <= 4 * 255^2, S2 <= 16 * 255^2 and S1^2 < 2^24, V < 2^25 (32 bits, cns.h).
//
// Included by kernels/{ssse3,avx2}/cns.cc inside namespace rvk::<isa>, after `using namespace
// cns_simd;`, so it compiles with that ISA's flags. Requires from the including file: <cstring>,
// kernels/common/cns.h, the cns_simd primitives (V16, V32, kPixels, load_u8, load16, store16,
// load32, store32, add, sub, twice, interleave, sum_sq, add32, sub32, twice32, shl4_32,
// square_u16) and
//   template <bool kZero, bool kFix> int g_pair(const V32& q, const V32& v, uint8_t* out);
// (kFix = false returns non-zero iff the block needs the corrected rerun). Defines cns_row and
// cns_rows in the including namespace.

static_assert(cns_math::kSimdChunk % kPixels == 0, "chunks are whole blocks");

namespace {

constexpr int32_t kChunk = cns_math::kSimdChunk;

// The horizontal filters of one input row over one chunk, block b at [b * kPixels, ...); q in
// the V32 layout of each block (lo half, then hi half).
struct HRow {
  alignas(32) int16_t a[kChunk];
  alignas(32) int16_t d[kChunk];
  alignas(32) int32_t q[kChunk];
};

// Input pixels x .. x + kPixels - 1 of one row r (bytes r[x-1 .. x+kPixels] are read): the
// horizontal filters into block j of h.
inline void horizontal(const uint8_t* r, HRow* h, int32_t j) {
  const V16 l = load_u8(r - 1), c = load_u8(r), rt = load_u8(r + 1);
  store16(h->a + j, add(add(l, rt), twice(c)));
  store16(h->d + j, sub(rt, l));
  store32(h->q + j, add32(sum_sq(l, c), sum_sq(c, rt)));
}

// Block j of the chunk's input columns for row r, x the block's first column: straight from the
// row when its bytes [x-1, x+kPixels] lie inside [.., end), else staged (zero padded).
inline void horizontal_block(const uint8_t* r, int32_t x, int32_t end, HRow* h, int32_t j) {
  if (x + kPixels < end) return horizontal(r + x, h, j);
  uint8_t in[kPixels + 2] = {};
  if (end > x - 1) std::memcpy(in, r + x - 1, static_cast<size_t>(end - (x - 1)));
  horizontal(in + 1, h, j);
}

// Output block j of a row from the filters of rows y-1 (u) and y (m) and the input bytes of row
// y+1 (at r, as for horizontal), whose filters go to w on the way; writes 2 kPixels bytes at out.
template <bool kZero>
inline void vertical(const HRow& u, const HRow& m, const uint8_t* r, HRow* w, int32_t j,
                     int32_t bias, uint8_t* out) {
  const V16 l = load_u8(r - 1), c = load_u8(r), rt = load_u8(r + 1);
  const V16 aw = add(add(l, rt), twice(c)), dw = sub(rt, l);
  const V32 qw = add32(sum_sq(l, c), sum_sq(c, rt));
  store16(w->a + j, aw);
  store16(w->d + j, dw);
  store32(w->q + j, qw);
  const V16 au = load16(u.a + j);
  const V16 sx = add(add(load16(u.d + j), dw), twice(load16(m.d + j)));
  const V16 sy = sub(aw, au);
  const V16 s1 = add(add(au, aw), twice(load16(m.a + j)));
  const V32 s2 = add32(add32(load32(u.q + j), qw), twice32(load32(m.q + j)));
  const V32 v = add32(sub32(shl4_32(s2), square_u16(s1)), bias);
  const V32 q = interleave(sx, sy);
  if (__builtin_expect(g_pair<kZero, false>(q, v, out) != 0, 0))
    g_pair<kZero, true>(q, v, out);  // rare: again, corrected
}

// Output rows y0 .. y1-1, pixels [x0, x1), of the frame whose input row y is row(y) and whose
// output row y starts at out(y) (pixel 0). Reads bytes [x0-1, max(x1+1, read_end)) of input
// rows y0-1 .. y1.
template <bool kZero, class RowIn, class RowOut>
void rows(RowIn row, RowOut out, int32_t y0, int32_t y1, int32_t x0, int32_t x1, int32_t bias,
          int32_t read_end) {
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
        std::memcpy(in, r + j - 1, static_cast<size_t>((end < x + kPixels + 1 ? end : x + kPixels + 1) - (x - 1)));
        vertical<kZero>(u, m, in + 1, w, j, bias, tmp);
        const int32_t k = n - j < kPixels ? n - j : kPixels;
        std::memcpy(o + 2 * j, tmp, 2 * static_cast<size_t>(k));
      }
    }
  }
}

}  // namespace

void cns_row(const uint8_t* r0, const uint8_t* r1, const uint8_t* r2, int32_t x0, int32_t x1,
             const CnsRowParams& p, uint8_t* dst) {
  const uint8_t* r[3] = {r0, r1, r2};
  auto row = [&r](int32_t y) { return r[y + 1]; };  // output row 0 of three input rows
  auto out = [dst](int32_t) { return dst; };
  if (p.bias == 0)
    rows<true>(row, out, 0, 1, x0, x1, p.bias, p.read_end);
  else
    rows<false>(row, out, 0, 1, x0, x1, p.bias, p.read_end);
}

void cns_rows(const uint8_t* src, int64_t src_stride, int32_t y0, int32_t y1, int32_t x0,
              int32_t x1, const CnsRowParams& p, uint8_t* dst, int64_t dst_stride) {
  auto row = [src, src_stride](int32_t y) { return src + y * src_stride; };
  auto out = [dst, dst_stride](int32_t y) { return dst + y * dst_stride; };
  if (p.bias == 0)
    rows<true>(row, out, y0, y1, x0, x1, p.bias, p.read_end);
  else
    rows<false>(row, out, y0, y1, x0, x1, p.bias, p.read_end);
}
