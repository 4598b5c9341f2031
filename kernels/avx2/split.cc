// AVX2 YUV 4:2:2 split (SPEC §1), bit-identical to the portable path: the block math and row
// loop of kernels/common/split_kernel.h over this ISA's primitives (kernels/avx2/simd.h, section
// "split"). One block is 64 input bytes = 32 pixels = 16 pixel pairs; the last partial block is
// staged through stack buffers. The method and the exactness arguments are those of
// kernels/ssse3/split.cc (see its top comment), with 256-bit vectors: the table lookup is one
// vpgatherdd per 8 pairs, the saturation uses rcp_nr like the SSSE3 path.
#include "kernels/common/split_kernel.h"
#include "kernels/avx2/simd.h"

namespace rvk {
namespace avx2 {

void split_row(const uint8_t* src, int32_t width, const SplitRowParams& p, uint8_t* gray,
               uint8_t* cls, uint8_t* sat, uint8_t* hue) {
  split_kernel::split_row_impl<Simd>(src, width, p, gray, cls, sat, hue);
}

}  // namespace avx2
}  // namespace rvk
