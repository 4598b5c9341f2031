// Version, status strings and ISA introspection/restriction of the C ABI.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <set>
#include <string>

#include "tests/support/isa.h"

namespace rvk_test {
namespace {

TEST(CoreApi, Version) {
  EXPECT_STREQ(rvk_version_string(), RVK_VERSION_STRING);
  EXPECT_EQ(rvk_abi_version(), RVK_ABI_VERSION);
  char expect[64];
  std::snprintf(expect, sizeof expect, "%d.%d.%d", RVK_VERSION_MAJOR, RVK_VERSION_MINOR,
                RVK_VERSION_PATCH);
  EXPECT_STREQ(rvk_version_string(), expect);
}

TEST(CoreApi, EveryStatusHasItsOwnName) {
  std::set<std::string> names;
  for (int32_t s = 0; s >= RVK_ERR_CANCELLED; --s) {
    const std::string name = rvk_status_string(s);
    EXPECT_NE(name, "unknown rvk status") << s;
    EXPECT_EQ(name.rfind("RVK_", 0), 0u) << name;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), static_cast<size_t>(1 - RVK_ERR_CANCELLED));
  EXPECT_STREQ(rvk_status_string(1), "unknown rvk status");
  EXPECT_STREQ(rvk_status_string(-1000), "unknown rvk status");
}

TEST(CoreApi, IsaNames) {
  EXPECT_STREQ(rvk_isa_name(RVK_ISA_AUTO), "auto");
  EXPECT_STREQ(rvk_isa_name(RVK_ISA_PORTABLE), "portable");
  EXPECT_STREQ(rvk_isa_name(RVK_ISA_SSSE3), "ssse3");
  EXPECT_STREQ(rvk_isa_name(RVK_ISA_AVX2), "avx2");
  EXPECT_STREQ(rvk_isa_name(RVK_ISA_NEON), "neon");
  EXPECT_STREQ(rvk_isa_name(RVK_ISA_AVX512), "avx512");
  EXPECT_STREQ(rvk_isa_name(3), "unknown");
  EXPECT_STREQ(rvk_isa_name(32), "unknown");
}

TEST(CoreApi, SupportedIsASubsetOfCompiledAndHasPortable) {
  const uint32_t c = rvk_isas_compiled(), s = rvk_isas_supported();
  EXPECT_TRUE(c & RVK_ISA_PORTABLE);
  EXPECT_TRUE(s & RVK_ISA_PORTABLE);
  EXPECT_EQ(s & ~c, 0u);
  EXPECT_EQ(c & ~uint32_t(RVK_ISA_PORTABLE | RVK_ISA_SSSE3 | RVK_ISA_AVX2 | RVK_ISA_NEON |
                          RVK_ISA_AVX512),
            0u);
#if defined(__x86_64__)
  EXPECT_FALSE(c & RVK_ISA_NEON);
#else
  EXPECT_FALSE(c & (RVK_ISA_SSSE3 | RVK_ISA_AVX2 | RVK_ISA_AVX512));
#endif
  // AVX-512 is only ever offered on top of AVX2 (its paths assume it).
  if (s & RVK_ISA_AVX512) {
    EXPECT_TRUE(s & RVK_ISA_AVX2);
  }
}

// The widest path of `kernel` no wider than `limit`, from the paths the kernel reports.
int32_t expected_path(int32_t kernel, int32_t limit) {
  const uint32_t paths = static_cast<uint32_t>(rvk_kernel_isas(kernel)) & rvk_isas_supported();
  auto rank = [](int32_t isa) {
    return isa == RVK_ISA_PORTABLE ? 0 : isa == RVK_ISA_AVX2 ? 2 : isa == RVK_ISA_AVX512 ? 3 : 1;
  };
  int32_t best = RVK_ISA_PORTABLE;
  for (int32_t isa : {RVK_ISA_SSSE3, RVK_ISA_NEON, RVK_ISA_AVX2, RVK_ISA_AVX512})
    if ((paths & static_cast<uint32_t>(isa)) &&
        (limit == RVK_ISA_AUTO || rank(isa) <= rank(limit)) && rank(isa) > rank(best))
      best = isa;
  return best;
}

TEST(CoreApi, KernelIsas) {
  for (int32_t k = RVK_KERNEL_SPLIT; k <= RVK_KERNEL_BALL_FIT; ++k) {
    const int32_t paths = rvk_kernel_isas(k);
    ASSERT_GT(paths, 0) << k;
    EXPECT_TRUE(paths & RVK_ISA_PORTABLE) << k;
    EXPECT_EQ(static_cast<uint32_t>(paths) & ~rvk_isas_compiled(), 0u) << k;
  }
  // Portable-only families say so (rvk.h documents them as portable).
  EXPECT_EQ(rvk_kernel_isas(RVK_KERNEL_BALL_CHECK), RVK_ISA_PORTABLE);
  EXPECT_EQ(rvk_kernel_isas(RVK_KERNEL_HCL_PLANES), RVK_ISA_PORTABLE);
  for (int32_t bad : {0, -1, RVK_KERNEL_BALL_FIT + 1, 1000}) {
    EXPECT_EQ(rvk_kernel_isas(bad), RVK_ERR_BAD_PARAM) << bad;
    EXPECT_EQ(rvk_selected_isa(bad), RVK_ERR_BAD_PARAM) << bad;
  }
}

// Every kernel under every restriction takes its widest path no wider than the restriction (a
// kernel without an AVX-512 path runs AVX2 under "avx512").
TEST(CoreApi, EveryKernelFollowsTheRestriction) {
  const int32_t saved = rvk_get_isa();
  for (int32_t limit : supported_isas()) {
    ASSERT_EQ(rvk_set_isa(limit), RVK_OK);
    for (int32_t k = RVK_KERNEL_SPLIT; k <= RVK_KERNEL_BALL_FIT; ++k)
      EXPECT_EQ(rvk_selected_isa(k), expected_path(k, limit))
          << rvk_isa_name(limit) << " kernel " << k;
  }
  rvk_set_isa(saved);
}

TEST(CoreApi, RestrictionSelectsTheWidestAllowedPath) {
  const int32_t saved = rvk_get_isa();
  for (int32_t isa : supported_isas(RVK_KERNEL_SPLIT)) {
    ASSERT_EQ(rvk_set_isa(isa), RVK_OK);
    EXPECT_EQ(rvk_get_isa(), isa);
    EXPECT_EQ(rvk_selected_isa(RVK_KERNEL_SPLIT), isa) << rvk_isa_name(isa);
  }
  ASSERT_EQ(rvk_set_isa(RVK_ISA_AUTO), RVK_OK);
  // from the CPU's mask, not the (RVK_ISA-limited) test list
  EXPECT_EQ(rvk_selected_isa(RVK_KERNEL_SPLIT), expected_path(RVK_KERNEL_SPLIT, RVK_ISA_AUTO));
  rvk_set_isa(saved);
}

TEST(CoreApi, RestrictionErrors) {
  const int32_t saved = rvk_get_isa();
  for (int32_t bad : {-1, 3, 32, 1 << 30}) EXPECT_EQ(rvk_set_isa(bad), RVK_ERR_BAD_PARAM) << bad;
  for (int32_t isa : {RVK_ISA_SSSE3, RVK_ISA_AVX2, RVK_ISA_NEON, RVK_ISA_AVX512})
    if (!(rvk_isas_supported() & static_cast<uint32_t>(isa))) {
      EXPECT_EQ(rvk_set_isa(isa), RVK_ERR_UNSUPPORTED_ISA) << rvk_isa_name(isa);
    }
  EXPECT_EQ(rvk_get_isa(), saved);
  EXPECT_EQ(rvk_selected_isa(0), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(rvk_selected_isa(1000), RVK_ERR_BAD_PARAM);
}

// Run by ctest with RVK_ISA set (tests/isa_env.cmake): the library must start restricted.
TEST(CoreApi, EnvironmentRestriction) {
  const char* env = std::getenv("RVK_ISA");
  if (!env) GTEST_SKIP() << "RVK_ISA not set (ctest runs this with it set)";
  int32_t want = RVK_ISA_AUTO;
  for (int32_t isa : {RVK_ISA_PORTABLE, RVK_ISA_SSSE3, RVK_ISA_AVX2, RVK_ISA_NEON, RVK_ISA_AVX512})
    if (!std::strcmp(env, rvk_isa_name(isa)) && (rvk_isas_supported() & static_cast<uint32_t>(isa)))
      want = isa;
  EXPECT_EQ(rvk_get_isa(), want);
  if (want != RVK_ISA_AUTO) {
    EXPECT_EQ(rvk_selected_isa(RVK_KERNEL_SPLIT), expected_path(RVK_KERNEL_SPLIT, want));
  }
}

// Run under emulated robot CPUs (tests/emulated_cpu.cmake) with RVK_EXPECT_BEST_ISA=ssse3: the
// CPU detection must offer exactly that as the widest path (no AVX2 on a NAO's Atom).
TEST(CoreApi, ExpectedBestIsa) {
  const char* want = std::getenv("RVK_EXPECT_BEST_ISA");
  if (!want) GTEST_SKIP() << "RVK_EXPECT_BEST_ISA not set (the emulated-CPU runs set it)";
  EXPECT_STREQ(rvk_isa_name(supported_isas().back()), want);
  EXPECT_STREQ(rvk_isa_name(rvk_selected_isa(RVK_KERNEL_SPLIT)), want);
}

}  // namespace
}  // namespace rvk_test
