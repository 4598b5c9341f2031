// AVX2 SPEC §7 response rows, 16 centres per vector: the SSSE3 scheme (vpmaddubsw of the CNS
// bytes with the normal pair, minus 128 (nx + ny), vpmulhw(v, v) = floor(v^2 / 65536) exactly)
// on 32 bytes; the 16-bit sums are widened in order with vpmovzxwd of each half.
#include <immintrin.h>

#include "kernels/common/ball_fit.h"

namespace rvk {
namespace avx2 {
namespace {

#include "kernels/common/ball_fit_row.inc"

struct Isa {
  static constexpr int32_t kLanes = 16;
  using Sq = __m256i;
  struct Pt {
    __m256i nrm, corr;
  };
  static Pt point(int nx, int ny) {  // built in 32-bit registers, as on SSSE3
    const uint32_t pair = static_cast<uint32_t>(nx & 0xFF) | (static_cast<uint32_t>(ny & 0xFF) << 8);
    const uint32_t corr = static_cast<uint32_t>(128 * (nx + ny)) & 0xFFFFu;
    return {_mm256_set1_epi32(static_cast<int32_t>(pair | (pair << 16))),
            _mm256_set1_epi32(static_cast<int32_t>(corr | (corr << 16)))};
  }
  static Sq sq_zero() { return _mm256_setzero_si256(); }
  static Sq squares(const uint8_t* p, const Pt& pt) {
    const __m256i px = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
    const __m256i v = _mm256_sub_epi16(_mm256_maddubs_epi16(px, pt.nrm), pt.corr);
    return _mm256_mulhi_epi16(v, v);
  }
  static Sq sq_add(Sq a, Sq b) { return _mm256_add_epi16(a, b); }
  static void store_widened(uint32_t* out, Sq s) {
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm256_cvtepu16_epi32(_mm256_castsi256_si128(s)));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + 8),
                        _mm256_cvtepu16_epi32(_mm256_extracti128_si256(s, 1)));
  }
};

}  // namespace

void fit_rows(const CnsView& cns, const FitPoint* pts, int32_t K, int32_t cx, int32_t cy,
              int32_t n, int32_t m, uint32_t* R) {
  fit_rows_impl<Isa>(cns, pts, K, cx, cy, n, m, R);
}

}  // namespace avx2
}  // namespace rvk
