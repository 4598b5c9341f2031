// The split kernel (SPEC §1) against the independent restatement in tests/support/split_reference:
// exhaustively over all 2^24 (Y, U, V) triples, for every ISA, with several parameter sets.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/support/isa.h"
#include "tests/support/split_reference.h"

namespace rvk_test {
namespace {

// The SPEC's claims behind "round is exact": no hue within 2e-4 of a half-integer, and the
// rounded long-double saturation equals the exact integer rule for every (Y, r).
TEST(SplitReference, HueNeverNearAHalf) {
  long double worst = 1;
  for (int U = 0; U < 256; ++U)
    for (int V = 0; V < 256; ++V) worst = std::min(worst, ref_hue_margin(U, V));
  EXPECT_GT(worst, 2e-4L);
}

TEST(SplitReference, SaturationRoundingEqualsExactRule) {
  std::vector<bool> seen(32769, false);
  for (int U = 0; U < 256; ++U)
    for (int V = 0; V < 256; ++V) {
      const int r = (U - 128) * (U - 128) + (V - 128) * (V - 128);
      if (seen[r]) continue;
      seen[r] = true;
      for (int y = 0; y < 256; ++y)
        ASSERT_EQ(ref_saturation(y, U, V), ref_saturation_exact(y, U, V))
            << "Y=" << y << " U=" << U << " V=" << V;
    }
}

TEST(SplitReference, KnownValues) {
  // Grey (u = v = 0): saturation 0, hue 0. Pure +U: hue 0; +V: hue 64; -U: 128; -V: 192.
  EXPECT_EQ(ref_saturation(100, 128, 128), 0);
  EXPECT_EQ(ref_hue(128, 128), 0);
  EXPECT_EQ(ref_hue(255, 128), 0);
  EXPECT_EQ(ref_hue(128, 255), 64);
  EXPECT_EQ(ref_hue(0, 128), 128);
  EXPECT_EQ(ref_hue(128, 0), 192);
  // u = 100, v = 0, Y = 200: 256 * sqrt(20000) / 200 = 181.02 -> 181.
  EXPECT_EQ(ref_saturation(200, 228, 128), 181);
  EXPECT_EQ(ref_saturation(1, 228, 128), 255);
  EXPECT_EQ(ref_saturation(0, 228, 128), 0);
}

// All 2^24 triples as one 65536 x 256 YUYV image: row U, pair (V, k) = (Y0, U, Y1, V) with
// {Y0, Y1} = {2k, 2k + 1} (swapped for odd parity, so both positions see every Y).
struct Exhaustive {
  static constexpr int32_t kWidth = 65536, kHeight = 256;
  std::vector<uint8_t> frame[2];
  std::vector<uint8_t> hue;  // by (U, V)
  std::vector<uint8_t> sat;  // by (Y, U, V)

  Exhaustive() {
    for (int parity = 0; parity < 2; ++parity) {
      std::vector<uint8_t>& f = frame[parity];
      f.resize(static_cast<size_t>(kWidth) * kHeight * 2);
      size_t i = 0;
      for (int U = 0; U < 256; ++U)
        for (int V = 0; V < 256; ++V)
          for (int k = 0; k < 128; ++k) {
            f[i++] = static_cast<uint8_t>(2 * k + parity);
            f[i++] = static_cast<uint8_t>(U);
            f[i++] = static_cast<uint8_t>(2 * k + 1 - parity);
            f[i++] = static_cast<uint8_t>(V);
          }
    }
    hue.resize(65536);
    sat.resize(size_t(1) << 24);
    for (int U = 0; U < 256; ++U)
      for (int V = 0; V < 256; ++V) {
        hue[U * 256 + V] = ref_hue(U, V);
        for (int y = 0; y < 256; ++y)
          sat[(size_t(y) << 16) | (U << 8) | V] = ref_saturation(y, U, V);
      }
  }
  static const Exhaustive& get() {
    static const Exhaustive e;
    return e;
  }
};

rvk_split_params make_params(int sat, int delim, int hmin, int hmax) {
  rvk_split_params p;
  p.struct_size = sizeof p;
  rvk_split_params_default(&p);
  p.max_non_color_saturation = sat;
  p.black_white_delimiter = delim;
  p.field_hue_min = hmin;
  p.field_hue_max = hmax;
  return p;
}

class SplitExhaustive : public IsaTest {};

TEST_P(SplitExhaustive, AllTriplesAllOutputs) {
  const Exhaustive& ex = Exhaustive::get();
  ScopedIsa isa_scope(isa());
  ASSERT_EQ(rvk_selected_isa(RVK_KERNEL_SPLIT), isa());
  const rvk_split_params p = make_params(40, 110, 140, 215);
  const size_t n = size_t(Exhaustive::kWidth) * Exhaustive::kHeight;
  std::vector<uint8_t> gray(n), cls(n), sat(n), hue(n);
  for (int parity = 0; parity < 2; ++parity) {
    ASSERT_EQ(rvk_yuv422_split(ex.frame[parity].data(), Exhaustive::kWidth * 2, Exhaustive::kWidth,
                               Exhaustive::kHeight, RVK_FORMAT_YUYV, &p, gray.data(),
                               Exhaustive::kWidth, cls.data(), Exhaustive::kWidth, sat.data(),
                               Exhaustive::kWidth, hue.data(), Exhaustive::kWidth),
              RVK_OK);
    size_t bad = 0;
    for (size_t i = 0; i < n; ++i) {
      const uint8_t* q = &ex.frame[parity][(i / 2) * 4];
      const int Y = q[(i & 1) * 2], U = q[1], V = q[3];
      const uint8_t want_sat = ex.sat[(size_t(Y) << 16) | (U << 8) | V];
      const uint8_t want_hue = ex.hue[U * 256 + V];
      const uint8_t want_cls = ref_class(Y, want_sat, want_hue, p);
      if (gray[i] != Y || sat[i] != want_sat || hue[i] != want_hue || cls[i] != want_cls) {
        if (++bad <= 5)
          ADD_FAILURE() << rvk_isa_name(isa()) << " Y=" << Y << " U=" << U << " V=" << V << " gray "
                        << int(gray[i]) << " sat " << int(sat[i]) << "/" << int(want_sat) << " hue "
                        << int(hue[i]) << "/" << int(want_hue) << " class " << int(cls[i]) << "/"
                        << int(want_cls);
      }
    }
    EXPECT_EQ(bad, 0u) << "parity " << parity;
  }
}

TEST_P(SplitExhaustive, AllTriplesClassOnlyParameterSets) {
  const Exhaustive& ex = Exhaustive::get();
  ScopedIsa isa_scope(isa());
  const rvk_split_params sets[] = {
      make_params(0, 0, 200, 30),     // everything coloured; hue range wraps through 0
      make_params(256, 256, 0, 255),  // nothing coloured, everything black
      make_params(1, 255, 250, 5),    // wrap; almost everything coloured
      make_params(128, 1, 64, 64),    // single hue value
  };
  const size_t n = size_t(Exhaustive::kWidth) * Exhaustive::kHeight;
  std::vector<uint8_t> cls(n);
  for (const rvk_split_params& p : sets) {
    ASSERT_EQ(rvk_yuv422_split(ex.frame[0].data(), Exhaustive::kWidth * 2, Exhaustive::kWidth,
                               Exhaustive::kHeight, RVK_FORMAT_YUYV, &p, nullptr, 0, cls.data(),
                               Exhaustive::kWidth, nullptr, 0, nullptr, 0),
              RVK_OK);
    size_t bad = 0;
    for (size_t i = 0; i < n; ++i) {
      const uint8_t* q = &ex.frame[0][(i / 2) * 4];
      const int Y = q[(i & 1) * 2], U = q[1], V = q[3];
      const uint8_t want =
          ref_class(Y, ex.sat[(size_t(Y) << 16) | (U << 8) | V], ex.hue[U * 256 + V], p);
      if (cls[i] != want && ++bad <= 5)
        ADD_FAILURE() << "params " << p.max_non_color_saturation << "/" << p.black_white_delimiter
                      << "/" << p.field_hue_min << "/" << p.field_hue_max << " Y=" << Y
                      << " U=" << U << " V=" << V << " class " << int(cls[i]) << " want "
                      << int(want);
    }
    EXPECT_EQ(bad, 0u);
  }
}

// The class for every threshold T = 0 ... 256 (the SIMD paths derive a per-row factor from T
// for the class without the saturation plane, and byte thresholds for the one with it), over
// every (Y, r): one (U, V) per representable r = u^2 + v^2, each with all 256 Y. The portable
// path compares its saturation with T directly (AllTriplesClassOnlyParameterSets covers it).
// Under emulation every 8th T and both ends (the NEON path compares saturation bytes with T;
// the x86 paths' factors are checked natively).
TEST_P(SplitExhaustive, EveryThresholdEveryYAndRadius) {
  if (isa() == RVK_ISA_PORTABLE) GTEST_SKIP() << "the portable path has no per-threshold factor";
  ScopedIsa isa_scope(isa());
  std::vector<int> uv_of_r(32769, -1);
  for (int U = 0; U < 256; ++U)
    for (int V = 0; V < 256; ++V) {
      const int r = (U - 128) * (U - 128) + (V - 128) * (V - 128);
      if (uv_of_r[r] < 0) uv_of_r[r] = U << 8 | V;
    }
  std::vector<uint8_t> frame, want_sat, want_hue;
  for (int r = 0; r <= 32768; ++r) {
    if (uv_of_r[r] < 0) continue;
    const int U = uv_of_r[r] >> 8, V = uv_of_r[r] & 255;
    for (int y = 0; y < 256; y += 2) {
      frame.insert(frame.end(), {static_cast<uint8_t>(y), static_cast<uint8_t>(U),
                                 static_cast<uint8_t>(y + 1), static_cast<uint8_t>(V)});
      for (int k = 0; k < 2; ++k) {
        want_sat.push_back(ref_saturation_exact(y + k, U, V));
        want_hue.push_back(ref_hue(U, V));
      }
    }
  }
  const int32_t w = 256, h = static_cast<int32_t>(frame.size() / (2 * w));
  const size_t n = static_cast<size_t>(w) * h;
  std::vector<uint8_t> cls(n), sat(n);
  for (int t = 0; t <= 256; ++t) {
    if (kEmulated && t % 8 != 1 && t != 0 && t != 255 && t != 256) continue;
    const rvk_split_params p = make_params(t, 110, 140, 215);
    for (bool with_sat : {false, true}) {
      ASSERT_EQ(rvk_yuv422_split(frame.data(), 2 * w, w, h, RVK_FORMAT_YUYV, &p, nullptr, 0,
                                 cls.data(), w, with_sat ? sat.data() : nullptr, w, nullptr, 0),
                RVK_OK);
      size_t bad = 0;
      for (size_t i = 0; i < n; ++i) {
        const int y = frame[(i / 2) * 4 + (i & 1) * 2];
        const uint8_t want = ref_class(y, want_sat[i], want_hue[i], p);
        if (cls[i] != want && ++bad <= 5)
          ADD_FAILURE() << "T=" << t << (with_sat ? " with" : " without")
                        << " saturation plane, Y=" << y << " U=" << int(frame[(i / 2) * 4 + 1])
                        << " V=" << int(frame[(i / 2) * 4 + 3]) << " class " << int(cls[i])
                        << " want " << int(want);
      }
      ASSERT_EQ(bad, 0u);
    }
  }
}

RVK_INSTANTIATE_FOR_ALL_ISAS(SplitExhaustive, RVK_KERNEL_SPLIT);

}  // namespace
}  // namespace rvk_test
