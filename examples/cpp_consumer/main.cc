// A C++17 consumer of rvk (find_package(rvk), target rvk::rvk or rvk::rvk_static).
#include <rvk/rvk.h>

#include <array>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace {
void check(int32_t status, const char* what) {
  if (status != RVK_OK) throw std::runtime_error(std::string(what) + ": " + rvk_status_string(status));
}
}  // namespace

int main() try {
  const int w = 640, h = 480;
  std::vector<uint8_t> frame(size_t(w) * h * 2), gray(size_t(w) * h), cls(gray.size());
  std::printf("rvk %s (ABI %d)\n", rvk_version_string(), rvk_abi_version());
  check(rvk_render_demo_frame(w, h, frame.data(), 2 * w), "render");
  check(rvk_yuv422_split(frame.data(), 2 * w, w, h, RVK_FORMAT_YUYV, nullptr, gray.data(), w, cls.data(), w,
                         nullptr, 0, nullptr, 0),
        "split");
  std::array<long, 4> counts{};
  for (uint8_t c : cls) counts[c & 3]++;
  std::printf("split [%s]: field %ld white %ld black %ld none %ld\n",
              rvk_isa_name(rvk_selected_isa(RVK_KERNEL_SPLIT)), counts[RVK_CLASS_FIELD], counts[RVK_CLASS_WHITE],
              counts[RVK_CLASS_BLACK], counts[RVK_CLASS_NONE]);
  // (further kernel families: see below)
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "%s\n", e.what());
  return 1;
}
