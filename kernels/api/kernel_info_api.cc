// rvk_selected_isa and rvk_kernel_isas: one registry of kernel -> the ISA paths it has. Each
// family's API file owns its dispatch table and exports the mask of its paths.
#include "kernels/api/error_detail.h"
#include "kernels/dispatch/dispatch.h"
#include "rvk/rvk.h"

namespace rvk {

uint32_t split_isa_paths();
uint32_t hcl_build_isa_paths();
uint32_t hcl_apply_isa_paths();
uint32_t hcl_planes_isa_paths();
uint32_t cns_isa_paths();
uint32_t histogram_isa_paths();
uint32_t ball_table_isa_paths();
uint32_t ball_check_isa_paths();
uint32_t ball_fit_isa_paths();

namespace {

using PathsFn = uint32_t (*)();

// Indexed by RVK_KERNEL_* (1 ... RVK_KERNEL_BALL_FIT).
constexpr PathsFn kKernelPaths[] = {
    nullptr,
    split_isa_paths,       // RVK_KERNEL_SPLIT
    hcl_build_isa_paths,   // RVK_KERNEL_HCL_BUILD
    hcl_apply_isa_paths,   // RVK_KERNEL_HCL_APPLY
    hcl_planes_isa_paths,  // RVK_KERNEL_HCL_PLANES
    cns_isa_paths,         // RVK_KERNEL_CNS
    histogram_isa_paths,   // RVK_KERNEL_HISTOGRAM
    ball_table_isa_paths,  // RVK_KERNEL_BALL_TABLE
    ball_check_isa_paths,  // RVK_KERNEL_BALL_CHECK
    ball_fit_isa_paths,    // RVK_KERNEL_BALL_FIT
};
static_assert(sizeof(kKernelPaths) / sizeof(kKernelPaths[0]) == RVK_KERNEL_BALL_FIT + 1,
              "one entry per RVK_KERNEL_*");

// The paths of `kernel`, or 0 (after recording the error detail) for an unknown kernel.
uint32_t kernel_paths(int32_t kernel) {
  if (kernel < RVK_KERNEL_SPLIT || kernel > RVK_KERNEL_BALL_FIT) {
    fail(RVK_ERR_BAD_PARAM,
         "kernel = %d, allowed RVK_KERNEL_SPLIT (%d) ... RVK_KERNEL_BALL_FIT (%d)", kernel,
         RVK_KERNEL_SPLIT, RVK_KERNEL_BALL_FIT);
    return 0;
  }
  return kKernelPaths[kernel]();
}

}  // namespace
}  // namespace rvk

extern "C" {

RVK_API int32_t rvk_selected_isa(int32_t kernel) {
  rvk::detail_begin("rvk_selected_isa");
  const uint32_t paths = rvk::kernel_paths(kernel);
  return paths ? rvk::pick_isa(paths) : RVK_ERR_BAD_PARAM;
}

RVK_API int32_t rvk_kernel_isas(int32_t kernel) {
  rvk::detail_begin("rvk_kernel_isas");
  const uint32_t paths = rvk::kernel_paths(kernel);
  return paths ? static_cast<int32_t>(paths) : RVK_ERR_BAD_PARAM;
}

}  // extern "C"
