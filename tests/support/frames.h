// The real NAO frames in ../shared/data/real (never copied into the project) and the ball
// texture. Tests that need them call RVK_REQUIRE_SHARED_DATA() and are skipped with a message
// when the folder is absent.
#ifndef RVK_TESTS_SUPPORT_FRAMES_H
#define RVK_TESTS_SUPPORT_FRAMES_H

#include <cstdint>
#include <string>
#include <vector>

namespace rvk_test {

struct Frame {
  std::string name;  // file name without the directory, e.g. "naoth_tests_4602_640x480.yuyv"
  int32_t width = 0;
  int32_t height = 0;
  std::vector<uint8_t> yuyv;  // 2 * width * height bytes, YUYV
};

// ../shared beside the checkout, or $RVK_SHARED_DIR; empty if it does not exist.
std::string shared_dir();
// Every *.yuyv in shared/data/real, sorted by name (size from the name_WxH.yuyv suffix).
std::vector<Frame> real_frames();
// Reads a whole file; false if it cannot.
bool read_file(const std::string& path, std::vector<uint8_t>* out);
// Parses "..._WxH.yuyv"; false if the name has no such suffix.
bool parse_size_from_name(const std::string& name, int32_t* w, int32_t* h);

}  // namespace rvk_test

#define RVK_REQUIRE_SHARED_DATA()                                                         \
  do {                                                                                    \
    if (::rvk_test::shared_dir().empty())                                                 \
      GTEST_SKIP() << "../shared (real NAO frames) is absent; set RVK_SHARED_DIR to run"; \
  } while (0)

#endif
