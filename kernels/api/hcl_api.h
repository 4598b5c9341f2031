// Checks shared by the HCL entry points (hcl_api.cc, hcl_format.cc). Baseline code only.
#ifndef RVK_KERNELS_API_HCL_API_H
#define RVK_KERNELS_API_HCL_API_H

#include <cstddef>
#include <cstdint>

#include "kernels/common/hcl.h"
#include "rvk/rvk.h"

namespace rvk {

// RVK_OK if the bit widths are 1 ... 8 each with sum <= 24 (then *cells = 2^sum), else
// RVK_ERR_BAD_PARAM.
int32_t hcl_check_bits(int32_t by, int32_t bu, int32_t bv, int64_t* cells);
// The default class set of rvk.h: kHclDefaultCount entries, the struct_size a caller's struct
// needs to receive them, and the whole set (struct_size = sizeof, unused entries zeroed).
constexpr int32_t kHclDefaultCount = 5;
constexpr uint32_t kHclDefaultsSize =
    offsetof(rvk_hcl_classes, classes) + kHclDefaultCount * sizeof(rvk_hcl_class);
void hcl_default_classes(rvk_hcl_classes* out);
// Reads a caller's class set (NULL = the default one) into *out with struct_size and range
// checks (RVK_ERR_BAD_STRUCT_SIZE, RVK_ERR_BAD_PARAM); entries beyond count are zeroed.
int32_t hcl_read_classes(const rvk_hcl_classes* user, rvk_hcl_classes* out);
// hcl_check_bits and hcl_read_classes that also record a detail (error_detail.h) on failure.
int32_t hcl_check_bits_named(int32_t by, int32_t bu, int32_t bv, int64_t* cells);
int32_t hcl_read_classes_named(const rvk_hcl_classes* user, rvk_hcl_classes* out);
// Bytes of the caller's struct that the library reads (for overlap checks).
int64_t hcl_classes_span(const rvk_hcl_classes* user);
// The kernels' form of a validated class set.
HclClassSet hcl_class_set(const rvk_hcl_classes& cs);
// True if [a, a + an) and [b, b + bn) intersect.
bool hcl_ranges_overlap(const void* a, int64_t an, const void* b, int64_t bn);

}  // namespace rvk

#endif
