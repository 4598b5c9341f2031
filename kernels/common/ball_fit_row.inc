// The SPEC §7 response row written once over an ISA's primitives (included by the ssse3, avx2
// and neon ball_fit.cc files, compiled with their flags). Isa provides:
//   kLanes                      centres per vector (consecutive pixels of one CNS row)
//   Sq                          kLanes unsigned 16-bit floor(v^2 / 65536) terms
//   Acc                         kLanes uint32 sums
//   Sq sq_zero(); Acc acc_zero();
//   Sq squares(const uint8_t* p, int nx, int ny)  floor(v^2/65536) of the kLanes pixels at p
//   Sq sq_add(Sq, Sq);  Acc widen_add(Acc, Sq);  void store(uint32_t*, Acc)
// Per vector of centres and per point: if every lane's pixel lies inside the plane the whole
// vector is one load (2 kLanes bytes, all inside the row); else the lanes whose pixel is inside
// are summed in scalar (pixels outside read as 0). Up to 16 terms (<= 16 * 4032 < 2^16) are
// summed in 16 bits, then widened.
#ifndef RVK_KERNELS_COMMON_BALL_FIT_ROW_INC
#define RVK_KERNELS_COMMON_BALL_FIT_ROW_INC

template <class Isa>
inline void fit_row_impl(const CnsView& cns, const FitPoint* pts, int32_t K, int32_t cx,
                         int32_t cy, int32_t n, uint32_t* R) {
  constexpr int32_t L = Isa::kLanes;
  for (int32_t i0 = 0; i0 < n; i0 += L) {
    const int32_t lanes = n - i0 < L ? n - i0 : L;
    typename Isa::Acc acc = Isa::acc_zero();
    uint32_t extra[L] = {};
    for (int32_t k0 = 0; k0 < K; k0 += 16) {
      const int32_t k1 = K - k0 < 16 ? K : k0 + 16;
      typename Isa::Sq sq = Isa::sq_zero();
      for (int32_t k = k0; k < k1; ++k) {
        const int64_t y = static_cast<int64_t>(cy) + pts[k].oy;
        if (y < 0 || y >= cns.height) continue;
        const uint8_t* rowp = cns.data + y * cns.stride;
        const int64_t xb = static_cast<int64_t>(cx) + i0 + pts[k].ox;
        const int nx = pts[k].nx, ny = pts[k].ny;
        if (xb >= 0 && xb + L <= cns.width) {
          sq = Isa::sq_add(sq, Isa::squares(rowp + 2 * xb, nx, ny));
        } else {
          for (int32_t i = 0; i < lanes; ++i) {
            const int64_t x = xb + i;
            if (x < 0 || x >= cns.width) continue;
            const int32_t v = (rowp[2 * x] - 128) * nx + (rowp[2 * x + 1] - 128) * ny;
            extra[i] += static_cast<uint32_t>(v * v) >> 16;
          }
        }
      }
      acc = Isa::widen_add(acc, sq);
    }
    uint32_t out[L];
    Isa::store(out, acc);
    for (int32_t i = 0; i < lanes; ++i) R[i0 + i] = out[i] + extra[i];
  }
}

#endif  // RVK_KERNELS_COMMON_BALL_FIT_ROW_INC
