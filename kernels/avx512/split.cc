// AVX-512 (F/BW/VL) YUV 4:2:2 split (SPEC §1), bit-identical to the portable path: the block
// math and row loop of kernels/common/split_kernel.h over this ISA's primitives
// (kernels/avx512/simd.h, section "split"). One block is 128 input bytes = 64 pixels = 32 pixel
// pairs; the last partial block is staged through stack buffers. The method and the exactness
// arguments are those of kernels/ssse3/split.cc (see its top comment), with 512-bit vectors:
// the table lookup is one 16-lane vpgatherdd per 16 pairs, rcp_nr starts from vrcp14ps (a
// tighter bound than the proof needs), byte masks are opmasks.

#include "kernels/common/split_kernel.h"
#include "kernels/avx512/simd.h"

namespace rvk {
namespace avx512 {

void split_row(const uint8_t* src, int32_t width, const SplitRowParams& p, uint8_t* gray,
               uint8_t* cls, uint8_t* sat, uint8_t* hue) {
  split_kernel::split_row_impl<Simd>(src, width, p, gray, cls, sat, hue);
}

}  // namespace avx512
}  // namespace rvk
