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

  // HCL table (default classes, 6 bits per channel), applied to the frame.
  int64_t table_bytes = 0;
  check(rvk_hcl_table_size(6, 6, 6, &table_bytes), "hcl size");
  std::vector<uint8_t> table(static_cast<size_t>(table_bytes)), hcl(gray.size());
  check(rvk_hcl_table_build(nullptr, 6, 6, 6, 0, table.data(), table_bytes), "hcl build");
  check(rvk_hcl_apply(frame.data(), 2 * w, w, h, RVK_FORMAT_YUYV, table.data(), table_bytes, 6, 6, 6, hcl.data(), w),
        "hcl apply");
  // CNS of the frame, histogram + Otsu of the gray plane.
  std::vector<uint8_t> grad(size_t(w) * h * 2);
  check(rvk_cns(gray.data(), w, w, h, nullptr, grad.data(), 2 * w), "cns");
  rvk_otsu_result otsu{};
  otsu.struct_size = sizeof otsu;
  check(rvk_otsu_plane(gray.data(), w, w, h, nullptr, &otsu), "otsu");
  // Ball table from the procedural ball, then one candidate check.
  rvk_ball_table* balls = nullptr;
  check(rvk_ball_table_create(&balls), "ball table");
  rvk_ball_grid grid;
  grid.struct_size = sizeof grid;
  check(rvk_ball_grid_preset(RVK_BALL_GRID_BHUMAN2016, &grid), "grid");
  check(rvk_ball_table_generate(balls, nullptr, &grid, 0, nullptr, nullptr), "generate");
  const rvk_ball_candidate cand{130.0 * w / 640 - 0.5, 420.0 * h / 480 - 0.5, 40.0 * h / 480};
  rvk_ball_check_result res{};
  res.struct_size = sizeof res;
  check(rvk_ball_check(gray.data(), w, w, h, balls, &cand, nullptr, &res), "ball check");
  uint32_t patterns = 0;
  check(rvk_ball_table_count(balls, &patterns), "count");
  rvk_ball_table_destroy(balls);
  std::printf("hcl centre class %d, cns centre (%d, %d), otsu t %d, ball table %u patterns, verdict %d\n",
              hcl[(h / 2) * w + w / 2], grad[(h / 2) * 2 * w + w] - 128, grad[(h / 2) * 2 * w + w + 1] - 128,
              otsu.threshold, patterns, res.verdict);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "%s\n", e.what());
  return 1;
}
