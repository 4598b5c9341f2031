#include "tests/support/isa.h"

#include <cstdlib>

namespace rvk_test {

namespace {
int rank(int32_t isa) {
  switch (isa) {
    case RVK_ISA_PORTABLE: return 0;
    case RVK_ISA_AVX2: return 2;
    case RVK_ISA_AVX512: return 3;
    default: return 1;  // SSSE3, NEON
  }
}
}  // namespace

std::vector<int32_t> supported_isas() {
  // The restriction the process started with (RVK_ISA, read once by the library) also limits
  // which ISAs the tests instantiate: `RVK_ISA=portable rvk_tests` runs everything on the
  // portable path alone.
  static const int32_t start_limit = rvk_get_isa();
  std::vector<int32_t> out;
  const uint32_t mask = rvk_isas_supported();
  for (int32_t isa : {RVK_ISA_PORTABLE, RVK_ISA_SSSE3, RVK_ISA_AVX2, RVK_ISA_AVX512, RVK_ISA_NEON})
    if ((mask & static_cast<uint32_t>(isa)) &&
        (start_limit == RVK_ISA_AUTO || rank(isa) <= rank(start_limit)))
      out.push_back(isa);
  return out;
}

std::vector<int32_t> simd_isas() {
  std::vector<int32_t> out;
  for (int32_t isa : supported_isas())
    if (isa != RVK_ISA_PORTABLE) out.push_back(isa);
  return out;
}

std::vector<int32_t> supported_isas(int32_t kernel) {
  const int32_t paths = rvk_kernel_isas(kernel);
  std::vector<int32_t> out;
  for (int32_t isa : supported_isas())
    if (paths > 0 && (static_cast<uint32_t>(paths) & static_cast<uint32_t>(isa)))
      out.push_back(isa);
  return out;
}

std::vector<int32_t> simd_isas(int32_t kernel) {
  std::vector<int32_t> out;
  for (int32_t isa : supported_isas(kernel))
    if (isa != RVK_ISA_PORTABLE) out.push_back(isa);
  return out;
}

std::string isa_param_name(const ::testing::TestParamInfo<int32_t>& info) {
  return rvk_isa_name(info.param);
}

void ReportIsaFailure::report(int32_t isa, int32_t status) {
  ADD_FAILURE() << "cannot select ISA " << rvk_isa_name(isa) << ": " << rvk_status_string(status);
}

}  // namespace rvk_test
