// The AVX-512 primitives (compiled with -mavx512f -mavx512bw -mavx512vl -mno-fma only; never
// reached on a NAO: dispatch offers AVX-512 only when CPUID reports F, BW and VL and XGETBV says
// the OS saves the opmask and zmm state). 64-byte vectors; byte shuffles, packs and unpacks work
// inside each 128-bit lane, as on AVX2.
#ifndef RVK_KERNELS_AVX512_SIMD_H
#define RVK_KERNELS_AVX512_SIMD_H

#include <immintrin.h>

#include <cstdint>

namespace rvk {
namespace avx512 {

// The primitive layer of this ISA: every kernel's block math and row loop is written once in
// kernels/common/ as templates over a primitive struct (template <class S>), and each ISA file
// instantiates it with its own Simd. All x86 Simd structs have the same members with the same
// semantics (64-byte vectors); what only one ISA can do is a documented primitive whose operation
// order the exactness proofs rely on. Members are static and inline; the struct's name is
// per ISA namespace, so no inline symbol is shared between objects compiled with different
// flags.
struct Simd {
  // ---- core: loads, stores, lane arithmetic shared by several kernels ----
  // (end core)

  // ---- split (kernels/common/split_kernel.h) ----
  // (end split)

  // ---- hcl (kernels/common/hcl_kernel.h) ----
  // (end hcl)

  // ---- cns (kernels/common/cns_kernel.h) ----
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
    const uint32_t pair = static_cast<uint32_t>(nx & 0xFF) | (static_cast<uint32_t>(ny & 0xFF) << 8);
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
    _mm512_storeu_si512(out, _mm512_maskz_cvtepu16_epi32(
                                      0xFFFF, _mm512_maskz_extracti64x4_epi64(0xFF, s, 0)));
    _mm512_storeu_si512(out + 16, _mm512_maskz_cvtepu16_epi32(
                                      0xFFFF, _mm512_maskz_extracti64x4_epi64(0xFF, s, 1)));
  }
  // R[i] += sum i for i < lanes (1 ... 32): each 16-sum half widened (vpmovzxwd) and added to R
  // with a masked load and store (masked-off lanes are neither read nor written, so R may end
  // anywhere: no fault, no store to a neighbour).
  static void fit_add_widened(uint32_t* R, FitSq s, int32_t lanes) {
    const __mmask16 m0 = lanes >= 16 ? __mmask16(0xFFFF) : static_cast<__mmask16>((1u << lanes) - 1);
    const __m512i lo = _mm512_maskz_cvtepu16_epi32(0xFFFF, _mm512_maskz_extracti64x4_epi64(0xFF, s, 0));
    _mm512_mask_storeu_epi32(R, m0, _mm512_add_epi32(_mm512_maskz_loadu_epi32(m0, R), lo));
    if (lanes <= 16) return;
    const __mmask16 m1 =
        lanes >= 32 ? __mmask16(0xFFFF) : static_cast<__mmask16>((1u << (lanes - 16)) - 1);
    const __m512i hi = _mm512_maskz_cvtepu16_epi32(0xFFFF, _mm512_maskz_extracti64x4_epi64(0xFF, s, 1));
    _mm512_mask_storeu_epi32(R + 16, m1, _mm512_add_epi32(_mm512_maskz_loadu_epi32(m1, R + 16), hi));
  }
  // (end ball fit)
};

}  // namespace avx512
}  // namespace rvk

#endif  // RVK_KERNELS_AVX512_SIMD_H
