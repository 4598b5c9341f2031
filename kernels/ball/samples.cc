// Sample hash of SPEC §5's sample points.
#include <cstring>

#include "kernels/ball/samples.h"
#include "kernels/ball/table.h"

namespace rvk {
namespace ball {

uint64_t sample_hash() {
  uint64_t h = kFnvOffset;
  for (const Sample& s : kSamples) {
    const double v[3] = {s.x, s.y, s.z};
    for (double d : v) {
      uint64_t bits;
      std::memcpy(&bits, &d, sizeof bits);
      uint8_t le[8];
      for (int k = 0; k < 8; ++k) le[k] = static_cast<uint8_t>(bits >> (8 * k));
      h = fnv1a(le, 8, h);
    }
  }
  return h;
}

}  // namespace ball
}  // namespace rvk
