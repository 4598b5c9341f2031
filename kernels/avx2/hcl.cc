// AVX2 HCL table (SPEC §2): 32 cells / 32 pixels per step; apply loads the cells with scalar
// loads. (A vpgatherdd version was measured slower on this project's AMD EPYC: 134 vs 107 us CPU
// per 640x480 frame; the loads, not the index arithmetic, bound apply.)
// Block math and row loops: kernels/common/hcl_kernel.h, over this ISA's Simd (simd.h, hcl).
#include "kernels/avx2/simd.h"
#include "kernels/common/hcl_kernel.h"

namespace rvk::avx2 {

void hcl_build_slab(const HclBuildCtx& c, int32_t y, uint8_t* o) {
  hcl_build_slab_t<Simd>(c, y, o);
}

void hcl_apply_row(const uint8_t* src, int32_t width, const HclApplyParams& p, uint8_t* dst) {
  hcl_apply_row_t<Simd>(src, width, p, dst);
}

}  // namespace rvk::avx2
