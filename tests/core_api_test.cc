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
  std::snprintf(expect, sizeof expect, "%d.%d.%d", RVK_VERSION_MAJOR, RVK_VERSION_MINOR, RVK_VERSION_PATCH);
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
  EXPECT_STREQ(rvk_isa_name(3), "unknown");
}

TEST(CoreApi, SupportedIsASubsetOfCompiledAndHasPortable) {
  const uint32_t c = rvk_isas_compiled(), s = rvk_isas_supported();
  EXPECT_TRUE(c & RVK_ISA_PORTABLE);
  EXPECT_TRUE(s & RVK_ISA_PORTABLE);
  EXPECT_EQ(s & ~c, 0u);
  EXPECT_EQ(c & ~uint32_t(RVK_ISA_PORTABLE | RVK_ISA_SSSE3 | RVK_ISA_AVX2 | RVK_ISA_NEON), 0u);
#if defined(__x86_64__)
  EXPECT_FALSE(c & RVK_ISA_NEON);
#endif
}

TEST(CoreApi, RestrictionSelectsTheWidestAllowedPath) {
  const int32_t saved = rvk_get_isa();
  for (int32_t isa : supported_isas()) {
    ASSERT_EQ(rvk_set_isa(isa), RVK_OK);
    EXPECT_EQ(rvk_get_isa(), isa);
    EXPECT_EQ(rvk_selected_isa(RVK_KERNEL_SPLIT), isa) << rvk_isa_name(isa);
  }
  ASSERT_EQ(rvk_set_isa(RVK_ISA_AUTO), RVK_OK);
  int32_t widest = RVK_ISA_PORTABLE;  // from the CPU's mask, not the (RVK_ISA-limited) test list
  for (int32_t isa : {RVK_ISA_SSSE3, RVK_ISA_NEON, RVK_ISA_AVX2})
    if (rvk_isas_supported() & static_cast<uint32_t>(isa)) widest = isa;
  EXPECT_EQ(rvk_selected_isa(RVK_KERNEL_SPLIT), widest);
  rvk_set_isa(saved);
}

TEST(CoreApi, RestrictionErrors) {
  const int32_t saved = rvk_get_isa();
  for (int32_t bad : {-1, 3, 16, 1 << 30}) EXPECT_EQ(rvk_set_isa(bad), RVK_ERR_BAD_PARAM) << bad;
  for (int32_t isa : {RVK_ISA_SSSE3, RVK_ISA_AVX2, RVK_ISA_NEON})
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
  for (int32_t isa : {RVK_ISA_PORTABLE, RVK_ISA_SSSE3, RVK_ISA_AVX2, RVK_ISA_NEON})
    if (!std::strcmp(env, rvk_isa_name(isa)) && (rvk_isas_supported() & static_cast<uint32_t>(isa))) want = isa;
  EXPECT_EQ(rvk_get_isa(), want);
  if (want != RVK_ISA_AUTO) {
    EXPECT_EQ(rvk_selected_isa(RVK_KERNEL_SPLIT), want);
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
