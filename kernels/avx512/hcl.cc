// AVX-512 (F/BW/VL) HCL table (SPEC §2): 64 cells / 64 pixels per step, opmask selects in
// the build; apply gathers the cells (faster than AVX2's scalar loads here, see simd.h) when the
// table is 4-byte aligned, else it loads them with scalar loads like AVX2.
// Block math and row loops: kernels/common/hcl_kernel.h, over this ISA's Simd (simd.h, hcl).
#include "kernels/avx512/simd.h"
#include "kernels/common/hcl_kernel.h"

namespace rvk::avx512 {

void hcl_build_slab(const HclBuildCtx& c, int32_t y, uint8_t* o) {
  hcl_build_slab_t<Simd>(c, y, o);
}

void hcl_apply_row(const uint8_t* src, int32_t width, const HclApplyParams& p, uint8_t* dst) {
  hcl_apply_row_t<Simd>(src, width, p, dst);
}

}  // namespace rvk::avx512
