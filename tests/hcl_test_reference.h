// The test's own restatement of SPEC §2 (HCL table), written from the SPEC text without the
// library's helpers: int64 arithmetic with explicit floor division, an integer rounded square
// root, the hue sectors spelled out, classes with the two-sided wrap rule of §1.
#ifndef RVK_TESTS_HCL_TEST_REFERENCE_H
#define RVK_TESTS_HCL_TEST_REFERENCE_H

#include <algorithm>
#include <cstdint>
#include <vector>

#include "rvk/rvk.h"

namespace rvk_test {
namespace hcl_ref {

inline int64_t floor_div(int64_t a, int64_t b) {  // b > 0
  int64_t q = a / b;
  if ((a % b) != 0 && a < 0) --q;
  return q;
}
inline int clamp255(int64_t x) { return static_cast<int>(x < 0 ? 0 : (x > 255 ? 255 : x)); }

struct Rgb {
  int r, g, b;
};
inline Rgb rgb(int Y, int U, int V) {
  const int64_t u = U - 128, v = V - 128;
  return {clamp255(Y + floor_div(91881 * v + 32768, 65536)),
          clamp255(Y + floor_div(-22554 * u - 46802 * v + 32768, 65536)),
          clamp255(Y + floor_div(116130 * u + 32768, 65536))};
}

struct Hcl {
  int h, c, l;
};
// round(sqrt(a)) for an integer a >= 0: the c with (c - 1/2)^2 < a < (c + 1/2)^2, i.e.
// c^2 - c < a <= c^2 + c, found by integer search.
inline int round_sqrt(int64_t a) {
  int64_t c = 0;
  while ((c + 1) * (c + 1) <= a) ++c;  // floor(sqrt(a)), at most 255 steps here
  if (a > c * c + c) ++c;
  return static_cast<int>(c);
}
inline Hcl hcl(int R, int G, int B) {
  const int mx = std::max(R, std::max(G, B)), mn = std::min(R, std::min(G, B)), d = mx - mn;
  Hcl o;
  o.l = (mx + mn + 1) / 2;
  o.c = round_sqrt(int64_t{R} * R + int64_t{G} * G + int64_t{B} * B - int64_t{R} * G -
                   int64_t{G} * B - int64_t{B} * R);
  if (d == 0) {
    o.h = 0;
  } else {
    int64_t off, n;
    if (mx == R) {
      off = 0;
      n = G - B;
    } else if (mx == G) {
      off = 2;
      n = B - R;
    } else {
      off = 4;
      n = R - G;
    }
    int64_t t = off * d + n;
    if (t < 0) t += 6 * d;
    o.h = static_cast<int>(floor_div(256 * t + 3 * d, 6 * d) % 256);
  }
  return o;
}

inline bool in_hue(int h, int lo, int hi) {
  return lo <= hi ? (h >= lo && h <= hi) : (h >= lo || h <= hi);
}
inline int classify(const rvk_hcl_classes& cs, const Hcl& x) {
  for (int k = 0; k < cs.count; ++k) {
    const rvk_hcl_class& c = cs.classes[k];
    if (in_hue(x.h, c.h_min, c.h_max) && x.c >= c.c_min && x.c <= c.c_max && x.l >= c.l_min &&
        x.l <= c.l_max)
      return c.id;
  }
  return 0;
}
inline int centre(int i, int b) { return i * (1 << (8 - b)) + (1 << (8 - b)) / 2; }

// H, C, L of every (Y, U, V), index (Y << 16) | (U << 8) | V; computed once per process.
struct AllHcl {
  std::vector<uint8_t> h, c, l;
};
inline const AllHcl& all_hcl() {
  static const AllHcl all = [] {
    AllHcl a;
    a.h.resize(1 << 24);
    a.c.resize(1 << 24);
    a.l.resize(1 << 24);
    for (int Y = 0; Y < 256; ++Y)
      for (int U = 0; U < 256; ++U)
        for (int V = 0; V < 256; ++V) {
          const Rgb p = rgb(Y, U, V);
          const Hcl x = hcl(p.r, p.g, p.b);
          const size_t i = (static_cast<size_t>(Y) << 16) | (U << 8) | V;
          a.h[i] = static_cast<uint8_t>(x.h);
          a.c[i] = static_cast<uint8_t>(x.c);
          a.l[i] = static_cast<uint8_t>(x.l);
        }
    return a;
  }();
  return all;
}

// The expected table for a class set and bit widths (cells classified by their centres).
inline std::vector<uint8_t> table(const rvk_hcl_classes& cs, int by, int bu, int bv) {
  const AllHcl& a = all_hcl();
  std::vector<uint8_t> t(size_t{1} << (by + bu + bv));
  for (size_t i = 0; i < t.size(); ++i) {
    const int yi = static_cast<int>(i >> (bu + bv)),
              ui = static_cast<int>((i >> bv) & ((1u << bu) - 1)),
              vi = static_cast<int>(i & ((1u << bv) - 1));
    const size_t k =
        (static_cast<size_t>(centre(yi, by)) << 16) | (centre(ui, bu) << 8) | centre(vi, bv);
    t[i] = static_cast<uint8_t>(classify(cs, {a.h[k], a.c[k], a.l[k]}));
  }
  return t;
}

}  // namespace hcl_ref
}  // namespace rvk_test

#endif
