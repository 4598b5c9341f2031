// The 20 ball sample points of SPEC §5 and the pattern bit order. Compiled for the baseline.
#ifndef RVK_KERNELS_BALL_SAMPLES_H
#define RVK_KERNELS_BALL_SAMPLES_H

#include <cstdint>

namespace rvk {
namespace ball {

constexpr int kSampleCount = 20;
constexpr uint32_t kPatternCount = 1u << kSampleCount;  // 2^20 patterns
constexpr uint32_t kPatternMask = kPatternCount - 1u;

// Unit vectors in camera axes (x right, y down, z forward; the cap faces the camera), in the
// SPEC's order. Sample i is bit (19 - i) of a pattern.
struct Sample {
  double x, y, z;
};

constexpr Sample kSamples[kSampleCount] = {
    {0, -0.7071067811865476, -0.7071067811865476},
    {0.30290544652768625, -0.6738873386790492, -0.6738873386790492},
    {0.5773502691896258, -0.5773502691896258, -0.5773502691896258},
    {-0.30290544652768625, -0.6738873386790492, -0.6738873386790492},
    {-0.5773502691896258, -0.5773502691896258, -0.5773502691896258},
    {0.7071067811865476, 0, -0.7071067811865476},
    {0.6738873386790492, 0.30290544652768625, -0.6738873386790492},
    {0.6738873386790492, -0.30290544652768625, -0.6738873386790492},
    {-0.7071067811865476, 0, -0.7071067811865476},
    {-0.6738873386790492, 0.30290544652768625, -0.6738873386790492},
    {-0.6738873386790492, -0.30290544652768625, -0.6738873386790492},
    {0, -0.38268343236508984, -0.9238795325112867},
    {0.32505758367186816, -0.32505758367186816, -0.8880738339771151},
    {0, 0, -1.0},
    {-0.32505758367186816, -0.32505758367186816, -0.8880738339771151},
    {0.38268343236508984, 0, -0.9238795325112867},
    {0.32505758367186816, 0.32505758367186816, -0.8880738339771151},
    {0, 0.38268343236508984, -0.9238795325112867},
    {-0.32505758367186816, 0.32505758367186816, -0.8880738339771151},
    {-0.38268343236508984, 0, -0.9238795325112867},
};

// The bit of sample i in a pattern.
constexpr uint32_t sample_bit(int i) { return 1u << (kSampleCount - 1 - i); }

// Pattern from 20 flags (nonzero = white), flags[0] = sample 0: bits = (bits << 1) | white_i.
inline uint32_t pattern_from_bits(const uint8_t* white) {
  uint32_t bits = 0;
  for (int i = 0; i < kSampleCount; ++i) bits = (bits << 1) | (white[i] ? 1u : 0u);
  return bits;
}

// The same from a "white" predicate (bool or int result) evaluated per sample index 0 ... 19.
template <class WhiteFn>
inline uint32_t pattern_from_fn(WhiteFn&& white) {
  uint32_t bits = 0;
  for (int i = 0; i < kSampleCount; ++i) bits = (bits << 1) | (white(i) ? 1u : 0u);
  return bits;
}

// Whether sample i is white in a pattern.
constexpr bool pattern_white(uint32_t pattern, int i) { return (pattern & sample_bit(i)) != 0; }

// FNV-1a 64 over the 60 doubles' little-endian IEEE bytes (x0, y0, z0, x1, ...): the sample
// hash a serialized table carries.
uint64_t sample_hash();

}  // namespace ball
}  // namespace rvk

#endif  // RVK_KERNELS_BALL_SAMPLES_H
