// Shared by the CNS tests: an independent restatement of SPEC §3 (written from the SPEC, not
// from the library: integer sums in int64, k by its definition with __int128 products) and
// image generators.
#ifndef RVK_TESTS_CNS_TEST_UTIL_H
#define RVK_TESTS_CNS_TEST_UTIL_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "rvk/rvk.h"

namespace cns_test {

// SPEC §3 g(s): the largest k >= 0 with k == 0 or (2k-1)^2 V <= 131072 s^2, by bisection on
// the definition (monotone in k), clamped to 127, signed like s; 0 when V == 0.
inline int spec_g(int64_t s, int64_t v) {
  if (v == 0) return 0;
  const __int128 rhs = static_cast<__int128>(131072) * s * s;
  int64_t lo = 0, hi = 1 << 18;  // C(lo) holds; C(hi) fails: (2^19 - 1)^2 > 131072 * 1020^2
  while (hi - lo > 1) {
    const int64_t mid = (lo + hi) / 2;
    const __int128 lhs = static_cast<__int128>(2 * mid - 1) * (2 * mid - 1) * v;
    if (lhs <= rhs) lo = mid;
    else hi = mid;
  }
  const int64_t k = lo > 127 ? 127 : lo;
  return static_cast<int>(s < 0 ? -k : k);
}

// The same in double precision: round(|s| sqrt(32768 / V)), halves away from zero. Equal to
// spec_g except within ~1e-9 of a half (checked against spec_g in the tests).
inline int double_g(int64_t s, int64_t v) {
  if (v == 0) return 0;
  const double t = std::fabs(static_cast<double>(s)) * std::sqrt(32768.0 / static_cast<double>(v));
  double k = std::floor(t + 0.5);
  if (k > 127) k = 127;
  return static_cast<int>(s < 0 ? -k : k);
}

// The whole-image restatement: 2 bytes per pixel, stride 2*w.
inline std::vector<uint8_t> spec_cns(const uint8_t* src, int64_t stride, int w, int h, int sigma) {
  std::vector<uint8_t> out(2 * static_cast<size_t>(w) * h, 128);
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      int64_t sx = 0, sy = 0, s1 = 0, s2 = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int64_t i = src[(y + dy) * stride + x + dx];
          const int64_t wx = dx == 0 ? 2 : 1, wy = dy == 0 ? 2 : 1;
          sx += dx * wy * i;  // Kx = [1 2 1]^T [-1 0 1]
          sy += dy * wx * i;
          s1 += wx * wy * i;
          s2 += wx * wy * i * i;
        }
      const int64_t v = 16 * s2 - s1 * s1 + 256 * static_cast<int64_t>(sigma) * sigma;
      out[2 * (static_cast<size_t>(y) * w + x)] = static_cast<uint8_t>(spec_g(sx, v) + 128);
      out[2 * (static_cast<size_t>(y) * w + x) + 1] = static_cast<uint8_t>(spec_g(sy, v) + 128);
    }
  return out;
}

enum Pattern {
  kRandom,
  kFlat0,
  kFlat255,
  kRampX,
  kRampY,
  kStepX,
  kStepY,
  kChecker,
  kExtremes,
  kNoisyRamp,
  kPatternCount
};

inline const char* pattern_name(int p) {
  static const char* names[] = {"random", "flat0", "flat255", "rampx",    "rampy",
                                "stepx",  "stepy", "checker", "extremes", "noisyramp"};
  return names[p];
}

inline uint8_t pattern_pixel(int p, int x, int y, std::mt19937& rng) {
  switch (p) {
    case kRandom: return static_cast<uint8_t>(rng());
    case kFlat0: return 0;
    case kFlat255: return 255;
    case kRampX: return static_cast<uint8_t>(x * 3);
    case kRampY: return static_cast<uint8_t>(y * 5 + x);
    case kStepX: return (x % 11) < 5 ? 20 : 230;
    case kStepY: return (y % 3) ? 255 : 0;
    case kChecker: return ((x + y) & 1) ? 255 : 0;
    case kExtremes: return (rng() & 1) ? 255 : 0;
    default: return static_cast<uint8_t>(std::min(255, std::max(0, x * 2 + int(rng() % 7) - 3)));
  }
}

// Fills a plane of w x h pixels at `data` (stride bytes apart) with pattern p.
inline void fill(uint8_t* data, int64_t stride, int w, int h, int p, uint32_t seed) {
  std::mt19937 rng(seed);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) data[y * stride + x] = pattern_pixel(p, x, y, rng);
}

}  // namespace cns_test

#endif
