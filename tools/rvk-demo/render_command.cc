// `rvk-demo render-demo-frame [--size WxH] OUT.yuyv`: writes rvk's built-in synthetic frame as
// raw YUYV (to feed other tools, or the Python bindings, without ../shared).
#include <cstdio>
#include <cstring>
#include <string>

#include "tools/rvk-demo/demo.h"

namespace {

int render_demo_frame(int argc, char** argv) {
  int w = 640, h = 480;
  std::string out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    char tail = 0;
    if (a == "--help" || a == "-h") {
      std::printf(
          "usage: rvk-demo render-demo-frame [--size WxH] OUT.yuyv\n"
          "Writes rvk_render_demo_frame's picture (default 640x480) as raw YUYV.\n");
      return 0;
    } else if (a == "--size" && i + 1 < argc &&
               std::sscanf(argv[i + 1], "%dx%d%c", &w, &h, &tail) == 2) {
      ++i;
    } else if (out.empty() && !a.empty() && a[0] != '-') {
      out = a;
    } else {
      std::fprintf(stderr, "rvk-demo render-demo-frame: bad argument '%s' (see --help)\n",
                   a.c_str());
      return 2;
    }
  }
  if (out.empty()) {
    std::fprintf(stderr, "rvk-demo render-demo-frame: no output file (see --help)\n");
    return 2;
  }
  if (w <= 0 || h <= 0 || static_cast<long long>(w) * h > (1LL << 28)) {
    std::fprintf(stderr, "rvk-demo render-demo-frame: %s\n", rvk_status_string(RVK_ERR_BAD_SIZE));
    return 1;
  }
  std::vector<uint8_t> frame(2 * static_cast<size_t>(w) * h);
  const int32_t st = rvk_render_demo_frame(w, h, frame.data(), 2 * static_cast<int64_t>(w));
  if (st != RVK_OK) {
    std::fprintf(stderr, "rvk-demo render-demo-frame: %s\n", rvk_status_string(st));
    return 1;
  }
  FILE* f = std::fopen(out.c_str(), "wb");
  const bool ok = f && std::fwrite(frame.data(), 1, frame.size(), f) == frame.size();
  if (f && std::fclose(f) != 0) return 1;
  if (!ok) {
    std::fprintf(stderr, "rvk-demo render-demo-frame: %s: %s\n", out.c_str(),
                 rvk_status_string(RVK_ERR_IO));
    return 1;
  }
  std::printf("wrote %s (%dx%d YUYV, %zu bytes)\n", out.c_str(), w, h, frame.size());
  return 0;
}

rvk_demo::CommandRegistrar render_cmd("render-demo-frame",
                                      "write the built-in synthetic frame as .yuyv",
                                      render_demo_frame);

}  // namespace
