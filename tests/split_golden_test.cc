// Golden outputs of the split on every real frame: tests/golden/split.sha256 holds SHA-256
// hashes of each output plane at default parameters. The file is produced from the independent
// restatement (tests/support/split_reference), never from the library: run
//   RVK_WRITE_GOLDEN=1 build/tests/rvk_tests --gtest_filter='*SplitGolden*'
// to rewrite it after a deliberate SPEC change. Every ISA must reproduce every hash.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "tests/support/frames.h"
#include "tests/support/isa.h"
#include "tests/support/sha256.h"
#include "tests/support/split_reference.h"

namespace rvk_test {
namespace {

const char* kOutputs[] = {"gray", "class", "saturation", "hue"};

std::string golden_path() { return std::string(RVK_SOURCE_DIR) + "/tests/golden/split.sha256"; }

// key "frame output" -> hex hash
std::map<std::string, std::string> read_golden() {
  std::map<std::string, std::string> m;
  std::ifstream f(golden_path());
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::string hash, frame, output;
    if (in >> hash >> frame >> output) m[frame + " " + output] = hash;
  }
  return m;
}

TEST(SplitGolden, FileIsFromTheRestatement) {
  RVK_REQUIRE_SHARED_DATA();
  const std::vector<Frame> frames = real_frames();
  ASSERT_FALSE(frames.empty());
  rvk_split_params p;
  p.struct_size = sizeof p;
  rvk_split_params_default(&p);
  std::ostringstream text;
  text << "# SHA-256 of rvk_yuv422_split outputs (W*H bytes, row by row) at default parameters,\n"
       << "# YUYV input, for ../shared/data/real/*.yuyv; computed by "
          "tests/support/split_reference.\n";
  std::map<std::string, std::string> computed;
  for (const Frame& f : frames) {
    const RefPlanes r = ref_split(f.yuyv.data(), f.width, f.height, RVK_FORMAT_YUYV, p);
    const std::vector<uint8_t>* planes[] = {&r.gray, &r.cls, &r.sat, &r.hue};
    for (int i = 0; i < 4; ++i) {
      const std::string h = sha256_hex(planes[i]->data(), planes[i]->size());
      computed[f.name + " " + kOutputs[i]] = h;
      text << h << "  " << f.name << "  " << kOutputs[i] << "\n";
    }
  }
  if (std::getenv("RVK_WRITE_GOLDEN")) {
    std::ofstream(golden_path()) << text.str();
    GTEST_SKIP() << "wrote " << golden_path();
  }
  EXPECT_EQ(read_golden(), computed) << "tests/golden/split.sha256 is stale or damaged";
}

class SplitGolden : public IsaTest {};

TEST_P(SplitGolden, EveryOutputOfEveryFrame) {
  RVK_REQUIRE_SHARED_DATA();
  const std::map<std::string, std::string> golden = read_golden();
  ASSERT_FALSE(golden.empty()) << "missing " << golden_path();
  ScopedIsa scope(isa());
  for (const Frame& f : real_frames()) {
    const size_t n = static_cast<size_t>(f.width) * f.height;
    std::vector<uint8_t> planes[4] = {std::vector<uint8_t>(n), std::vector<uint8_t>(n),
                                      std::vector<uint8_t>(n), std::vector<uint8_t>(n)};
    ASSERT_EQ(rvk_yuv422_split(f.yuyv.data(), 2 * f.width, f.width, f.height, RVK_FORMAT_YUYV,
                               nullptr, planes[0].data(), f.width, planes[1].data(), f.width,
                               planes[2].data(), f.width, planes[3].data(), f.width),
              RVK_OK);
    for (int i = 0; i < 4; ++i) {
      const auto it = golden.find(f.name + " " + kOutputs[i]);
      ASSERT_NE(it, golden.end()) << "no golden hash for " << f.name << " " << kOutputs[i];
      EXPECT_EQ(sha256_hex(planes[i].data(), n), it->second) << f.name << " " << kOutputs[i];
    }
  }
}

RVK_INSTANTIATE_FOR_ALL_ISAS(SplitGolden, RVK_KERNEL_SPLIT);

}  // namespace
}  // namespace rvk_test
