// One job per kernel family for the stress test: deterministic inputs from a seed, all outputs
// appended to *out, the status returned.
#ifndef RVK_TESTS_STRESS_STRESS_JOBS_H
#define RVK_TESTS_STRESS_STRESS_JOBS_H

#include <cstdint>
#include <vector>

namespace rvk_stress {

struct Job {
  const char* name;
  int32_t (*run)(uint32_t seed, std::vector<uint8_t>* out);
};

const std::vector<Job>& all_jobs();

// Deterministic pseudo-random bytes.
inline void fill(std::vector<uint8_t>* v, uint32_t seed) {
  uint32_t x = seed * 2654435761u + 12345u;
  for (uint8_t& b : *v) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    b = static_cast<uint8_t>(x >> 24);
  }
}

}  // namespace rvk_stress

#endif
