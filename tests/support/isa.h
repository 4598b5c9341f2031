// Per-ISA test instantiation (Highway style): one test body, run once per ISA path that this
// build compiled and this CPU supports. The fixture restricts the library to that ISA and checks
// that the kernel really selected it.
#ifndef RVK_TESTS_SUPPORT_ISA_H
#define RVK_TESTS_SUPPORT_ISA_H

#include <gtest/gtest.h>

#include <string>
#include <initializer_list>
#include <vector>

#include "rvk/rvk.h"
#include "tests/support/scoped_isa.h"

namespace rvk_test {

// Every supported ISA bit, portable first.
std::vector<int32_t> supported_isas();
// Supported ISAs other than portable (the ones compared against the reference).
std::vector<int32_t> simd_isas();
// The same, only those that `kernel` (RVK_KERNEL_*) has a path for: a per-ISA test of a kernel
// runs once per path of that kernel, never twice on one path under two names.
std::vector<int32_t> supported_isas(int32_t kernel);
std::vector<int32_t> simd_isas(int32_t kernel);
std::string isa_param_name(const ::testing::TestParamInfo<int32_t>& info);

// What a refused ISA restriction means in a test: a failure of the current test.
struct ReportIsaFailure {
  static void report(int32_t isa, int32_t status);
};
// Restricts the library to one ISA for the lifetime of the object (the class shared with the
// benchmarks: tests/support/scoped_isa.h); a refusal fails the test.
using ScopedIsa = ::rvk_support::ScopedIsa<ReportIsaFailure>;

// The thread count a test asks the library for: `wanted`, except 1 (the calling thread) under
// emulation, where qemu-aarch64 7.2 (Debian 12) hangs in pthread_create on this kind of host.
// Tests of the threading itself skip there (kEmulated).
#if defined(RVK_TEST_EMULATED)
constexpr bool kEmulated = true;
#else
constexpr bool kEmulated = false;
#endif
constexpr int32_t test_threads(int32_t wanted) { return kEmulated ? 1 : wanted; }

// Fixture for tests parameterised by ISA: GetParam() is an RVK_ISA_* bit.
class IsaTest : public ::testing::TestWithParam<int32_t> {
 protected:
  int32_t isa() const { return GetParam(); }
};

}  // namespace rvk_test

// Instantiates a parameterised suite over every supported SIMD path of `kernel` (none: the suite
// is reported as not instantiated, which GoogleTest allows by the macro below).
#define RVK_INSTANTIATE_FOR_SIMD_ISAS(suite, kernel)                                       \
  GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(suite);                                    \
  INSTANTIATE_TEST_SUITE_P(Isa, suite, ::testing::ValuesIn(::rvk_test::simd_isas(kernel)), \
                           ::rvk_test::isa_param_name)
// ... over every supported path of `kernel`, portable included.
#define RVK_INSTANTIATE_FOR_ALL_ISAS(suite, kernel)                                             \
  INSTANTIATE_TEST_SUITE_P(Isa, suite, ::testing::ValuesIn(::rvk_test::supported_isas(kernel)), \
                           ::rvk_test::isa_param_name)

#endif
