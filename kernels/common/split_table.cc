// The per-pair table of the SIMD split paths (split_math::kPairTable, kernels/common/split.h):
// hue and Q of every (U, V), generated at compile time with exact integer arithmetic only, so
// that it is read-only data (.rodata) shared by every ISA. Compiled for the baseline (it holds
// data, no ISA code).
//
//  * Q = floor(sqrt(524288 r)), r = u^2 + v^2: the integer square root, found by bisection.
//  * hue = the h with (u, v) strictly inside the arc from boundary h to boundary h + 1 of
//    split_math::kHueBoundary (boundary i at (i - 1/2) * 360/256 degrees), found by bisection
//    over the boundaries: "boundary i comes before (u, v)", counter-clockwise from boundary 0,
//    is monotone in i and decided exactly by the signs of integer cross products (kHueBoundary
//    is made so that no cross product with a (u, v) != (0, 0) is 0 and each has the sign of the
//    true boundary direction's). (0, 0) gets 0.
// tests/split_table_test.cc compares every entry with a double-precision atan2 and sqrt.
//
// The table is built one V row at a time (one constant evaluation each), which keeps every
// evaluation well inside the compilers' default constexpr step limits.
#include <cstddef>
#include <utility>

#include "kernels/common/split.h"

namespace rvk {
namespace split_math {
namespace {

constexpr int64_t cross(int ax, int ay, int bx, int by) {
  return static_cast<int64_t>(ax) * by - static_cast<int64_t>(ay) * bx;
}

// (x, y) lies counter-clockwise of boundary 0 by an angle in [0, 180 degrees).
constexpr bool upper(int x, int y) {
  const int64_t c = cross(kHueBoundary[0][0], kHueBoundary[0][1], x, y);
  const int64_t d =
      static_cast<int64_t>(kHueBoundary[0][0]) * x + static_cast<int64_t>(kHueBoundary[0][1]) * y;
  return c > 0 || (c == 0 && d > 0);
}

// Boundary i is reached before (u, v) going counter-clockwise from boundary 0.
constexpr bool boundary_before(int i, int u, int v) {
  const int bx = kHueBoundary[i][0], by = kHueBoundary[i][1];
  const bool bu = upper(bx, by), pu = upper(u, v);
  if (bu != pu) return bu;
  return cross(bx, by, u, v) > 0;
}

constexpr uint32_t exact_hue(int u, int v) {
  if (u == 0 && v == 0) return 0;
  int lo = 0, hi = 256;  // boundary_before(lo) holds (boundary 0), hi is past the last one
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    if (boundary_before(mid, u, v)) lo = mid;
    else hi = mid;
  }
  return static_cast<uint32_t>(lo);
}

constexpr uint32_t isqrt(uint64_t a) {
  uint64_t lo = 0, hi = 131073;  // lo^2 <= a < hi^2 for every a <= 524288 * 32768 = 2^34
  while (hi - lo > 1) {
    const uint64_t mid = (lo + hi) / 2;
    if (mid * mid <= a) lo = mid;
    else hi = mid;
  }
  return static_cast<uint32_t>(lo);
}

struct Row {
  uint32_t e[256];
};

constexpr Row make_row(int V) {
  Row row{};
  for (int U = 0; U < 256; ++U) {
    const int u = U - 128, v = V - 128;
    const uint32_t q = isqrt(524288ull * static_cast<uint64_t>(u * u + v * v));
    row.e[U] = exact_hue(u, v) << 24 | (q < 131071u ? q : 131071u) << 7;
  }
  return row;
}

template <int V>
constexpr Row kRow = make_row(V);

template <size_t... V>
constexpr PairTable make_table(std::index_sequence<V...>) {
  const Row rows[] = {kRow<static_cast<int>(V)>...};
  PairTable t{};
  for (int v = 0; v < 256; ++v)
    for (int u = 0; u < 256; ++u) t.e[u | v << 8] = rows[v].e[u];
  return t;
}

}  // namespace

// Declared extern in split.h, so this constexpr definition has external linkage.
alignas(64) constexpr PairTable kPairTable = make_table(std::make_index_sequence<256>());

}  // namespace split_math
}  // namespace rvk
