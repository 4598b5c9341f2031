// A C++17 consumer of rvk (find_package(rvk), target rvk::rvk or rvk::rvk_static) through the
// header-only C++ layer rvk/rvk.hpp: views over its own buffers, RAII owners for the tables,
// errors as exceptions (rvk::error) or, where it chooses, as std::error_code.
#include <rvk/rvk.hpp>

#include <array>
#include <cstdio>
#include <vector>

int main() try {
  const int w = 640, h = 480;
  std::vector<uint8_t> frame(size_t(w) * h * 2), gray(size_t(w) * h), cls(gray.size());
  std::printf("rvk %s (ABI %d)\n", rvk_version_string(), rvk_abi_version());
  rvk::check(rvk_render_demo_frame(w, h, frame.data(), 2 * w));  // any C call, checked the same way
  const rvk::const_plane yuyv(frame.data(), 2 * w, w, h);
  rvk::split(yuyv,
             {rvk::mut_plane::over(gray, w, w, h), rvk::mut_plane::over(cls, w, w, h), {}, {}});
  std::array<long, 4> counts{};
  for (uint8_t c : cls) counts[c & 3]++;
  std::printf("split [%s]: field %ld white %ld black %ld none %ld\n",
              rvk_isa_name(rvk_selected_isa(RVK_KERNEL_SPLIT)), counts[RVK_CLASS_FIELD],
              counts[RVK_CLASS_WHITE], counts[RVK_CLASS_BLACK], counts[RVK_CLASS_NONE]);

  // HCL table (default classes, 6 bits per channel), applied to the frame.
  const rvk::hcl_table table = rvk::hcl_table::build(nullptr, 6, 6, 6);
  std::vector<uint8_t> hcl(gray.size());
  table.apply(yuyv, rvk::mut_plane::over(hcl, w, w, h));
  // CNS of the frame, histogram + Otsu of the gray plane.
  std::vector<uint8_t> grad(size_t(w) * h * 2);
  const rvk::const_plane g = rvk::mut_plane::over(gray, w, w, h);
  rvk::cns(g, rvk::mut_plane::over(grad, 2 * w, w, h));
  const rvk_otsu_result otsu = rvk::otsu(g);
  // Ball table from the procedural ball, then one candidate check.
  const rvk::ball_table balls = rvk::ball_table::generate_preset(RVK_BALL_GRID_BHUMAN2016);
  const rvk_ball_check_result res =
      balls.check(g, {130.0 * w / 640 - 0.5, 420.0 * h / 480 - 0.5, 40.0 * h / 480});
  // The no-throw style: a missing file is a status, with the reason beside it.
  std::error_code ec;
  rvk::ball_table::load_file("/nonexistent/balls.rvkball", ec);
  std::printf(
      "hcl centre class %d, cns centre (%d, %d), otsu t %d, ball table %u patterns, verdict %d\n",
      hcl[(h / 2) * w + w / 2], grad[(h / 2) * 2 * w + w] - 128,
      grad[(h / 2) * 2 * w + w + 1] - 128, otsu.threshold, balls.count(), res.verdict);
  std::printf("load_file of a missing file: %s (%s)\n", ec.message().c_str(),
              rvk::last_error_detail().c_str());
  return ec.value() == RVK_ERR_IO ? 0 : 1;
} catch (const rvk::error& e) {
  std::fprintf(stderr, "rvk: %s\n", e.what());
  return 1;
}
