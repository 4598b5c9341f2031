// The SPEC §7 response rows written once as templates over an ISA's primitive struct S (the
// ball fit section of kernels/{ssse3,avx2,avx512}/simd.h; NEON's struct in
// kernels/neon/ball_fit.cc). Each ISA file instantiates fit_rows_kernel<Simd> in its own
// namespace, compiled with its own flags; S is a different type per ISA, so no instantiation is
// shared between objects built with different flags. S provides:
//   kFitLanes        centres per vector (consecutive pixels of one CNS row)
//   FitPt            a point's normal pair and its 128 (nx + ny) correction, as vectors
//   FitSq            kFitLanes sums (16-bit on x86, 32-bit on NEON) of floor(v^2 / 65536) terms
//   FitPt fit_point(int nx, int ny);  FitSq fit_sq_zero();  FitSq fit_sq_add(FitSq, FitSq);
//   FitSq fit_squares(const uint8_t* p, const FitPt&)  floor(v^2 / 65536) of the kFitLanes
//                                   pixels at p (2 kFitLanes bytes, gx then gy per pixel), exact
//   void fit_store_widened(uint32_t* out, FitSq)       the kFitLanes sums as uint32, in order
//   kFitMaskedAdd    true if S also has fit_add_widened(uint32_t* R, FitSq, int32_t lanes):
//                    R[i] += sum i for i < lanes (1 ... kFitLanes), touching no other R[i]
// Loop: blocks of 16 points, the block's FitPt vectors made once. A term reaches 4096 only when
// |v| = 16384, which needs |nx| + |ny| = 128 (else |v| <= 128 * 127, term <= 4032), so 16 terms
// fit the 16-bit sums (15 * 4096 + 4032 < 2^16) unless all 16 points have |nx| + |ny| = 128:
// such a block takes 15 points (16 * 4096 = 2^16 would wrap to 0). The bound is per lane (each
// lane sums only its own centre's terms), so it holds for any kFitLanes. Per row of centres,
// groups of up to kFitGroup vectors whose sums stay in registers; per point, the row and column
// bounds are checked once for the whole group: inside, one load per vector (2 kFitLanes bytes,
// all inside the CNS row); else the lanes whose pixel is inside are summed in scalar (pixels
// outside read as 0).
#ifndef RVK_KERNELS_COMMON_BALL_FIT_KERNEL_H
#define RVK_KERNELS_COMMON_BALL_FIT_KERNEL_H

#include <cstdint>

#include "kernels/common/ball_fit.h"

namespace rvk::fit_kernel {

constexpr int32_t kFitGroup = 4;
constexpr int32_t kFitBlock = 16;

// A block of points: their vectors, byte offsets oy * stride + 2 ox, and bounding box. The
// offsets and the group's base address are computed modulo 2^64 (unsigned): oy * stride and
// y0 * stride alone can exceed int64 (a one-row plane may have any stride; a point's row lies
// in the plane only when y0 + oy does), the sum of the two is the in-plane address.
template <class S>
struct PointBlock {
  typename S::FitPt pv[kFitBlock];
  uint64_t off[kFitBlock];
  int32_t ox_min, ox_max, oy_min, oy_max;
};

// R[i] += the sums of lane i, i < lanes (1 <= lanes <= NC kFitLanes). With S::kFitMaskedAdd
// (AVX-512: masked loads and stores, which neither read nor write the masked-off lanes) each
// vector is widened and added in registers; else the sums go through a buffer and a loop that
// the compiler vectorises (with a scalar tail).
template <class S, int NC>
inline void add_sums(const typename S::FitSq (&sq)[NC], int32_t lanes, uint32_t* R) {
  constexpr int32_t L = S::kFitLanes;
  if constexpr (S::kFitMaskedAdd) {
    for (int c = 0; c < NC && c * L < lanes; ++c)
      S::fit_add_widened(R + L * c, sq[c], lanes - c * L < L ? lanes - c * L : L);
  } else {
    uint32_t out[NC * L];
    for (int c = 0; c < NC; ++c) S::fit_store_widened(out + L * c, sq[c]);
    for (int32_t i = 0; i < lanes; ++i) R[i] += out[i];
  }
}

// One group of NC vectors of row y0 (centres cx ...) over the points [k0, k1) of a block: adds
// the sums of its `lanes` valid centres into R (which points at the group's first centre).
// When every point of the block lands inside the plane for every lane, the loop is one address
// add and NC vector steps per point.
template <class S, int NC>
inline void fit_group(const CnsView& cns, const FitPoint* pts, const PointBlock<S>& b, int32_t k0,
                      int32_t k1, int64_t cx, int64_t y0, int32_t lanes, uint32_t* R) {
  constexpr int32_t L = S::kFitLanes;
  typename S::FitSq sq[NC];
  for (int c = 0; c < NC; ++c) sq[c] = S::fit_sq_zero();
  if (y0 + b.oy_min >= 0 && y0 + b.oy_max < cns.height && cx + b.ox_min >= 0 &&
      cx + b.ox_max + NC * L <= cns.width) {
    const uint64_t base = reinterpret_cast<uintptr_t>(cns.data) +
                          static_cast<uint64_t>(y0) * static_cast<uint64_t>(cns.stride) +
                          2 * static_cast<uint64_t>(cx);
    for (int32_t k = 0; k < k1 - k0; ++k) {
      const uint8_t* p = reinterpret_cast<const uint8_t*>(static_cast<uintptr_t>(base + b.off[k]));
      const typename S::FitPt pt = b.pv[k];
      for (int c = 0; c < NC; ++c) sq[c] = S::fit_sq_add(sq[c], S::fit_squares(p + 2 * L * c, pt));
    }
    add_sums<S, NC>(sq, lanes, R);
    return;
  }
  const typename S::FitPt* pv = b.pv;
  uint32_t extra[NC * L];
  bool any_extra = false;
  for (int32_t k = k0; k < k1; ++k) {
    const int64_t y = y0 + pts[k].oy;
    if (y < 0 || y >= cns.height) continue;
    const uint8_t* rowp = cns.data + y * cns.stride;
    const int64_t xb = cx + pts[k].ox;
    if (xb >= 0 && xb + NC * L <= cns.width) {
      const uint8_t* p = rowp + 2 * xb;
      for (int c = 0; c < NC; ++c)
        sq[c] = S::fit_sq_add(sq[c], S::fit_squares(p + 2 * L * c, pv[k - k0]));
      continue;
    }
    if (!any_extra) {
      for (int32_t i = 0; i < NC * L; ++i) extra[i] = 0;
      any_extra = true;
    }
    const int32_t nx = pts[k].nx, ny = pts[k].ny;
    for (int32_t i = 0; i < lanes; ++i) {
      const int64_t x = xb + i;
      if (x < 0 || x >= cns.width) continue;
      const int32_t v = (rowp[2 * x] - 128) * nx + (rowp[2 * x + 1] - 128) * ny;
      extra[i] += static_cast<uint32_t>(v * v) >> 16;
    }
  }
  if constexpr (S::kFitMaskedAdd) {
    if (any_extra)
      for (int32_t i = 0; i < lanes; ++i) R[i] += extra[i];
    add_sums<S, NC>(sq, lanes, R);
  } else {
    uint32_t out[NC * L];
    for (int c = 0; c < NC; ++c) S::fit_store_widened(out + L * c, sq[c]);
    if (any_extra)
      for (int32_t i = 0; i < lanes; ++i) R[i] += out[i] + extra[i];
    else
      for (int32_t i = 0; i < lanes; ++i) R[i] += out[i];
  }
}

template <class S>
inline void fit_rows_kernel(const CnsView& cns, const FitPoint* pts, int32_t K, int32_t cx,
                            int32_t cy, int32_t n, int32_t m, uint32_t* R) {
  constexpr int32_t L = S::kFitLanes;
  for (int64_t t = 0; t < static_cast<int64_t>(n) * m; ++t) R[t] = 0;
  PointBlock<S> b;
  for (int32_t k0 = 0, k1 = 0; k0 < K; k0 = k1) {
    k1 = K - k0 < kFitBlock ? K : k0 + kFitBlock;
    if (k1 - k0 == kFitBlock) {
      bool all_full = true;
      for (int32_t k = k0; k < k1; ++k)
        all_full &=
            (pts[k].nx < 0 ? -pts[k].nx : pts[k].nx) + (pts[k].ny < 0 ? -pts[k].ny : pts[k].ny) ==
            128;
      k1 -= all_full;
    }
    b.ox_min = b.oy_min = INT32_MAX;
    b.ox_max = b.oy_max = INT32_MIN;
    for (int32_t k = k0; k < k1; ++k) {
      const FitPoint& q = pts[k];
      b.pv[k - k0] = S::fit_point(q.nx, q.ny);
      b.off[k - k0] = static_cast<uint64_t>(int64_t{q.oy}) * static_cast<uint64_t>(cns.stride) +
                      2 * static_cast<uint64_t>(int64_t{q.ox});
      b.ox_min = q.ox < b.ox_min ? q.ox : b.ox_min;
      b.ox_max = q.ox > b.ox_max ? q.ox : b.ox_max;
      b.oy_min = q.oy < b.oy_min ? q.oy : b.oy_min;
      b.oy_max = q.oy > b.oy_max ? q.oy : b.oy_max;
    }
    for (int32_t j = 0; j < m; ++j) {
      uint32_t* Rj = R + static_cast<int64_t>(j) * n;
      const int64_t y0 = static_cast<int64_t>(cy) + j;
      for (int32_t i0 = 0; i0 < n; i0 += kFitGroup * L) {
        const int32_t lanes = n - i0 < kFitGroup * L ? n - i0 : kFitGroup * L;
        const int64_t x0 = static_cast<int64_t>(cx) + i0;
        switch ((lanes + L - 1) / L) {
          case 1: fit_group<S, 1>(cns, pts, b, k0, k1, x0, y0, lanes, Rj + i0); break;
          case 2: fit_group<S, 2>(cns, pts, b, k0, k1, x0, y0, lanes, Rj + i0); break;
          case 3: fit_group<S, 3>(cns, pts, b, k0, k1, x0, y0, lanes, Rj + i0); break;
          default: fit_group<S, 4>(cns, pts, b, k0, k1, x0, y0, lanes, Rj + i0); break;
        }
      }
    }
  }
}

}  // namespace rvk::fit_kernel

#endif  // RVK_KERNELS_COMMON_BALL_FIT_KERNEL_H
