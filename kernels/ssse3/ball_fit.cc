// SSSE3 SPEC §7 response rows, 8 centres per vector: pmaddubsw of the CNS bytes (unsigned) with
// the normal pair (signed) cannot saturate (|(gx+128) nx + (gy+128) ny| <= 255 * 128 < 32768),
// minus 128 (nx + ny) gives v exactly; pmulhw(v, v) = floor(v^2 / 65536) exactly (v^2 >= 0).
#include <tmmintrin.h>

#include "kernels/common/ball_fit.h"

namespace rvk {
namespace ssse3 {
namespace {

#include "kernels/common/ball_fit_row.inc"

struct Isa {
  static constexpr int32_t kLanes = 8;
  using Sq = __m128i;
  struct Pt {
    __m128i nrm, corr;
  };
  // both 16-bit patterns built in a 32-bit register (a 16-bit store reloaded as 32 bits would
  // stall store forwarding)
  static Pt point(int nx, int ny) {
    const uint32_t pair = static_cast<uint32_t>(nx & 0xFF) | (static_cast<uint32_t>(ny & 0xFF) << 8);
    const uint32_t corr = static_cast<uint32_t>(128 * (nx + ny)) & 0xFFFFu;
    return {_mm_set1_epi32(static_cast<int32_t>(pair | (pair << 16))),
            _mm_set1_epi32(static_cast<int32_t>(corr | (corr << 16)))};
  }
  static Sq sq_zero() { return _mm_setzero_si128(); }
  static Sq squares(const uint8_t* p, const Pt& pt) {
    const __m128i px = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
    const __m128i v = _mm_sub_epi16(_mm_maddubs_epi16(px, pt.nrm), pt.corr);
    return _mm_mulhi_epi16(v, v);
  }
  static Sq sq_add(Sq a, Sq b) { return _mm_add_epi16(a, b); }
  static void store_widened(uint32_t* out, Sq s) {
    const __m128i z = _mm_setzero_si128();
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm_unpacklo_epi16(s, z));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 4), _mm_unpackhi_epi16(s, z));
  }
};

}  // namespace

void fit_rows(const CnsView& cns, const FitPoint* pts, int32_t K, int32_t cx, int32_t cy,
              int32_t n, int32_t m, uint32_t* R) {
  fit_rows_impl<Isa>(cns, pts, K, cx, cy, n, m, R);
}

}  // namespace ssse3
}  // namespace rvk
