#include "tests/stress/stress_jobs.h"

#include <rvk/rvk.h>

namespace rvk_stress {
namespace {

int32_t split_job(uint32_t seed, std::vector<uint8_t>* out) {
  const int32_t w = 2 * (8 + seed % 200), h = 1 + seed % 23;
  std::vector<uint8_t> frame(size_t(w) * h * 2);
  if (seed % 3 == 0) {
    rvk_render_demo_frame(w < 16 ? 16 : w, h < 16 ? 16 : h, nullptr, 0);  // an error path too
  }
  fill(&frame, seed);
  out->assign(size_t(w) * h * 4, 0);
  uint8_t* o = out->data();
  const size_t n = size_t(w) * h;
  return rvk_yuv422_split(frame.data(), 2 * w, w, h, seed & 1 ? RVK_FORMAT_YUYV : RVK_FORMAT_UYVY, nullptr, o, w,
                          o + n, w, o + 2 * n, w, o + 3 * n, w);
}

}  // namespace

const std::vector<Job>& all_jobs() {
  static const std::vector<Job> jobs = {
      {"split", split_job},
  };
  return jobs;
}

}  // namespace rvk_stress
