// CNS golden hashes on every real frame (tests/golden/cns.sha256, lines
// "<sha256>  <frame file>  cns"): the file was generated from the test's independent
// restatement (RVK_WRITE_GOLDEN=1 rewrites it from the restatement, never from the library);
// the test checks the restatement and the library output of every ISA against it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "tests/cns_test_util.h"
#include "tests/support/frames.h"
#include "tests/support/isa.h"
#include "tests/support/sha256.h"

namespace {

std::string golden_path() { return std::string(RVK_SOURCE_DIR) + "/tests/golden/cns.sha256"; }

std::vector<uint8_t> gray_of(const rvk_test::Frame& f) {
  std::vector<uint8_t> g(static_cast<size_t>(f.width) * f.height);
  for (size_t i = 0; i < g.size(); ++i) g[i] = f.yuyv[2 * i];  // YUYV: Y at even bytes
  return g;
}

std::map<std::string, std::string> read_golden() {
  std::map<std::string, std::string> m;
  std::ifstream in(golden_path());
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string hash, name, kind;
    if (ls >> hash >> name >> kind && kind == "cns") m[name] = hash;
  }
  return m;
}

TEST(CnsGolden, RestatementMatchesTheFile) {
  RVK_REQUIRE_SHARED_DATA();
  const auto frames = rvk_test::real_frames();
  ASSERT_FALSE(frames.empty());
  const char* write = std::getenv("RVK_WRITE_GOLDEN");
  if (write && std::string(write) == "1") {
    std::ofstream out(golden_path());
    for (const auto& f : frames) {
      const auto g = gray_of(f);
      const auto ref = cns_test::spec_cns(g.data(), f.width, f.width, f.height, 10);
      out << rvk_test::sha256_hex(ref.data(), ref.size()) << "  " << f.name << "  cns\n";
    }
  }
  const auto golden = read_golden();
  for (const auto& f : frames) {
    ASSERT_TRUE(golden.count(f.name)) << f.name << " missing in " << golden_path();
    const auto g = gray_of(f);
    const auto ref = cns_test::spec_cns(g.data(), f.width, f.width, f.height, 10);
    EXPECT_EQ(rvk_test::sha256_hex(ref.data(), ref.size()), golden.at(f.name)) << f.name;
  }
}

class CnsGoldenIsa : public rvk_test::IsaTest {};

TEST_P(CnsGoldenIsa, LibraryMatchesTheFileOnEveryFrame) {
  RVK_REQUIRE_SHARED_DATA();
  rvk_test::ScopedIsa scoped(isa());
  const auto golden = read_golden();
  for (const auto& f : rvk_test::real_frames()) {
    ASSERT_TRUE(golden.count(f.name)) << f.name;
    const auto g = gray_of(f);
    std::vector<uint8_t> out(2 * g.size());
    ASSERT_EQ(rvk_cns(g.data(), f.width, f.width, f.height, nullptr, out.data(), 2 * f.width),
              RVK_OK);
    EXPECT_EQ(rvk_test::sha256_hex(out.data(), out.size()), golden.at(f.name)) << f.name;
  }
}

RVK_INSTANTIATE_FOR_ALL_ISAS(CnsGoldenIsa, RVK_KERNEL_CNS);

}  // namespace
