// CNS (SPEC §3) against an independent restatement: g over the (s, V) domain for every ISA
// (every |s| x every V <= 2^16, every V near each rounding boundary, random large V), the SIMD
// float-candidate scheme modelled in scalar with rsqrt at the ends of its error bound, the
// closed forms (ramp, step, flat), and whole images against the restated formula.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "kernels/common/cns.h"
#include "tests/cns_test_util.h"
#include "tests/support/isa.h"

namespace rvk {
namespace {
using GValuesFn = void (*)(const int16_t*, const int32_t*, int32_t, int8_t*);
const IsaTable<GValuesFn> kGTable = RVK_ISA_TABLE(cns_g_values);
}  // namespace
}  // namespace rvk

namespace {

using namespace cns_test;
using rvk::GValuesFn;
using rvk::kGTable;

class CnsG : public rvk_test::IsaTest {
 protected:
  // Evaluates the ISA's g on (s[i], v[i]) (padded to whole vectors).
  std::vector<int8_t> run(std::vector<int16_t> s, std::vector<int32_t> v) {
    const size_t n = s.size();
    s.resize((n + 15) / 16 * 16, 0);
    v.resize(s.size(), 1);
    std::vector<int8_t> g(s.size());
    GValuesFn fn = kGTable.get(isa());
    EXPECT_NE(fn, nullptr);
    if (fn) fn(s.data(), v.data(), static_cast<int32_t>(s.size()), g.data());
    g.resize(n);
    return g;
  }
};

// Every |s| in 0..1020 against every V in 2 s^2 .. 2 s^2 + 65536 (V >= 2 s^2 is every pair the
// sums can give, kernels/common/cns.h; t = 128 at the start), reference by the definition: for
// fixed s the unclamped k only falls as V grows, so it is walked down (exact int64 products).
TEST_P(CnsG, ExhaustiveEverySAgainstEveryVWithin65536OfTheLeast) {
  const int32_t span = 65536;
  int errors = 0;
  for (int a = 0; a <= rvk::cns_math::kMaxS && errors < 10; ++a) {
    const int32_t base = 2 * a * a;
    std::vector<int32_t> v(span + 1);
    for (int32_t i = 0; i <= span; ++i) v[i] = base + i;
    const std::vector<int16_t> s(v.size(), static_cast<int16_t>(a));
    const std::vector<int8_t> g = run(s, v);
    const int64_t rhs = 131072ll * a * a;
    int64_t k = 1 << 18;  // walked down to the largest k with (2k-1)^2 V <= rhs
    for (int32_t i = 0; i <= span; ++i) {
      int expect = 0;
      if (v[i] > 0) {
        while (k > 0 && (2 * k - 1) * (2 * k - 1) * static_cast<int64_t>(v[i]) > rhs) --k;
        expect = k > 127 ? 127 : static_cast<int>(k);
      }
      if (g[i] != expect && ++errors <= 10)
        ADD_FAILURE() << "s=" << a << " V=" << v[i] << " got " << int(g[i]) << " want " << expect;
    }
  }
}

// The V within 3 of every boundary 131072 s^2 / (2k-1)^2 (k = 1..128), both signs of s, plus
// random (s, V) over the whole reachable range (V >= 2 s^2).
std::vector<std::pair<int16_t, int32_t>> boundary_cases() {
  std::vector<std::pair<int16_t, int32_t>> c;
  for (int a = 1; a <= rvk::cns_math::kMaxS; ++a)
    for (int k = 1; k <= 128; ++k) {
      const int64_t vb = 131072ll * a * a / ((2 * k - 1) * (2 * k - 1));
      for (int64_t dv = -3; dv <= 3; ++dv) {
        const int64_t vv = vb + dv;
        if (vv < 2ll * a * a || vv > rvk::cns_math::kMaxV) continue;
        c.push_back({static_cast<int16_t>(a), static_cast<int32_t>(vv)});
        c.push_back({static_cast<int16_t>(-a), static_cast<int32_t>(vv)});
      }
    }
  std::mt19937 rng(7);
  for (int i = 0; i < 1000000; ++i) {
    const int sv = static_cast<int>(rng() % 2041) - 1020, least = 2 * sv * sv;
    c.push_back({static_cast<int16_t>(sv),
                 static_cast<int32_t>(least + rng() % (rvk::cns_math::kMaxV - least + 1))});
  }
  c.push_back({1020, rvk::cns_math::kMaxV});
  c.push_back({-1020, 2 * 1020 * 1020});
  c.push_back({0, 0});
  return c;
}

TEST_P(CnsG, ExhaustiveNearEveryBoundaryAndRandom) {
  const auto cases = boundary_cases();
  std::vector<int16_t> s;
  std::vector<int32_t> v;
  for (const auto& p : cases) {
    s.push_back(p.first);
    v.push_back(p.second);
  }
  const std::vector<int8_t> g = run(s, v);
  int errors = 0;
  for (size_t i = 0; i < cases.size() && errors < 10; ++i) {
    const int expect = spec_g(s[i], v[i]);
    if (g[i] != expect && ++errors <= 10)
      ADD_FAILURE() << "s=" << s[i] << " V=" << v[i] << " got " << int(g[i]) << " want " << expect;
  }
}

RVK_INSTANTIATE_FOR_ALL_ISAS(CnsG, RVK_KERNEL_CNS);

// The SPEC's two statements of g agree: the definition and round(|s| sqrt(32768/V)).
TEST(CnsG, ExhaustiveDefinitionEqualsRoundedSqrt) {
  for (const auto& p : boundary_cases()) {
    // Skip exact ties (131072 s^2 / V a perfect odd square / 4), where the double may be off.
    const int64_t a = std::abs(p.first), v = p.second;
    const int k = std::abs(spec_g(a, v));
    if (v > 0 && k < 127 && (2 * k + 1) * (2 * k + 1) * v == 131072 * a * a) continue;
    ASSERT_EQ(spec_g(p.first, p.second), double_g(p.first, p.second))
        << "s=" << p.first << " V=" << p.second;
  }
}

// Scalar model of the SIMD scheme of kernels/common/cns.h with the rsqrt result replaced by
// (1 + e) / sqrt(x), e anywhere in the architectural bound |e| <= 1.5 * 2^-12: the exact
// correction must absorb any such approximation (this is the argument that makes the SIMD
// paths give the same bytes on every vendor's rsqrtps). Both fraction widths (J = 8: SSSE3,
// J = 11: AVX2) are modelled, each for both halves of the lane (x, and y with kMagicY).
template <int J>
int model_g(int s, int32_t v, double e, bool y) {
  using G = rvk::cns_math::G<J>;
  const int32_t a = std::abs(s);
  const float vf = static_cast<float>(v > 1 ? v : 1);
  const float y0 = static_cast<float>((1.0 + e) / std::sqrt(static_cast<double>(vf)));
  volatile float t = vf * y0;
  t = t * y0;
  const float ee = 3.0f - t;
  volatile float r = y0 * G::kRScale;
  r = r * ee;
  volatile float tf = static_cast<float>(y ? a * 65536 : a) * r;  // y: |sy| 2^16 as it stands
  tf = tf + (y ? G::kMagicY : G::kMagic);  // rounds to the grid (round to nearest even)
  const float sum = tf;
  uint32_t bits;
  std::memcpy(&bits, &sum, sizeof bits);
  uint32_t u = bits - (y ? G::kExpBitsY : G::kExpBits);
  if (y && J == 8) u = (u + 0x4000u) & 0xFFFFu;  // the lane's high half: 0xC000 + 0x4000 wraps
  int32_t m = static_cast<int32_t>(u >> J);
  if ((u & G::kFracMask) == 0) {
    const uint32_t d = static_cast<uint32_t>(2 * m - 1);
    const uint32_t rr = 131072u * static_cast<uint32_t>(a * a) - d * d * static_cast<uint32_t>(v);
    if (static_cast<int32_t>(rr) < 0) --m;
  }
  if (m > 127) m = 127;  // the int16 -> int8 saturation
  if (v == 0) return 0;
  return s < 0 ? -m : m;
}

TEST(CnsG, ExhaustiveSimdSchemeExactForAnyRsqrtWithinItsBound) {
  const double b = 1.5 / 4096.0;
  for (double e : {-b, -0.5 * b, 0.0, 0.5 * b, b}) {
    int errors = 0;
    for (const auto& p : boundary_cases()) {
      const int expect = spec_g(p.first, p.second);
      const int g8x = model_g<8>(p.first, p.second, e, false);
      const int g8y = model_g<8>(p.first, p.second, e, true);
      const int g11x = model_g<11>(p.first, p.second, e, false);
      const int g11y = model_g<11>(p.first, p.second, e, true);
      if ((g8x != expect || g8y != expect || g11x != expect || g11y != expect) && ++errors <= 5)
        ADD_FAILURE() << "e=" << e << " s=" << p.first << " V=" << p.second << " got " << g8x
                      << ", " << g8y << " (J=8, x, y), " << g11x << ", " << g11y << " (J=11)";
    }
  }
}

// Whole images through the public API, one ISA at a time.
class CnsExact : public rvk_test::IsaTest {
 protected:
  std::vector<uint8_t> run(const std::vector<uint8_t>& img, int w, int h, int sigma) {
    rvk_test::ScopedIsa scoped(isa());
    EXPECT_EQ(rvk_selected_isa(RVK_KERNEL_CNS), isa());
    std::vector<uint8_t> out(2 * static_cast<size_t>(w) * h, 0xEE);
    rvk_cns_params p;
    p.struct_size = sizeof p;
    rvk_cns_params_default(&p);
    p.min_contrast = sigma;
    EXPECT_EQ(rvk_cns(img.data(), w, w, h, &p, out.data(), 2 * w), RVK_OK);
    return out;
  }
};

TEST_P(CnsExact, RandomAndStructuredImagesEqualTheRestatement) {
  for (int sigma : {0, 1, 10, 37, 255})
    for (int pat = 0; pat < kPatternCount; ++pat)
      for (auto wh :
           {std::pair<int, int>{1, 1}, {2, 7}, {3, 3}, {7, 2}, {37, 11}, {70, 9}, {129, 5}}) {
        const int w = wh.first, h = wh.second;
        std::vector<uint8_t> img(static_cast<size_t>(w) * h);
        fill(img.data(), w, w, h, pat, 1234 + sigma + pat);
        ASSERT_EQ(run(img, w, h, sigma), spec_cns(img.data(), w, w, h, sigma))
            << pattern_name(pat) << " " << w << "x" << h << " sigma=" << sigma;
      }
}

// SPEC §3 closed forms: ramp round(128a / sqrt(a^2 + 2 sigma^2)) (127 when clamped), step
// round(4h sqrt(32768 / (48h^2 + 256 sigma^2))) on both sides, flat 0.
TEST_P(CnsExact, ClosedForms) {
  const int w = 40, h = 6;
  for (int sigma : {0, 1, 10, 50}) {
    for (int a = 1; a <= 6; ++a) {  // horizontal ramp I = a*x + 3, and its transpose
      std::vector<uint8_t> img(w * h), imgt(h * w);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          img[y * w + x] = imgt[x * h + y] = static_cast<uint8_t>(a * x + 3);
      const double t = 128.0 * a / std::sqrt(a * a + 2.0 * sigma * sigma);
      const int expect = std::min(127, static_cast<int>(std::floor(t + 0.5)));
      const auto out = run(img, w, h, sigma), outt = run(imgt, h, w, sigma);
      for (int y = 1; y < h - 1; ++y)
        for (int x = 1; x < w - 1; ++x) {
          ASSERT_EQ(out[2 * (y * w + x)], 128 + expect) << "ramp a=" << a << " sigma=" << sigma;
          ASSERT_EQ(out[2 * (y * w + x) + 1], 128);
          ASSERT_EQ(outt[2 * (x * h + y) + 1], 128 + expect);  // transposed: gy
          ASSERT_EQ(outt[2 * (x * h + y)], 128);
        }
      if (sigma == 0) {
        EXPECT_EQ(expect, 127);
      }
    }
    for (int step : {1, 10, 100, 235}) {  // vertical step 20 -> 20 + step at x = 17
      std::vector<uint8_t> img(w * h);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) img[y * w + x] = static_cast<uint8_t>(x < 17 ? 20 : 20 + step);
      const double t =
          4.0 * step * std::sqrt(32768.0 / (48.0 * step * step + 256.0 * sigma * sigma));
      const int expect = std::min(127, static_cast<int>(std::floor(t + 0.5)));
      const auto out = run(img, w, h, sigma);
      for (int y = 1; y < h - 1; ++y)
        for (int x = 1; x < w - 1; ++x) {
          const int want = (x == 16 || x == 17) ? 128 + expect : 128;
          ASSERT_EQ(out[2 * (y * w + x)], want) << "step " << step << " x=" << x;
          ASSERT_EQ(out[2 * (y * w + x) + 1], 128);
        }
      if (step == 235 && sigma == 10) {
        EXPECT_EQ(expect, 104);
      }
    }
    std::vector<uint8_t> flat(w * h, 77);
    for (uint8_t b : run(flat, w, h, sigma)) {
      ASSERT_EQ(b, 128);
    }
  }
}

TEST_P(CnsExact, BordersAre128) {
  std::vector<uint8_t> img(50 * 20);
  fill(img.data(), 50, 50, 20, kRandom, 5);
  const auto out = run(img, 50, 20, 10);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 50; ++x)
      if (x == 0 || y == 0 || x == 49 || y == 19) {
        ASSERT_EQ(out[2 * (y * 50 + x)], 128);
        ASSERT_EQ(out[2 * (y * 50 + x) + 1], 128);
      }
}

RVK_INSTANTIATE_FOR_ALL_ISAS(CnsExact, RVK_KERNEL_CNS);

}  // namespace
