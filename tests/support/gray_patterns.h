// Gray test planes for the histogram tests: a plain count, and the content patterns.
#ifndef RVK_TESTS_SUPPORT_GRAY_PATTERNS_H
#define RVK_TESTS_SUPPORT_GRAY_PATTERNS_H

#include <cstdint>
#include <random>
#include <vector>

namespace rvk_test {

inline std::vector<uint32_t> count_plainly(const uint8_t* p, int64_t stride, int w, int h) {
  std::vector<uint32_t> hist(256, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) ++hist[p[y * stride + x]];
  return hist;
}

// Patterns 0 ... kGrayPatterns - 1: random, all 0, all 255, ramp, steps, runs of one random
// value, two random levels.
constexpr int kGrayPatterns = 7;
inline void fill_gray(uint8_t* p, int64_t stride, int w, int h, int pattern, std::mt19937& rng) {
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t v;
      switch (pattern) {
        case 0: v = static_cast<uint8_t>(rng()); break;
        case 1: v = 0; break;
        case 2: v = 255; break;
        case 3: v = static_cast<uint8_t>(x + 3 * y); break;
        case 4: v = static_cast<uint8_t>((x / 7) % 2 ? 200 : 20); break;
        case 5: v = static_cast<uint8_t>((rng() % 16 == 0) ? rng() : 128); break;
        default: v = static_cast<uint8_t>(rng() % 2 ? 100 : 160); break;
      }
      p[y * stride + x] = v;
    }
}

}  // namespace rvk_test

#endif  // RVK_TESTS_SUPPORT_GRAY_PATTERNS_H
