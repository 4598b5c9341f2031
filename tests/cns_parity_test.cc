// CNS: every SIMD ISA equals the portable reference byte for byte: every width 1 ... 3 AVX2
// vectors + 2, heights 1 ... 5, frame sizes, padded strides, misaligned pointers, rows that end
// at / start after an inaccessible page, random and structured content, several min_contrast.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "tests/cns_test_util.h"
#include "tests/support/isa.h"
#include "tests/support/page_buffer.h"

namespace {

using namespace cns_test;

// Runs rvk_cns with the library restricted to `isa`; dst is filled with `canary` first.
void run_cns(int32_t isa, const uint8_t* src, int64_t ss, int w, int h, int sigma, uint8_t* dst,
             int64_t ds) {
  rvk_test::ScopedIsa scoped(isa);
  ASSERT_EQ(rvk_selected_isa(RVK_KERNEL_CNS), isa);
  rvk_cns_params p;
  rvk_cns_params_default(&p);
  p.min_contrast = sigma;
  ASSERT_EQ(rvk_cns(src, ss, w, h, &p, dst, ds), RVK_OK);
}

class CnsParity : public rvk_test::IsaTest {};

TEST_P(CnsParity, EveryWidthHeightPatternStrideAndOffset) {
  const int max_w = 3 * 16 + 2;
  std::vector<uint8_t> src(70 * 8 + 64), a(140 * 8 + 64), b(140 * 8 + 64);
  for (int w = 1; w <= max_w; ++w)
    for (int h = 1; h <= 5; ++h)
      for (int pat = 0; pat < kPatternCount; ++pat) {
        const int sigma = (w + h + pat) % 4 == 0 ? 0 : ((w * 7 + pat) % 3 == 0 ? 255 : 10);
        const int off = (w * 5 + h * 3 + pat) % 64;  // misalignment of both planes
        const int64_t ss = w + (pat % 3) * 7, ds = 2 * w + (pat % 2) * 5;  // padded strides
        fill(src.data() + off, ss, w, h, pat, 77 + w * 11 + h);
        std::memset(a.data(), 0xA5, a.size());
        std::memset(b.data(), 0xA5, b.size());
        run_cns(RVK_ISA_PORTABLE, src.data() + off, ss, w, h, sigma, a.data() + off, ds);
        run_cns(isa(), src.data() + off, ss, w, h, sigma, b.data() + off, ds);
        ASSERT_EQ(a, b) << "w=" << w << " h=" << h << " " << pattern_name(pat)
                        << " sigma=" << sigma;
        // padding between rows untouched
        for (int y = 0; y + 1 < h; ++y)
          for (int64_t x = 2 * w; x < ds; ++x) ASSERT_EQ(b[off + y * ds + x], 0xA5);
      }
}

TEST_P(CnsParity, FrameSizesAllSigmas) {
  for (auto wh : {std::pair<int, int>{320, 240}, {640, 480}, {1280, 960}, {333, 17}}) {
    const int w = wh.first, h = wh.second;
    for (int pat : {kRandom, kNoisyRamp, kChecker})
      for (int sigma : {0, 3, 10, 255}) {
        if (w == 1280 && sigma != 10) continue;
        std::vector<uint8_t> src(static_cast<size_t>(w) * h), a(2 * src.size()), b(2 * src.size());
        fill(src.data(), w, w, h, pat, 99 + sigma);
        run_cns(RVK_ISA_PORTABLE, src.data(), w, w, h, sigma, a.data(), 2 * w);
        run_cns(isa(), src.data(), w, w, h, sigma, b.data(), 2 * w);
        ASSERT_EQ(a, b) << w << "x" << h << " " << pattern_name(pat) << " sigma=" << sigma;
      }
  }
}

// Every row of input and output ends at (or starts after) a PROT_NONE page: a single byte
// read or written outside a row faults.
TEST_P(CnsParity, PageGuardedRows) {
  using rvk_test::GuardedPlane;
  for (auto mode : {GuardedPlane::kEndAtPage, GuardedPlane::kStartAtPage})
    for (int w = 1; w <= 3 * 16 + 2; ++w)
      for (int h : {1, 3, 4}) {
        GuardedPlane src(static_cast<size_t>(w), h, mode), dst(2 * static_cast<size_t>(w), h, mode);
        for (int y = 0; y < h; ++y) fill(src.row(y), 0, w, 1, kRandom, 3 * w + y);
        std::vector<uint8_t> ref(2 * static_cast<size_t>(w) * h);
        run_cns(RVK_ISA_PORTABLE, src.data(), src.stride(), w, h, 10, ref.data(), 2 * w);
        run_cns(isa(), src.data(), src.stride(), w, h, 10, dst.data(), dst.stride());
        for (int y = 0; y < h; ++y)
          ASSERT_EQ(0, std::memcmp(dst.row(y), ref.data() + 2 * w * y, 2 * w)) << "w=" << w;
        // ROI path on the same guarded planes
        const rvk_rect r[2] = {{0, 0, w, h}, {w / 2, 0, w, h}};
        rvk_test::ScopedIsa scoped(isa());
        ASSERT_EQ(
            rvk_cns_rois(src.data(), src.stride(), w, h, nullptr, r, 2, dst.data(), dst.stride()),
            RVK_OK);
        for (int y = 0; y < h; ++y)
          ASSERT_EQ(0, std::memcmp(dst.row(y), ref.data() + 2 * w * y, 2 * w)) << "w=" << w;
      }
}

RVK_INSTANTIATE_FOR_SIMD_ISAS(CnsParity);

}  // namespace
