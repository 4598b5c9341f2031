// Otsu threshold (SPEC §4), exact integer rule; shared by the ABI layer and the ball check.
// Compiled for the baseline only (kernels/common/otsu.cc).
//
// Rule: dark = values <= t, bright = values > t. Among the t with both classes non-empty,
// choose the one maximising S_dark^2 / n_dark + S_bright^2 / n_bright, compared exactly
// (integer cross-multiplication, no floating point); ties go to the lowest t. Fewer than two
// distinct values: no threshold (found = 0).
#ifndef RVK_KERNELS_COMMON_OTSU_H
#define RVK_KERNELS_COMMON_OTSU_H

#include <cstdint>

namespace rvk {

struct OtsuResult {
  int32_t found;                      // 1 = a threshold exists, 0 = fewer than two distinct values
  int32_t threshold;                  // t in [0, 254] when found; -1 otherwise
  uint32_t count_dark, count_bright;  // pixels <= t, > t (no threshold: all dark, bright 0)
  double mean_dark, mean_bright;      // sum / count in double (correctly rounded); 0 if count 0
  uint64_t sum_dark, sum_bright;      // exact sums of the values in each class
};

// Precondition: the sum of the 256 counts is <= UINT32_MAX (the ABI layer checks it).
OtsuResult otsu_from_histogram(const uint32_t hist[256]);

// The same rule over a list of n >= 0 values (samples may be null when n == 0). Short lists
// (n <= 64) are sorted on the stack, longer ones go through a histogram. Exact; no allocation.
OtsuResult otsu_from_samples(const uint8_t* samples, int32_t n);

}  // namespace rvk

#endif  // RVK_KERNELS_COMMON_OTSU_H
