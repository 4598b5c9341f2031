// rvk_selected_isa: which path each kernel family would take now.
#include "kernels/api/error_detail.h"
#include "kernels/common/split.h"
#include "rvk/rvk.h"

namespace rvk {
const IsaTable<SplitRowFn>& split_table();

// (HCL: declare its table accessors here.)
uint32_t hcl_build_isa_paths();
uint32_t hcl_apply_isa_paths();
uint32_t hcl_planes_isa_paths();


// (CNS: declare its table accessor here.)
uint32_t cns_isa_paths();


// (Histogram and ball: declare their table accessors here.)
uint32_t ball_table_isa_paths();
uint32_t histogram_isa_paths();
uint32_t ball_check_isa_paths();
uint32_t ball_fit_isa_paths();


}  // namespace rvk

extern "C" {

RVK_API int32_t rvk_selected_isa(int32_t kernel) {
  rvk::detail_begin("rvk_selected_isa");
  switch (kernel) {
    case RVK_KERNEL_SPLIT: return rvk::pick_isa(rvk::split_table().paths());

      // (HCL cases here.)
    case RVK_KERNEL_HCL_BUILD: return rvk::pick_isa(rvk::hcl_build_isa_paths());
    case RVK_KERNEL_HCL_APPLY: return rvk::pick_isa(rvk::hcl_apply_isa_paths());
    case RVK_KERNEL_HCL_PLANES: return rvk::pick_isa(rvk::hcl_planes_isa_paths());


      // (CNS case here.)
    case RVK_KERNEL_CNS: return rvk::pick_isa(rvk::cns_isa_paths());


      // (Histogram and ball cases here.)
    case RVK_KERNEL_BALL_TABLE: return rvk::pick_isa(rvk::ball_table_isa_paths());
    case RVK_KERNEL_HISTOGRAM: return rvk::pick_isa(rvk::histogram_isa_paths());
    case RVK_KERNEL_BALL_CHECK: return rvk::pick_isa(rvk::ball_check_isa_paths());
    case RVK_KERNEL_BALL_FIT: return rvk::pick_isa(rvk::ball_fit_isa_paths());


    default:
      return rvk::fail(RVK_ERR_BAD_PARAM, "kernel = %d, allowed RVK_KERNEL_SPLIT (%d) ... RVK_KERNEL_BALL_FIT (%d)",
                       kernel, RVK_KERNEL_SPLIT, RVK_KERNEL_BALL_FIT);
  }
}

}  // extern "C"
