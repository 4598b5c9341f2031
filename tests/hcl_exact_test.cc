// HCL table exactness: the library's scalar math and every ISA's build against the test's
// restatement of SPEC §2 on all 2^24 inputs; the restatement itself against OpenCV's HLS and a
// double-precision colourfulness.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "kernels/common/hcl.h"
#include "rvk/rvk.h"
#include "tests/hcl_test_reference.h"
#include "tests/support/isa.h"

#ifdef RVK_WITH_ORACLES
#include <opencv2/imgproc.hpp>
#endif

namespace rvk_test {
namespace {

using hcl_ref::all_hcl;

TEST(HclExhaustive, YuvToRgbAllInputs) {
  int worst = 0;
  for (int Y = 0; Y < 256; ++Y)
    for (int U = 0; U < 256; ++U)
      for (int V = 0; V < 256; ++V) {
        const hcl_ref::Rgb e = hcl_ref::rgb(Y, U, V);
        const int u = U - 128, v = V - 128;
        const int r = rvk::hcl_math::clamp255(Y + rvk::hcl_math::offset_r(u, v));
        const int g = rvk::hcl_math::clamp255(Y + rvk::hcl_math::offset_g(u, v));
        const int b = rvk::hcl_math::clamp255(Y + rvk::hcl_math::offset_b(u, v));
        ASSERT_TRUE(r == e.r && g == e.g && b == e.b) << Y << " " << U << " " << V;
        // The JFIF definition in double precision (R = Y + 1.402 v, ...), rounded: within 1.
        const int rd = hcl_ref::clamp255(std::lround(Y + 1.402 * v));
        const int gd = hcl_ref::clamp255(std::lround(Y - 0.344136 * u - 0.714136 * v));
        const int bd = hcl_ref::clamp255(std::lround(Y + 1.772 * u));
        worst = std::max({worst, std::abs(rd - e.r), std::abs(gd - e.g), std::abs(bd - e.b)});
      }
  EXPECT_LE(worst, 1);
}

// Every RGB triple: the library's hcl_from_rgb equals the restatement; the restatement's C
// equals round(sqrt(3/2 * sum (X - mean)^2)) in double precision.
TEST(HclExhaustive, HclOfEveryRgbTriple) {
  for (int R = 0; R < 256; ++R)
    for (int G = 0; G < 256; ++G)
      for (int B = 0; B < 256; ++B) {
        const hcl_ref::Hcl e = hcl_ref::hcl(R, G, B);
        const rvk::hcl_math::Hcl x = rvk::hcl_math::hcl_from_rgb(R, G, B);
        ASSERT_TRUE(x.h == e.h && x.c == e.c && x.l == e.l) << R << " " << G << " " << B;
        const double m = (R + G + B) / 3.0;
        const double s =
            std::sqrt(1.5 * ((R - m) * (R - m) + (G - m) * (G - m) + (B - m) * (B - m)));
        ASSERT_EQ(static_cast<int>(std::floor(s + 0.5)), e.c) << R << " " << G << " " << B;
      }
  EXPECT_EQ(hcl_ref::hcl(255, 0, 0).c, 255);
  EXPECT_EQ(hcl_ref::hcl(0, 255, 255).c, 255);
  EXPECT_EQ(hcl_ref::hcl(255, 255, 0).h, 43);  // yellow, 60 degrees
  EXPECT_EQ(hcl_ref::hcl(0, 0, 255).h, 171);   // blue, 240 degrees
}

#ifdef RVK_WITH_ORACLES
// H and L of the restatement against cv::cvtColor(COLOR_RGB2HLS_FULL) on all 2^24 RGB triples:
// OpenCV works in float and rounds differently, so within 1 (hue circularly).
TEST(HclExhaustive, HueAndLightnessAgainstOpenCv) {
  cv::Mat rgb(4096, 4096, CV_8UC3), hls;
  for (int i = 0; i < (1 << 24); ++i) {
    uint8_t* p = rgb.data + 3 * static_cast<size_t>(i);
    p[0] = static_cast<uint8_t>(i >> 16);
    p[1] = static_cast<uint8_t>(i >> 8);
    p[2] = static_cast<uint8_t>(i);
  }
  cv::cvtColor(rgb, hls, cv::COLOR_RGB2HLS_FULL);
  int worst_h = 0, worst_l = 0;
  for (int i = 0; i < (1 << 24); ++i) {
    const uint8_t* p = hls.data + 3 * static_cast<size_t>(i);
    const hcl_ref::Hcl e = hcl_ref::hcl(i >> 16, (i >> 8) & 255, i & 255);
    const int dh = std::abs(p[0] - e.h);
    worst_h = std::max(worst_h, std::min(dh, 256 - dh));
    worst_l = std::max(worst_l, std::abs(p[1] - e.l));
  }
  EXPECT_LE(worst_h, 1);
  EXPECT_LE(worst_l, 1);
}
#endif

// rvk_hcl_planes on an image holding every (Y, U, V) once (pairs (Y, U, Y+1... ) cover all).
TEST(HclExhaustive, PlanesOfEveryYuv) {
  const int W = 4096, H = 4096;
  std::vector<uint8_t> src(2 * static_cast<size_t>(W) * H), h(static_cast<size_t>(W) * H),
      c(h.size()), l(h.size());
  // Pixel p (0 ... 2^24 - 1) has Y = p & 255 and U, V = p >> 16, (p >> 8) & 255: the two
  // pixels of a pair differ only in Y, so they share U and V as 4:2:2 requires.
  for (size_t p = 0; p < h.size(); p += 2) {
    uint8_t* q = &src[2 * p];
    q[0] = static_cast<uint8_t>(p & 255);
    q[1] = static_cast<uint8_t>(p >> 16);
    q[2] = static_cast<uint8_t>((p + 1) & 255);
    q[3] = static_cast<uint8_t>(p >> 8);
  }
  ASSERT_EQ(rvk_hcl_planes(src.data(), 2 * W, W, H, RVK_FORMAT_YUYV, h.data(), W, c.data(), W,
                           l.data(), W),
            RVK_OK);
  const auto& a = all_hcl();
  for (size_t p = 0; p < h.size(); ++p) {
    const size_t k = ((p & 255) << 16) | ((p >> 16) << 8) | ((p >> 8) & 255);
    ASSERT_TRUE(h[p] == a.h[k] && c[p] == a.c[k] && l[p] == a.l[k]) << p;
  }
}

class HclBuildExhaustive : public IsaTest {};

rvk_hcl_classes slice_set(int channel, int base) {
  rvk_hcl_classes cs;
  std::memset(&cs, 0, sizeof cs);
  cs.struct_size = sizeof cs;
  cs.count = 15;
  for (int k = 0; k < 15; ++k) {
    const int v = std::min(base + k, 255);
    rvk_hcl_class& x = cs.classes[k];
    x = {k + 1, 0, 255, 0, 255, 0, 255};
    if (channel == 0) x.h_min = x.h_max = v;
    if (channel == 1) x.c_min = x.c_max = v;
    if (channel == 2) x.l_min = x.l_max = v;
  }
  return cs;
}

// 18 builds per channel with 15 one-value classes reveal H, C and L of every one of the 2^24
// cells of an 8/8/8 table: the ISA's SIMD H (float division), C (float root) and L are exact.
TEST_P(HclBuildExhaustive, EveryCellsHclIsExact) {
  if (isa() == RVK_ISA_PORTABLE)
    GTEST_SKIP() << "portable cells are hcl_math::hcl_from_rgb, checked on every RGB triple "
                    "(HclOfEveryRgbTriple) and every YUV (PlanesOfEveryYuv); its classes by "
                    "TablesEqualRestatement";
  ScopedIsa scope(isa());
  ASSERT_EQ(rvk_selected_isa(RVK_KERNEL_HCL_BUILD), isa());
  const auto& a = all_hcl();
  const std::vector<uint8_t>* ch[3] = {&a.h, &a.c, &a.l};
  std::vector<uint8_t> t(1 << 24);
  for (int channel = 0; channel < 3; ++channel) {
    for (int base = 0; base < 256; base += 15) {
      const rvk_hcl_classes cs = slice_set(channel, base);
      ASSERT_EQ(rvk_hcl_table_build(&cs, 8, 8, 8, 0, t.data(), t.size()), RVK_OK);
      const std::vector<uint8_t>& e = *ch[channel];
      for (size_t i = 0; i < t.size(); ++i) {
        const int want = (e[i] >= base && e[i] < base + 15) ? e[i] - base + 1 : 0;
        ASSERT_EQ(t[i], want) << "channel " << channel << " cell " << i;
      }
    }
  }
}

rvk_hcl_classes random_set(std::mt19937& rng, int count) {
  rvk_hcl_classes cs;
  std::memset(&cs, 0, sizeof cs);
  cs.struct_size = sizeof cs;
  cs.count = count;
  std::uniform_int_distribution<int> byte(0, 255), id(1, 15);
  for (int k = 0; k < count; ++k) {
    int c0 = byte(rng), c1 = byte(rng), l0 = byte(rng), l1 = byte(rng);
    if (c0 > c1) std::swap(c0, c1);
    if (l0 > l1) std::swap(l0, l1);
    cs.classes[k] = {id(rng), byte(rng), byte(rng), c0 / 2, c1, l0 / 2, std::max(l1, 200)};
  }
  return cs;
}

std::vector<rvk_hcl_classes> class_sets() {
  std::vector<rvk_hcl_classes> sets(1);
  sets[0].struct_size = sizeof(sets[0]);
  rvk_hcl_classes_default(&sets[0]);
  std::mt19937 rng(4);
  sets.push_back(random_set(rng, 15));
  sets.push_back(random_set(rng, 7));
  sets.push_back(random_set(rng, 1));
  rvk_hcl_classes empty;
  std::memset(&empty, 0, sizeof empty);
  empty.struct_size = sizeof empty;
  sets.push_back(empty);  // everything 0
  rvk_hcl_classes wrap = empty;
  wrap.count = 2;
  wrap.classes[0] = {9, 250, 3, 0, 255, 0, 255};   // hue wraps through 0
  wrap.classes[1] = {15, 0, 255, 0, 255, 0, 255};  // everything else
  sets.push_back(wrap);
  return sets;
}

// Full 2^24 tables for several class sets, and smaller tables of many bit widths, against the
// restatement; the result does not depend on the thread count.
TEST_P(HclBuildExhaustive, TablesEqualRestatement) {
  ScopedIsa scope(isa());
  const std::vector<rvk_hcl_classes> sets = class_sets();
  std::vector<uint8_t> t(1 << 24);
  for (const rvk_hcl_classes& cs : sets) {
    ASSERT_EQ(rvk_hcl_table_build(&cs, 8, 8, 8, 0, t.data(), t.size()), RVK_OK);
    ASSERT_TRUE(t == hcl_ref::table(cs, 8, 8, 8)) << "class set with count " << cs.count;
  }
  const int bits[][3] = {{1, 1, 1}, {2, 1, 3}, {3, 3, 3}, {4, 4, 4}, {1, 8, 8}, {8, 1, 1},
                         {8, 8, 1}, {8, 1, 8}, {4, 7, 5}, {6, 6, 6}, {5, 6, 7}, {7, 7, 7},
                         {2, 2, 1}, {3, 1, 1}, {8, 2, 2}, {6, 8, 8}, {3, 2, 3}, {2, 3, 3}};
  for (const auto& b : bits) {
    for (size_t s = 0; s < 3; ++s) {
      const std::vector<uint8_t> want = hcl_ref::table(sets[s], b[0], b[1], b[2]);
      for (int threads : {0, 1, 3, 64}) {
        if (kEmulated && threads != 1) continue;  // no threads under emulation (see isa.h)
        std::vector<uint8_t> got(want.size() + 64, 0xEE);
        ASSERT_EQ(rvk_hcl_table_build(&sets[s], b[0], b[1], b[2], threads, got.data(),
                                      static_cast<int64_t>(want.size())),
                  RVK_OK);
        ASSERT_TRUE(std::equal(want.begin(), want.end(), got.begin()))
            << b[0] << "/" << b[1] << "/" << b[2] << " set " << s << " threads " << threads;
        for (size_t i = want.size(); i < got.size(); ++i)
          ASSERT_EQ(got[i], 0xEE) << "wrote past the table";
        if (threads == 0 && b[0] + b[1] + b[2] > 12) break;  // thread counts: small tables only
      }
    }
  }
}

RVK_INSTANTIATE_FOR_ALL_ISAS(HclBuildExhaustive, RVK_KERNEL_HCL_BUILD);

// The SIMD builds equal the portable one byte for byte (beside equalling the restatement).
// The builds run one Y slab (the whole U x V plane) at a time, so tables with fewer Y bits run the
// same slab code at full U and V width; under emulation (where a 2^24-cell build takes far too
// long) those smaller shapes stand in for the full table, and UV planes narrower than one vector
// exercise the tail. Emulated runs also build on the calling thread only: qemu-aarch64 7.2 (Debian
// 12) hangs inside pthread_create on this kind of host, before the new thread exists.
class HclBuildParity : public IsaTest {};
TEST_P(HclBuildParity, ExhaustiveEqualsPortable) {
  std::mt19937 rng(11);
#if defined(RVK_TEST_EMULATED)
  const int shapes[][3] = {{2, 8, 8}, {8, 3, 5}, {8, 1, 2}, {4, 7, 8}, {1, 1, 1}};
  const int32_t threads = 1;
#else
  const int32_t threads = 0;
  const int shapes[][3] = {{8, 8, 8}, {8, 8, 8}, {8, 8, 8}, {8, 3, 5},
                           {8, 1, 2}, {4, 7, 8}, {1, 1, 1}};
#endif
  int round = 0;
  for (const auto& b : shapes) {
    const rvk_hcl_classes cs = random_set(rng, 5 + 5 * (round++ % 3));
    const size_t n = size_t{1} << (b[0] + b[1] + b[2]);
    std::vector<uint8_t> want(n), got(n + 64, 0xEE);
    {
      ScopedIsa scope(RVK_ISA_PORTABLE);
      ASSERT_EQ(
          rvk_hcl_table_build(&cs, b[0], b[1], b[2], threads, want.data(), static_cast<int64_t>(n)),
          RVK_OK);
    }
    ScopedIsa scope(isa());
    ASSERT_EQ(
        rvk_hcl_table_build(&cs, b[0], b[1], b[2], threads, got.data(), static_cast<int64_t>(n)),
        RVK_OK);
    ASSERT_TRUE(std::equal(want.begin(), want.end(), got.begin()))
        << b[0] << "/" << b[1] << "/" << b[2];
    for (size_t i = n; i < got.size(); ++i) ASSERT_EQ(got[i], 0xEE) << "wrote past the table";
  }
}
RVK_INSTANTIATE_FOR_SIMD_ISAS(HclBuildParity, RVK_KERNEL_HCL_BUILD);

}  // namespace
}  // namespace rvk_test
