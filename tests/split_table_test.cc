// The per-pair table of the SIMD split paths (kernels/common/split.h, generated at compile time
// by kernels/common/split_table.cc) against the test restatement: every one of the 65 536
// entries holds the SPEC §1 hue of its (U, V) (long-double atan2) and Q = floor(sqrt(524288 r))
// (checked by the defining inequalities), clamped to 131071, in the documented bit positions.
#include <gtest/gtest.h>

#include <cstdint>

#include "kernels/common/split.h"
#include "tests/support/split_reference.h"

namespace rvk_test {
namespace {

TEST(SplitPairTable, EveryEntryIsHueAndRootOfItsPair) {
  size_t bad = 0;
  for (int V = 0; V < 256; ++V)
    for (int U = 0; U < 256; ++U) {
      const uint32_t e = rvk::split_math::kPairTable.e[U | V << 8];
      const int64_t u = U - 128, v = V - 128, a = 524288 * (u * u + v * v);
      const int64_t q = (e >> 7) & 0x1FFFF;
      // Q = isqrt(a), except that a = 524288 * 32768 (Q = 131072) is stored as 131071.
      const bool root_ok =
          a == 524288LL * 32768 ? q == 131071 : q * q <= a && (q + 1) * (q + 1) > a;
      if ((e >> 24) != ref_hue(U, V) || !root_ok || (e & 127) != 0) {
        if (++bad <= 5)
          ADD_FAILURE() << "U=" << U << " V=" << V << " entry 0x" << std::hex << e << std::dec
                        << " want hue " << int(ref_hue(U, V));
      }
    }
  EXPECT_EQ(bad, 0u);
}

}  // namespace
}  // namespace rvk_test
