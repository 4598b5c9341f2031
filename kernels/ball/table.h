// The ball-pattern table behind the opaque rvk_ball_table: a 2^20-bit set and the parameters
// it was generated with. Compiled for the baseline only.
#ifndef RVK_KERNELS_BALL_TABLE_H
#define RVK_KERNELS_BALL_TABLE_H

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "kernels/ball/samples.h"
#include "rvk/rvk.h"

namespace rvk {
namespace ball {

constexpr size_t kSetWords = kPatternCount / 64;  // 16384 words = 128 KiB

// A pattern set, one bit per pattern (bit p & 63 of word p >> 6).
struct PatternSet {
  uint64_t words[kSetWords];

  void clear() { std::memset(words, 0, sizeof words); }
  void insert(uint32_t p) { words[p >> 6] |= uint64_t{1} << (p & 63); }
  bool contains(uint32_t p) const { return (words[p >> 6] >> (p & 63)) & 1u; }
  void unite(const PatternSet& o) {
    for (size_t i = 0; i < kSetWords; ++i) words[i] |= o.words[i];
  }
  uint32_t count() const {
    uint32_t n = 0;
    for (size_t i = 0; i < kSetWords; ++i)
      n += static_cast<uint32_t>(__builtin_popcountll(words[i]));
    return n;
  }
};

// FNV-1a 64.
constexpr uint64_t kFnvOffset = 0xcbf29ce484222325ull;
constexpr uint64_t kFnvPrime = 0x100000001b3ull;
inline uint64_t fnv1a(const void* data, size_t n, uint64_t h = kFnvOffset) {
  const uint8_t* p = static_cast<const uint8_t*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * kFnvPrime;
  return h;
}

}  // namespace ball
}  // namespace rvk

struct rvk_ball_table {
  rvk::ball::PatternSet set;
  rvk_ball_table_info info;  // pattern_count is refreshed on read
};

#endif  // RVK_KERNELS_BALL_TABLE_H
