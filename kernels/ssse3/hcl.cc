// SSSE3 HCL table (SPEC §2): 16 cells / 16 pixels per step; apply loads the cells with scalar
// loads (SSSE3 has no gather).
// Block math and row loops: kernels/common/hcl_kernel.h, over this ISA's Simd (simd.h, hcl).
#include "kernels/ssse3/simd.h"
#include "kernels/common/hcl_kernel.h"

namespace rvk::ssse3 {

void hcl_build_slab(const HclBuildCtx& c, int32_t y, uint8_t* o) {
  hcl_build_slab_t<Simd>(c, y, o);
}

void hcl_apply_row(const uint8_t* src, int32_t width, const HclApplyParams& p, uint8_t* dst) {
  hcl_apply_row_t<Simd>(src, width, p, dst);
}

}  // namespace rvk::ssse3
