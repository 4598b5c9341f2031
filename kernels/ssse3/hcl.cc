// SSSE3 HCL table (SPEC §2): the build computes 16 cells per step (16-bit lanes for RGB, H, C,
// L; bytes for the class tests); apply computes 16 table indices per step in SIMD and loads
// the cells with scalar loads (SSSE3 has no gather).
#include <cstring>

#include "kernels/common/hcl.h"
#include "kernels/ssse3/simd_hcl.h"

namespace rvk {
namespace ssse3 {

using namespace hcl_simd;

namespace {

inline __m128i load8(const int16_t* p) {
  return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
}
inline __m128i channel(__m128i y, const int16_t* offset) {  // clamp(Y + offset)
  const __m128i x = _mm_add_epi16(y, load8(offset));
  return _mm_min_epi16(_mm_max_epi16(x, _mm_setzero_si128()), _mm_set1_epi16(255));
}

// Per class: (min, width) of H, C and L, broadcast to bytes, and the id.
struct ClassVectors {
  __m128i lo[15][3], width[15][3], id[15];
};

}  // namespace

void hcl_build_slab(const HclBuildCtx& ctx, int32_t y, uint8_t* out) {
  const HclClassSet& s = ctx.classes;
  ClassVectors cv;
  for (int32_t k = 0; k < s.count; ++k) {
    const uint8_t lo[3] = {s.h_min[k], s.c_min[k], s.l_min[k]};
    const uint8_t w[3] = {s.h_width[k], static_cast<uint8_t>(s.c_max[k] - s.c_min[k]),
                          static_cast<uint8_t>(s.l_max[k] - s.l_min[k])};
    for (int i = 0; i < 3; ++i) {
      cv.lo[k][i] = _mm_set1_epi8(static_cast<char>(lo[i]));
      cv.width[k][i] = _mm_set1_epi8(static_cast<char>(w[i]));
    }
    cv.id[k] = _mm_set1_epi8(static_cast<char>(s.id[k]));
  }
  const __m128i vy = _mm_set1_epi16(static_cast<int16_t>(y));
  for (int32_t k = 0; k < ctx.uv_cells; k += 16) {
    __m128i h[2], c[2], l[2];
    for (int half = 0; half < 2; ++half) {
      const int32_t j = k + 8 * half;
      hcl8(channel(vy, ctx.dr + j), channel(vy, ctx.dg + j), channel(vy, ctx.db + j), &h[half],
           &c[half], &l[half]);
    }
    const __m128i ch[3] = {_mm_packus_epi16(h[0], h[1]), _mm_packus_epi16(c[0], c[1]),
                           _mm_packus_epi16(l[0], l[1])};
    // Last class first, so that the first matching class is the one left standing.
    __m128i cls = _mm_setzero_si128();
    for (int32_t q = s.count - 1; q >= 0; --q) {
      const __m128i miss =
          _mm_or_si128(_mm_or_si128(outside8(ch[0], cv.lo[q][0], cv.width[q][0]),
                                    outside8(ch[1], cv.lo[q][1], cv.width[q][1])),
                       outside8(ch[2], cv.lo[q][2], cv.width[q][2]));
      cls = select(_mm_cmpeq_epi8(miss, _mm_setzero_si128()), cv.id[q], cls);
    }
    if (k + 16 <= ctx.uv_cells) {
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out + k), cls);
    } else {  // a UV plane of fewer than 16 cells: the arrays are padded, the table is not
      alignas(16) uint8_t tmp[16];
      _mm_store_si128(reinterpret_cast<__m128i*>(tmp), cls);
      std::memcpy(out + k, tmp, static_cast<size_t>(ctx.uv_cells - k));
    }
  }
}

namespace {

// Shuffles of 16 source bytes (8 pixels) into 16-bit lanes: Y, U << 8 and V of every pixel.
struct ApplyConsts {
  __m128i mask, shuf_y, shuf_u, shuf_v;
  __m128i cnt_y, cnt_v, cnt_i;
};

ApplyConsts apply_consts(const HclApplyParams& p) {
  const bool yuyv = p.format == RVK_FORMAT_YUYV;
  const int py0 = yuyv ? 0 : 1, pu = yuyv ? 1 : 0, py1 = yuyv ? 2 : 3, pv = yuyv ? 3 : 2;
  const uint8_t my = static_cast<uint8_t>(0xFF << (8 - p.bits_y));
  const uint8_t mu = static_cast<uint8_t>(0xFF << (8 - p.bits_u));
  const uint8_t mv = static_cast<uint8_t>(0xFF << (8 - p.bits_v));
  alignas(16) uint8_t m[16], sy[16], su[16], sv[16];
  for (int i = 0; i < 16; ++i) {
    const int e = i & 3;
    m[i] = e == pu ? mu : (e == pv ? mv : my);
    const int pix = i >> 1, pair = pix >> 1, hi_byte = i & 1;
    const int ypos = 4 * pair + ((pix & 1) ? py1 : py0);
    sy[i] = hi_byte ? 0x80 : static_cast<uint8_t>(ypos);
    su[i] = hi_byte ? static_cast<uint8_t>(4 * pair + pu) : 0x80;
    sv[i] = hi_byte ? 0x80 : static_cast<uint8_t>(4 * pair + pv);
  }
  ApplyConsts c;
  c.mask = _mm_load_si128(reinterpret_cast<const __m128i*>(m));
  c.shuf_y = _mm_load_si128(reinterpret_cast<const __m128i*>(sy));
  c.shuf_u = _mm_load_si128(reinterpret_cast<const __m128i*>(su));
  c.shuf_v = _mm_load_si128(reinterpret_cast<const __m128i*>(sv));
  c.cnt_y = _mm_cvtsi32_si128(8 - p.bits_y);
  c.cnt_v = _mm_cvtsi32_si128(8 - p.bits_u);
  c.cnt_i = _mm_cvtsi32_si128(16 - p.bits_u - p.bits_v);
  return c;
}

// 8 pixels (16 source bytes) -> their table indices, pixels 0-3 in *i0, 4-7 in *i1:
// ((Yq << 16) | (U & mu) << 8 | (V & mv) << (8 - bu)) >> (16 - bu - bv), which is SPEC §2's
// (Yq << (bu + bv)) | (Uq << bv) | Vq with every shift exact.
inline void indices8(const uint8_t* src, const ApplyConsts& c, __m128i* i0, __m128i* i1) {
  const __m128i x = _mm_and_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(src)), c.mask);
  const __m128i yq = _mm_srl_epi16(_mm_shuffle_epi8(x, c.shuf_y), c.cnt_y);
  const __m128i uv = _mm_or_si128(_mm_shuffle_epi8(x, c.shuf_u),
                                  _mm_sll_epi16(_mm_shuffle_epi8(x, c.shuf_v), c.cnt_v));
  *i0 = _mm_srl_epi32(_mm_unpacklo_epi16(uv, yq), c.cnt_i);
  *i1 = _mm_srl_epi32(_mm_unpackhi_epi16(uv, yq), c.cnt_i);
}

inline void apply_block(const uint8_t* src, const ApplyConsts& c, const uint8_t* table,
                        uint8_t* dst) {
  alignas(16) uint32_t idx[16];
  __m128i* iv = reinterpret_cast<__m128i*>(idx);
  indices8(src, c, &iv[0], &iv[1]);
  indices8(src + 16, c, &iv[2], &iv[3]);
  for (int i = 0; i < 16; ++i) dst[i] = table[idx[i]];
}

}  // namespace

void hcl_apply_row(const uint8_t* src, int32_t width, const HclApplyParams& p, uint8_t* dst) {
  const ApplyConsts c = apply_consts(p);
  int32_t x = 0;
  for (; x + 16 <= width; x += 16) apply_block(src + 2 * x, c, p.table, dst + x);
  if (x < width) {  // stage the last partial block (zero pixels index cell 0: harmless)
    alignas(16) uint8_t in[32] = {0};
    uint8_t outb[16];
    const int32_t n = width - x;
    std::memcpy(in, src + 2 * x, static_cast<size_t>(2 * n));
    apply_block(in, c, p.table, outb);
    std::memcpy(dst + x, outb, static_cast<size_t>(n));
  }
}

}  // namespace ssse3
}  // namespace rvk
