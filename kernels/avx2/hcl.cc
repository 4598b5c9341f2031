// AVX2 HCL table (SPEC §2): the build computes 32 cells per step (16-bit lanes for RGB, H, C,
// L; bytes for the class tests); apply computes 32 table indices per step in SIMD and loads the
// cells with scalar loads. (A vpgatherdd version was measured slower on this project's AMD EPYC:
// 134 vs 107 us CPU per 640x480 frame; the loads, not the index arithmetic, bound apply.)
#include <cstring>

#include "kernels/avx2/simd_hcl.h"
#include "kernels/common/hcl.h"


namespace rvk {
namespace avx2 {

using namespace hcl_simd;

namespace {

inline __m256i load16(const int16_t* p) {
  return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
}
inline __m256i channel(__m256i y, const int16_t* offset) {  // clamp(Y + offset)
  const __m256i x = _mm256_add_epi16(y, load16(offset));
  return _mm256_min_epi16(_mm256_max_epi16(x, _mm256_setzero_si256()), _mm256_set1_epi16(255));
}

// Per class: (min, width) of H, C and L, broadcast to bytes, and the id.
struct ClassVectors {
  __m256i lo[15][3], width[15][3], id[15];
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
      cv.lo[k][i] = _mm256_set1_epi8(static_cast<char>(lo[i]));
      cv.width[k][i] = _mm256_set1_epi8(static_cast<char>(w[i]));
    }
    cv.id[k] = _mm256_set1_epi8(static_cast<char>(s.id[k]));
  }
  const __m256i vy = _mm256_set1_epi16(static_cast<int16_t>(y));
  for (int32_t k = 0; k < ctx.uv_cells; k += 32) {
    __m256i h[2], c[2], l[2];
    for (int half = 0; half < 2; ++half) {
      const int32_t j = k + 16 * half;
      hcl16(channel(vy, ctx.dr + j), channel(vy, ctx.dg + j), channel(vy, ctx.db + j), &h[half],
            &c[half], &l[half]);
    }
    // Bytes in the order [0-7, 16-23 | 8-15, 24-31]; fixed by one permute after classifying.
    const __m256i ch[3] = {_mm256_packus_epi16(h[0], h[1]), _mm256_packus_epi16(c[0], c[1]),
                           _mm256_packus_epi16(l[0], l[1])};
    // Last class first, so that the first matching class is the one left standing.
    __m256i cls = _mm256_setzero_si256();
    for (int32_t q = s.count - 1; q >= 0; --q) {
      const __m256i miss = _mm256_or_si256(
          _mm256_or_si256(outside8(ch[0], cv.lo[q][0], cv.width[q][0]),
                          outside8(ch[1], cv.lo[q][1], cv.width[q][1])),
          outside8(ch[2], cv.lo[q][2], cv.width[q][2]));
      cls = _mm256_blendv_epi8(cls, cv.id[q], _mm256_cmpeq_epi8(miss, _mm256_setzero_si256()));
    }
    cls = _mm256_permute4x64_epi64(cls, 0xD8);
    if (k + 32 <= ctx.uv_cells) {
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + k), cls);
    } else {  // a UV plane of fewer than 32 cells: the arrays are padded, the table is not
      alignas(32) uint8_t tmp[32];
      _mm256_store_si256(reinterpret_cast<__m256i*>(tmp), cls);
      std::memcpy(out + k, tmp, static_cast<size_t>(ctx.uv_cells - k));
    }
  }
}

namespace {

// Shuffles of one 16-byte lane (8 pixels) into 16-bit lanes: Y, U << 8 and V of every pixel.
struct ApplyConsts {
  __m256i mask, shuf_y, shuf_u, shuf_v;
  __m128i cnt_y, cnt_v, cnt_i;
};

ApplyConsts apply_consts(const HclApplyParams& p) {
  const bool yuyv = p.format == RVK_FORMAT_YUYV;
  const int py0 = yuyv ? 0 : 1, pu = yuyv ? 1 : 0, py1 = yuyv ? 2 : 3, pv = yuyv ? 3 : 2;
  const uint8_t my = static_cast<uint8_t>(0xFF << (8 - p.bits_y));
  const uint8_t mu = static_cast<uint8_t>(0xFF << (8 - p.bits_u));
  const uint8_t mv = static_cast<uint8_t>(0xFF << (8 - p.bits_v));
  alignas(32) uint8_t m[32], sy[32], su[32], sv[32];
  for (int i = 0; i < 32; ++i) {
    const int pos = i & 15;  // pshufb indexes within each 128-bit lane
    const int e = pos & 3;
    m[i] = e == pu ? mu : (e == pv ? mv : my);
    const int pix = pos >> 1, pair = pix >> 1, hi_byte = pos & 1;
    const int ypos = 4 * pair + ((pix & 1) ? py1 : py0);
    sy[i] = hi_byte ? 0x80 : static_cast<uint8_t>(ypos);
    su[i] = hi_byte ? static_cast<uint8_t>(4 * pair + pu) : 0x80;
    sv[i] = hi_byte ? 0x80 : static_cast<uint8_t>(4 * pair + pv);
  }
  ApplyConsts c;
  c.mask = _mm256_load_si256(reinterpret_cast<const __m256i*>(m));
  c.shuf_y = _mm256_load_si256(reinterpret_cast<const __m256i*>(sy));
  c.shuf_u = _mm256_load_si256(reinterpret_cast<const __m256i*>(su));
  c.shuf_v = _mm256_load_si256(reinterpret_cast<const __m256i*>(sv));
  c.cnt_y = _mm_cvtsi32_si128(8 - p.bits_y);
  c.cnt_v = _mm_cvtsi32_si128(8 - p.bits_u);
  c.cnt_i = _mm_cvtsi32_si128(16 - p.bits_u - p.bits_v);
  return c;
}

// 16 pixels (32 source bytes) -> their table indices (32-bit lanes, in-lane unpack order:
// *i0 = pixels 0-3 | 8-11, *i1 = pixels 4-7 | 12-15). The index of a pixel is
// ((Yq << 16) | (U & mu) << 8 | (V & mv) << (8 - bu)) >> (16 - bu - bv), which is SPEC §2's
// (Yq << (bu + bv)) | (Uq << bv) | Vq with every shift exact.
inline void indices16(const uint8_t* src, const ApplyConsts& c, __m256i* i0, __m256i* i1) {
  const __m256i x = _mm256_and_si256(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(src)),
                                     c.mask);
  const __m256i yq = _mm256_srl_epi16(_mm256_shuffle_epi8(x, c.shuf_y), c.cnt_y);
  const __m256i uv = _mm256_or_si256(_mm256_shuffle_epi8(x, c.shuf_u),
                                     _mm256_sll_epi16(_mm256_shuffle_epi8(x, c.shuf_v), c.cnt_v));
  *i0 = _mm256_srl_epi32(_mm256_unpacklo_epi16(uv, yq), c.cnt_i);
  *i1 = _mm256_srl_epi32(_mm256_unpackhi_epi16(uv, yq), c.cnt_i);
}

inline void apply_block(const uint8_t* src, const ApplyConsts& c, const uint8_t* table,
                        uint8_t* dst) {
  // Unpack order per 16 pixels: i0 = [0-3 | 8-11], i1 = [4-7 | 12-15]; stored as 128-bit
  // halves in pixel order (measured faster here than 256-bit stores read back 32 bits at a time).
  alignas(32) uint32_t idx[32];
  for (int h = 0; h < 2; ++h) {
    __m256i i0, i1;
    indices16(src + 32 * h, c, &i0, &i1);
    __m128i* q = reinterpret_cast<__m128i*>(idx + 16 * h);
    _mm_store_si128(q + 0, _mm256_castsi256_si128(i0));
    _mm_store_si128(q + 1, _mm256_castsi256_si128(i1));
    _mm_store_si128(q + 2, _mm256_extracti128_si256(i0, 1));
    _mm_store_si128(q + 3, _mm256_extracti128_si256(i1, 1));
  }
#pragma GCC unroll 32
  for (int i = 0; i < 32; ++i) dst[i] = table[idx[i]];
}

}  // namespace

void hcl_apply_row(const uint8_t* src, int32_t width, const HclApplyParams& p, uint8_t* dst) {
  const ApplyConsts c = apply_consts(p);
  int32_t x = 0;
  for (; x + 32 <= width; x += 32) apply_block(src + 2 * x, c, p.table, dst + x);
  if (x < width) {  // stage the last partial block (zero pixels index cell 0: harmless)
    alignas(32) uint8_t in[64] = {0};
    alignas(32) uint8_t outb[32];
    const int32_t n = width - x;
    std::memcpy(in, src + 2 * x, static_cast<size_t>(2 * n));
    apply_block(in, c, p.table, outb);
    std::memcpy(dst + x, outb, static_cast<size_t>(n));
  }
}

}  // namespace avx2
}  // namespace rvk
