// Parity of every SIMD path of rvk_yuv422_split with the portable reference (SPEC §1, §6):
// byte for byte, every output and subsets of them, both formats, every small width, frame
// sizes, padded/odd strides, misaligned pointers, rows at guard pages, structured content and
// all 2^24 (Y, U, V) triples. Bytes outside the written rows must stay untouched.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "rvk/rvk.h"
#include "tests/support/frames.h"
#include "tests/support/isa.h"
#include "tests/support/page_buffer.h"

namespace rvk_test {
namespace {

// Output subsets, as bits: gray 1, class 2, saturation 4, hue 8.
constexpr unsigned kGray = 1, kClass = 2, kSat = 4, kHue = 8, kAll = 15;
constexpr unsigned kMainSubsets[] = {kGray, kGray | kClass, kClass, kAll};
const char* const kPlaneName[4] = {"gray", "class", "saturation", "hue"};

rvk_split_params make_params(int t, int d, int hmin, int hmax) {
  rvk_split_params p;
  p.struct_size = sizeof p;
  rvk_split_params_default(&p);
  p.max_non_color_saturation = t;
  p.black_white_delimiter = d;
  p.field_hue_min = hmin;
  p.field_hue_max = hmax;
  return p;
}

// Defaults, the extremes, and wrapping hue ranges.
std::vector<rvk_split_params> param_sets() {
  return {make_params(40, 110, 140, 215), make_params(0, 256, 200, 30), make_params(256, 0, 0, 255),
          make_params(1, 1, 255, 0), make_params(255, 255, 7, 7)};
}

// Output planes with canary bytes around every row: `offset` bytes before the first row,
// stride - width after each row, 64 after the last one.
struct Outputs {
  std::vector<uint8_t> buf[4];
  size_t offset = 0;
  int64_t stride = 0;

  Outputs(int w, int h, int64_t stride_, size_t offset_, uint8_t canary)
      : offset(offset_), stride(stride_) {
    for (auto& b : buf) b.assign(offset + static_cast<size_t>((h - 1) * stride + w) + 64, canary);
  }
  uint8_t* plane(int i, unsigned mask) {
    return (mask >> i) & 1 ? buf[i].data() + offset : nullptr;
  }
};

// Runs rvk_yuv422_split restricted to `isa` (checking that the split kernel really selected it).
void run_split(int32_t isa, const uint8_t* src, int64_t src_stride, int w, int h, int32_t format,
               const rvk_split_params& p, unsigned mask, Outputs* o) {
  ScopedIsa scope(isa);
  ASSERT_EQ(rvk_selected_isa(RVK_KERNEL_SPLIT), isa);
  const int64_t s = o->stride;
  ASSERT_EQ(rvk_yuv422_split(src, src_stride, w, h, format, &p, o->plane(0, mask), s,
                             o->plane(1, mask), s, o->plane(2, mask), s, o->plane(3, mask), s),
            RVK_OK);
}

// Every byte of `b` outside the w x h rows of a plane at `offset` with `stride` still holds
// the canary.
::testing::AssertionResult canaries_intact(const std::vector<uint8_t>& b, size_t offset,
                                           int64_t stride, int w, int h, uint8_t canary) {
  auto check = [&](size_t from, size_t to) {
    for (size_t i = from; i < to && i < b.size(); ++i)
      if (b[i] != canary) return false;
    return true;
  };
  if (!check(0, offset)) return ::testing::AssertionFailure() << "a byte before row 0 was written";
  for (int y = 0; y < h; ++y) {
    const size_t end = offset + static_cast<size_t>(y * stride + w);
    const size_t next = y + 1 < h ? offset + static_cast<size_t>((y + 1) * stride) : b.size();
    if (!check(end, next))
      return ::testing::AssertionFailure() << "a byte after row " << y << " was written";
  }
  return ::testing::AssertionSuccess();
}

// The ISA's outputs equal portable's, byte for byte (canaries included), and no byte outside
// the rows changed. `offset` misaligns the output pointers.
void expect_parity(int32_t isa, const uint8_t* src, int64_t src_stride, int w, int h,
                   int32_t format, const rvk_split_params& p, unsigned mask, int64_t dst_stride = 0,
                   size_t offset = 0, const std::string& what = "") {
  if (dst_stride == 0) dst_stride = w;
  const uint8_t canary = static_cast<uint8_t>(0x5A ^ w ^ (h << 3) ^ mask);
  Outputs ref(w, h, dst_stride, offset, canary), got(w, h, dst_stride, offset, canary);
  run_split(RVK_ISA_PORTABLE, src, src_stride, w, h, format, p, mask, &ref);
  run_split(isa, src, src_stride, w, h, format, p, mask, &got);
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(canaries_intact(got.buf[i], offset, dst_stride, w, h, canary))
        << kPlaneName[i] << " " << what << " w=" << w << " h=" << h;
    if (got.buf[i] == ref.buf[i]) continue;
    for (size_t k = 0; k < got.buf[i].size(); ++k) {
      if (got.buf[i][k] == ref.buf[i][k]) continue;
      const int64_t rel = static_cast<int64_t>(k - offset);
      FAIL() << kPlaneName[i] << " differs " << what << " w=" << w << " h=" << h
             << " format=" << format << " mask=" << mask << " at x=" << rel % dst_stride
             << " y=" << rel / dst_stride << ": " << int(got.buf[i][k]) << " vs portable "
             << int(ref.buf[i][k]);
    }
  }
}

std::vector<uint8_t> random_bytes(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<uint8_t> v(n);
  for (auto& b : v) b = static_cast<uint8_t>(rng());
  return v;
}

// Packs (Y0, U, Y1, V) of pair k into `dst` in the given format.
void put_pair(uint8_t* dst, int32_t format, int y0, int u, int y1, int v) {
  if (format == RVK_FORMAT_YUYV) {
    dst[0] = static_cast<uint8_t>(y0), dst[1] = static_cast<uint8_t>(u);
    dst[2] = static_cast<uint8_t>(y1), dst[3] = static_cast<uint8_t>(v);
  } else {
    dst[0] = static_cast<uint8_t>(u), dst[1] = static_cast<uint8_t>(y0);
    dst[2] = static_cast<uint8_t>(v), dst[3] = static_cast<uint8_t>(y1);
  }
}

constexpr int32_t kFormats[] = {RVK_FORMAT_YUYV, RVK_FORMAT_UYVY};

class SplitParity : public IsaTest {};

// Every even width up to three AVX-512 blocks (64 pixels) + 2 (and beyond), heights 1-5, every
// output subset.
TEST_P(SplitParity, EveryWidthHeightAndSubset) {
  const rvk_split_params p = param_sets()[0];
  for (int32_t f : kFormats)
    for (int w = 2; w <= 3 * 64 + 8; w += 2)
      for (int h = 1; h <= 5; ++h) {
        const int64_t ss = 2 * w + (h & 1) * 5;  // odd heights: padded, odd src stride
        const auto src = random_bytes(static_cast<size_t>((h - 1) * ss + 2 * w), w * 7 + h);
        for (unsigned mask = 1; mask <= kAll; ++mask) {
          expect_parity(isa(), src.data(), ss, w, h, f, p, mask, w + (h & 1) * 3);
          if (HasFatalFailure()) return;
        }
      }
}

TEST_P(SplitParity, FrameSizes) {
  const int sizes[][2] = {{320, 240}, {640, 480}, {1280, 960}};
  for (const auto& s : sizes)
    for (int32_t f : kFormats) {
      const auto src = random_bytes(static_cast<size_t>(2 * s[0] * s[1]), s[0] + f);
      for (unsigned mask : kMainSubsets) {
        expect_parity(isa(), src.data(), 2 * s[0], s[0], s[1], f, param_sets()[0], mask);
        if (HasFatalFailure()) return;
      }
    }
}

// Padded and odd strides, and src / output pointers at every offset 1 ... 63.
TEST_P(SplitParity, StridesAndMisalignment) {
  const rvk_split_params p = param_sets()[0];
  for (int w : {34, 70, 130, 198}) {
    const int h = 3;
    for (int off = 0; off < 64; ++off) {
      const int64_t ss = 2 * w + 1 + off;  // odd and even strides
      const auto buf = random_bytes(static_cast<size_t>(off + (h - 1) * ss + 2 * w), w + off);
      for (int32_t f : kFormats)
        for (unsigned mask : kMainSubsets) {
          expect_parity(isa(), buf.data() + off, ss, w, h, f, p, mask, w + 1 + (off % 7),
                        static_cast<size_t>((off * 29) % 64), "off=" + std::to_string(off));
          if (HasFatalFailure()) return;
        }
    }
  }
}

// Every input row and every output row ends exactly at (or starts right after) a PROT_NONE
// page: a load or store one byte outside a row faults.
TEST_P(SplitParity, RowsAtGuardPages) {
  const rvk_split_params p = param_sets()[0];
  std::vector<int> widths;
  for (int w = 2; w <= 3 * 64 + 8; w += 2) widths.push_back(w);
  for (int w : {254, 256, 258, 638, 640, 1000, 2046, 2048}) widths.push_back(w);
  const int h = 2;
  for (auto mode : {GuardedPlane::kEndAtPage, GuardedPlane::kStartAtPage})
    for (int w : widths)
      for (int32_t f : kFormats) {
        GuardedPlane src(2 * static_cast<size_t>(w), h, mode);
        const auto content = random_bytes(2 * static_cast<size_t>(w) * h, w + 1000 * f);
        for (int y = 0; y < h; ++y) std::memcpy(src.row(y), &content[2 * w * y], 2 * w);
        Outputs ref(w, h, w, 0, 0);
        run_split(RVK_ISA_PORTABLE, src.data(), src.stride(), w, h, f, p, kAll, &ref);
        GuardedPlane out[4] = {{static_cast<size_t>(w), h, mode},
                               {static_cast<size_t>(w), h, mode},
                               {static_cast<size_t>(w), h, mode},
                               {static_cast<size_t>(w), h, mode}};
        for (unsigned mask : kMainSubsets) {
          {
            ScopedIsa scope(isa());
            uint8_t* o[4];
            for (int i = 0; i < 4; ++i) o[i] = (mask >> i) & 1 ? out[i].data() : nullptr;
            const int64_t os = out[0].stride();
            ASSERT_EQ(rvk_yuv422_split(src.data(), src.stride(), w, h, f, &p, o[0], os, o[1], os,
                                       o[2], os, o[3], os),
                      RVK_OK);
          }
          for (int i = 0; i < 4; ++i) {
            if (!((mask >> i) & 1)) continue;
            for (int y = 0; y < h; ++y)
              ASSERT_EQ(std::memcmp(out[i].row(y), &ref.buf[i][static_cast<size_t>(w) * y], w), 0)
                  << kPlaneName[i] << " w=" << w << " y=" << y << " mode=" << mode;
          }
        }
      }
}

// Structured content: constant 0 / 255, ramps in Y, U and V, neutral chroma, extreme chroma.
TEST_P(SplitParity, StructuredContent) {
  const int w = 256 + 18, h = 6;
  for (int32_t f : kFormats)
    for (int pattern = 0; pattern < 9; ++pattern) {
      std::vector<uint8_t> src(static_cast<size_t>(2 * w * h));
      for (int y = 0; y < h; ++y)
        for (int k = 0; k < w / 2; ++k) {
          int y0 = 0, u = 0, y1 = 0, v = 0;
          const int ext[4] = {0, 255, 128, 1};
          switch (pattern) {
            case 0: break;                         // all 0
            case 1: y0 = u = y1 = v = 255; break;  // all 255
            case 2:
              y0 = (2 * k) & 255, y1 = (2 * k + 1) & 255, u = v = 128;
              break;                                                        // Y ramp, neutral
            case 3: y0 = y1 = 100 + y, u = k & 255, v = 128 + y; break;     // U ramp
            case 4: y0 = y1 = 30 * y, u = 128 - y, v = k & 255; break;      // V ramp
            case 5: y0 = (k * 3) & 255, y1 = 255 - y0, u = v = 128; break;  // u = v = 0
            case 6: y0 = y1 = (k * 5 + y) & 255, u = ext[k & 3], v = ext[(k >> 2) & 3]; break;
            case 7:
              y0 = y1 = (k & 1) ? 255 : 0, u = (k & 2) ? 255 : 0, v = (k & 4) ? 255 : 0;
              break;
            default:
              y0 = y1 = 1 + (k & 1), u = 128 + ((k & 2) ? 1 : -1), v = 128 + ((k & 4) ? 1 : 0);
              break;
          }
          put_pair(&src[static_cast<size_t>(2 * w * y + 4 * k)], f, y0, u, y1, v);
        }
      for (const auto& p : param_sets())
        for (unsigned mask : kMainSubsets) {
          expect_parity(isa(), src.data(), 2 * w, w, h, f, p, mask, w, 0,
                        "pattern=" + std::to_string(pattern));
          if (HasFatalFailure()) return;
        }
    }
}

// All 2^24 (Y, U, V): row r holds the 65536 (U, V) pairs, pair k with U = k & 255,
// V = k >> 8, Y0 = (r + k) & 255 and Y1 = (255 - r + k) & 255, so over the 256 rows every
// (Y, U, V) occurs at both positions of a pair (and Y0 != Y1 always). This covers all 65536
// (U, V) pairs of the hue, the float part of the SIMD paths. The SIMD paths classify from the
// saturation when that plane is wanted, from a per-pair colour limit otherwise, and test the
// field range on the hue when that plane is wanted, on the field arc otherwise; the runs:
//   YUYV, defaults, all four planes (saturation, hue, class from s and hue);
//   YUYV, T = 0, delimiter 256, hue 200 ... 30 (wrapping): class + saturation (from s, arc);
//   YUYV, T = 256, delimiter 0, hue 0 ... 255: class alone (from the limit, arc);
//   UYVY, defaults: class alone (from the limit, arc).
TEST_P(SplitParity, ExhaustiveYuv) {
  const int w = 2 * 65536, rows_per_chunk = 8;
  const rvk_split_params params[3] = {make_params(40, 110, 140, 215), make_params(0, 256, 200, 30),
                                      make_params(256, 0, 0, 255)};
  std::vector<uint8_t> src(static_cast<size_t>(2 * w) * rows_per_chunk);
  for (int32_t f : kFormats)
    for (int r0 = 0; r0 < 256; r0 += rows_per_chunk) {
      for (int r = 0; r < rows_per_chunk; ++r)
        for (int k = 0; k < 65536; ++k)
          put_pair(&src[static_cast<size_t>(2 * w) * r + 4 * k], f, (r0 + r + k) & 255, k & 255,
                   (255 - (r0 + r) + k) & 255, k >> 8);
      for (int i = 0; i < (f == RVK_FORMAT_YUYV ? 3 : 1); ++i) {
        const unsigned mask = f == RVK_FORMAT_UYVY ? kClass
                              : i == 0             ? kAll
                              : i == 1             ? kClass | kSat
                                                   : kClass;
        expect_parity(isa(), src.data(), 2 * w, w, rows_per_chunk, f, params[i], mask, w, 0,
                      "rows " + std::to_string(r0) + "+, params " + std::to_string(i));
        if (HasFatalFailure()) return;
      }
    }
}

// The class alone (no hue plane) takes the SIMD paths' arc test instead of the hue: every
// field range boundary, as the lower and as the upper end of a short (1 unit) and of a wide
// (201 units) range, and some ranges of exactly and just over half a circle and the full
// circle, over all 65536 (U, V) pairs; T = 0 makes every pixel coloured, so the
// class is FIELD or NONE by the hue alone.
TEST_P(SplitParity, ExhaustiveFieldArcs) {
  const int w = 2 * 65536;
  std::vector<uint8_t> src(static_cast<size_t>(2 * w));
  std::mt19937 rng(7);
  for (int k = 0; k < 65536; ++k) {
    const int y0 = static_cast<int>(rng() & 255), y1 = static_cast<int>(rng() & 255);  // in order
    put_pair(&src[4 * static_cast<size_t>(k)], RVK_FORMAT_YUYV, y0, k & 255, y1, k >> 8);
  }
  for (int lo = 0; lo < 256; ++lo)
    for (int span : {0, 127, 128, 200, 255}) {
      if (span != 0 && span != 200 && lo % 17 != 3) continue;  // half circle, full circle
      expect_parity(isa(), src.data(), 2 * w, w, 1, RVK_FORMAT_YUYV,
                    make_params(0, 128, lo, (lo + span) & 255), kClass, w, 0,
                    "field " + std::to_string(lo) + "+" + std::to_string(span));
      if (HasFatalFailure()) return;
    }
}

// Near-ties of the exact decisions the SIMD paths make with floats and integer corrections,
// each at every position of a block (both pixels of a pair, every pair of a 32-pixel block).
// For every threshold T = 1 ... 255 (D = 2T - 1): the triples (Y, U, V) where (D Y)^2 is
// closest to 524288 r from above and from below, i.e. where the real W = 524288 r / D^2 is
// closest to Y^2. They decide "s >= T" (the class without the saturation plane compares Y^2
// with floor(W), so for |W - Y^2| < 1 an off-by-one floor flips the class) and are the
// boundaries between saturation T - 1 and T (the saturation plane's float quotient plus a
// small offset, floored). Also the
// 64 (U, V) whose exact hue lies closest to a half-integer (the hue polynomial's margin).
struct NearTie {
  int y, u, v;  // U, V as bytes
};

// The n triples with the smallest |W - Y^2| = |(D Y)^2 - 524288 r| / D^2 on each side, r > 0.
std::vector<NearTie> colour_near_ties(int t, int n) {
  // One (U, V) for every representable r = u^2 + v^2.
  static const std::vector<int> uv_of_r = [] {
    std::vector<int> m(32769, -1);
    for (int U = 0; U < 256; ++U)
      for (int V = 0; V < 256; ++V) {
        const int r = (U - 128) * (U - 128) + (V - 128) * (V - 128);
        if (m[r] < 0) m[r] = U * 256 + V;
      }
    return m;
  }();
  const double d = 2.0 * t - 1.0;
  std::vector<std::pair<double, NearTie>> above, below;
  for (int y = 1; y < 256; ++y) {
    const double x = d * d * y * y / 524288.0;  // r at the tie
    for (int r = static_cast<int>(x) - 3; r <= static_cast<int>(x) + 3; ++r) {
      if (r <= 0 || r > 32768 || uv_of_r[r] < 0) continue;
      const double g = (d * y) * (d * y) - 524288.0 * r;  // exact in double (< 2^53)
      const NearTie nt{y, uv_of_r[r] >> 8, uv_of_r[r] & 255};
      (g > 0 ? above : below).push_back({std::fabs(g) / (d * d), nt});
    }
  }
  auto by_gap = [](const auto& a, const auto& b) { return a.first < b.first; };
  std::sort(above.begin(), above.end(), by_gap);
  std::sort(below.begin(), below.end(), by_gap);
  std::vector<NearTie> out;
  for (int i = 0; i < n && i < static_cast<int>(above.size()); ++i) out.push_back(above[i].second);
  for (int i = 0; i < n && i < static_cast<int>(below.size()); ++i) out.push_back(below[i].second);
  return out;
}

// Rows of 64 pairs; pair j of row k holds triple (j + k) mod n in slot (k / n) & 1 (the other
// pixel gets a random Y), so over 2 * n * ceil(16 / n) rows every triple meets every pair
// position mod 16 in both slots.
std::vector<uint8_t> near_tie_rows(const std::vector<NearTie>& ties, int32_t format, int* rows) {
  const int n = static_cast<int>(ties.size()), w = 128;
  *rows = 2 * n * ((16 + n - 1) / n);
  std::vector<uint8_t> src(static_cast<size_t>(2 * w) * *rows);
  std::mt19937 rng(n);
  for (int k = 0; k < *rows; ++k)
    for (int j = 0; j < w / 2; ++j) {
      const NearTie& nt = ties[(j + k) % n];
      const int other = static_cast<int>(rng() & 255), slot = (k / n) & 1;
      put_pair(&src[static_cast<size_t>(2 * w) * k + 4 * j], format, slot ? other : nt.y, nt.u,
               slot ? nt.y : other, nt.v);
    }
  return src;
}

TEST_P(SplitParity, NearTiesAtEveryLane) {
  int tight = 0;  // thresholds whose closest triple has |W - Y^2| < 1
  for (int t = 1; t <= 255; ++t) {
    const std::vector<NearTie> ties = colour_near_ties(t, 4);
    // Small T has ties on one side only (for T = 1 every r >= 1 is coloured for every Y).
    ASSERT_GE(ties.size(), 4u) << "T=" << t;
    double closest = 1e30;
    for (const NearTie& nt : ties) {
      const double d = 2.0 * t - 1.0;
      const double r = (nt.u - 128.0) * (nt.u - 128.0) + (nt.v - 128.0) * (nt.v - 128.0);
      closest = std::min(closest, std::fabs((d * nt.y) * (d * nt.y) - 524288.0 * r) / (d * d));
    }
    tight += closest < 1;
    int rows = 0;
    for (int32_t f : kFormats) {
      const std::vector<uint8_t> src = near_tie_rows(ties, f, &rows);
      const rvk_split_params p = make_params(t, 128, 140, 215);
      for (unsigned mask : {kClass, kGray | kClass, kSat, kClass | kSat, kAll}) {
        expect_parity(isa(), src.data(), 2 * 128, 128, rows, f, p, mask, 128, 0,
                      "near ties T=" + std::to_string(t));
        if (HasFatalFailure()) return;
      }
    }
  }
  // The search finds real ties: 226 of the 255 thresholds have a triple with |W - Y^2| < 1.
  EXPECT_GE(tight, 200);
  // Hue: the 64 (U, V) closest to a half-integer hue, every field range boundary near them.
  std::vector<std::pair<double, NearTie>> hue_ties;
  for (int U = 0; U < 256; ++U)
    for (int V = 0; V < 256; ++V) {
      if (U == 128 && V == 128) continue;
      const double h = std::atan2(V - 128.0, U - 128.0) * 128.0 / M_PI;
      hue_ties.push_back({std::fabs(h - std::floor(h) - 0.5), NearTie{(U * 7 + V) & 255, U, V}});
    }
  std::partial_sort(hue_ties.begin(), hue_ties.begin() + 64, hue_ties.end(),
                    [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<NearTie> ties;
  for (int i = 0; i < 64; ++i) ties.push_back(hue_ties[i].second);
  EXPECT_LT(hue_ties[63].first, 0.01);
  int rows = 0;
  const std::vector<uint8_t> src = near_tie_rows(ties, RVK_FORMAT_YUYV, &rows);
  for (int lo : {0, 37, 140, 201}) {
    const rvk_split_params p = make_params(0, 128, lo, (lo + 75) & 255);
    for (unsigned mask : {kHue, kClass, kAll}) {
      expect_parity(isa(), src.data(), 2 * 128, 128, rows, RVK_FORMAT_YUYV, p, mask, 128, 0,
                    "hue near ties");
      if (HasFatalFailure()) return;
    }
  }
}

// The real NAO frames (skipped without ../shared).
TEST_P(SplitParity, RealFrames) {
  RVK_REQUIRE_SHARED_DATA();
  const auto frames = real_frames();
  for (const auto& fr : frames) {
    for (const auto& p : param_sets())
      expect_parity(isa(), fr.yuyv.data(), 2 * fr.width, fr.width, fr.height, RVK_FORMAT_YUYV, p,
                    kAll, fr.width, 0, fr.name);
    if (HasFatalFailure()) return;
  }
}

RVK_INSTANTIATE_FOR_SIMD_ISAS(SplitParity, RVK_KERNEL_SPLIT);

}  // namespace
}  // namespace rvk_test
