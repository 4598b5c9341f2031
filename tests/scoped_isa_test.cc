// The one ScopedIsa (tests/support/scoped_isa.h) as the tests and the benchmarks use it: it
// restricts, restores what it found (also when nested), and reports a refusal exactly once
// through its OnFailure, leaving the restriction untouched.
#include <gtest/gtest.h>

#include "rvk/rvk.h"
#include "tests/support/isa.h"
#include "tests/support/scoped_isa.h"

namespace rvk_test {
namespace {

struct CountFailures {
  static int calls;
  static int32_t last_isa, last_status;
  static void report(int32_t isa, int32_t status) {
    ++calls;
    last_isa = isa;
    last_status = status;
  }
};
int CountFailures::calls = 0;
int32_t CountFailures::last_isa = 0;
int32_t CountFailures::last_status = 0;

TEST(ScopedIsaSupport, RestrictsAndRestoresNested) {
  const int32_t start = rvk_get_isa();
  for (int32_t isa : supported_isas()) {
    {
      rvk_support::ScopedIsa<> outer(isa);
      ASSERT_TRUE(outer.ok()) << rvk_isa_name(isa);
      EXPECT_EQ(outer.status(), RVK_OK);
      EXPECT_EQ(rvk_get_isa(), isa);
      {
        ScopedIsa inner(RVK_ISA_PORTABLE);  // the tests' alias: a refusal would fail here
        EXPECT_TRUE(inner.ok());
        EXPECT_EQ(rvk_get_isa(), RVK_ISA_PORTABLE);
      }
      EXPECT_EQ(rvk_get_isa(), isa);
    }
    EXPECT_EQ(rvk_get_isa(), start);
  }
}

TEST(ScopedIsaSupport, RefusalIsReportedOnceAndChangesNothing) {
  const int32_t start = rvk_get_isa();
  CountFailures::calls = 0;
  {
    rvk_support::ScopedIsa<CountFailures> bad(3);  // two ISA bits: never a valid restriction
    EXPECT_FALSE(bad.ok());
    EXPECT_EQ(bad.status(), RVK_ERR_BAD_PARAM);
    EXPECT_EQ(CountFailures::calls, 1);
    EXPECT_EQ(CountFailures::last_isa, 3);
    EXPECT_EQ(CountFailures::last_status, RVK_ERR_BAD_PARAM);
    EXPECT_EQ(rvk_get_isa(), start);
  }
  EXPECT_EQ(CountFailures::calls, 1);
  EXPECT_EQ(rvk_get_isa(), start);
  // An ISA this CPU or build lacks: refused with RVK_ERR_UNSUPPORTED_ISA, the default policy
  // (the benchmarks') only reports it through ok().
  for (int32_t isa : {RVK_ISA_SSSE3, RVK_ISA_AVX2, RVK_ISA_AVX512, RVK_ISA_NEON}) {
    if (rvk_isas_supported() & static_cast<uint32_t>(isa)) continue;
    rvk_support::ScopedIsa<> missing(isa);
    EXPECT_FALSE(missing.ok()) << rvk_isa_name(isa);
    EXPECT_EQ(missing.status(), RVK_ERR_UNSUPPORTED_ISA) << rvk_isa_name(isa);
    EXPECT_EQ(rvk_get_isa(), start);
  }
}

}  // namespace
}  // namespace rvk_test
