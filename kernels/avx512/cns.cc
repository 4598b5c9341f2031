// AVX-512 contrast-normalised Sobel (SPEC §3): the rows kernel of kernels/common/cns_kernel.h
// over this ISA's primitives (kernels/avx512/simd.h, section cns); 32 pixels per block
// (F/BW/VL only), the J = 11 g scheme with opmasks. kernels/common/cns.h explains why the
// result equals the portable one bit for bit.

#include "kernels/common/cns.h"

#include "kernels/avx512/simd.h"
#include "kernels/common/cns_kernel.h"

namespace rvk {
namespace avx512 {

using CnsKernel = cns_kernel::Kernel<Simd>;

void cns_row(const uint8_t* r0, const uint8_t* r1, const uint8_t* r2, int32_t x0, int32_t x1,
             const CnsRowParams& p, uint8_t* dst) {
  CnsKernel::row(r0, r1, r2, x0, x1, p, dst);
}

void cns_rows(const uint8_t* src, int64_t src_stride, int32_t y0, int32_t y1, int32_t x0,
              int32_t x1, const CnsRowParams& p, uint8_t* dst, int64_t dst_stride) {
  CnsKernel::frame_rows(src, src_stride, y0, y1, x0, x1, p, dst, dst_stride);
}

void cns_g_values(const int16_t* s, const int32_t* v, int32_t n, int8_t* g) {
  CnsKernel::g_values(s, v, n, g);
}

}  // namespace avx512
}  // namespace rvk
