// CNS: every SIMD ISA equals the portable reference byte for byte: every width 1 ... 3 AVX-512
// blocks (32 pixels) + 2, heights 1 ... 5, frame sizes, padded strides, misaligned pointers,
// rows that end at / start after an inaccessible page, random and structured content, several
// min_contrast.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "kernels/common/cns.h"
#include "tests/cns_test_util.h"
#include "tests/support/isa.h"
#include "tests/support/page_buffer.h"

namespace rvk {
namespace {
const IsaTable<CnsRowFn> kRowTable = RVK_ISA_TABLE(cns_row);
const IsaTable<CnsRowsFn> kRowsTable = RVK_ISA_TABLE(cns_rows);
}  // namespace
}  // namespace rvk

namespace {

using namespace cns_test;

// Runs rvk_cns with the library restricted to `isa`; dst is filled with `canary` first.
void run_cns(int32_t isa, const uint8_t* src, int64_t ss, int w, int h, int sigma, uint8_t* dst,
             int64_t ds) {
  rvk_test::ScopedIsa scoped(isa);
  ASSERT_EQ(rvk_selected_isa(RVK_KERNEL_CNS), isa);
  rvk_cns_params p;
  p.struct_size = sizeof p;
  rvk_cns_params_default(&p);
  p.min_contrast = sigma;
  ASSERT_EQ(rvk_cns(src, ss, w, h, &p, dst, ds), RVK_OK);
}

class CnsParity : public rvk_test::IsaTest {};

TEST_P(CnsParity, EveryWidthHeightPatternStrideAndOffset) {
  const int max_w = 3 * 32 + 2;  // 3 blocks of the widest path (AVX-512) + 2
  std::vector<uint8_t> src((max_w + 14) * 5 + 64), a((2 * max_w + 5) * 5 + 64),
      b((2 * max_w + 5) * 5 + 64);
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
    for (int w = 1; w <= 3 * 32 + 2; ++w)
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

// The row kernels directly, on column ranges [x0, x1) of every length up to 3 chunks' worth of
// boundaries (lengths around every multiple of the SIMD chunk and of the vector widths, several
// start columns as in ROI calls): the input rows hold exactly the bytes [x0-1, x1+1) and the
// output exactly [2*x0, 2*x1), each ending at (or starting after) an inaccessible page, so one
// byte read or written outside faults (also with read_end allowing up to 40 more input bytes,
// which then end at the page); the result equals the portable row kernel.
TEST_P(CnsParity, RowKernelChunkBoundariesGuarded) {
  const rvk::CnsRowFn ref_fn = rvk::kRowTable.get(RVK_ISA_PORTABLE), fn = rvk::kRowTable.get(isa());
  ASSERT_NE(fn, nullptr);
  const int32_t c = rvk::cns_math::kSimdChunk;
  std::vector<int32_t> lengths;
  for (int32_t n = 1; n <= 40; ++n) lengths.push_back(n);
  for (int32_t k = 1; k <= 3; ++k)
    for (int32_t n = k * c - 18; n <= k * c + 18; ++n) lengths.push_back(n);
  std::mt19937 rng(17);
  for (int32_t n : lengths)
    for (int32_t x0 : {1, 2, 9, 200})
      for (int32_t extra : {0, 1, 15, 40})  // readable bytes beyond x1 + 1 (CnsRowParams::read_end)
        for (bool at_end : {true, false}) {
          if (extra != 0 && !at_end) continue;  // the guard page after the row is what counts
          const int32_t x1 = x0 + n;
          const size_t in_bytes = static_cast<size_t>(n) + 2 + extra,
                       out_bytes = 2 * static_cast<size_t>(n);
          rvk_test::GuardedRow a(in_bytes, at_end), b(in_bytes, at_end), d(in_bytes, at_end);
          rvk_test::GuardedRow out(out_bytes, at_end);
          for (size_t i = 0; i < in_bytes; ++i) {
            // mostly smooth with noise and steps, so g covers its whole range
            const int base = static_cast<int>((i * 7) % 256);
            a.data()[i] = static_cast<uint8_t>(base + rng() % 5);
            b.data()[i] = static_cast<uint8_t>((i / 13) % 2 ? 250 : rng() % 256);
            d.data()[i] = static_cast<uint8_t>(rng() % 3 == 0 ? rng() : base);
          }
          // pixel 0 of each row lies before the accessible bytes (never dereferenced)
          const uint8_t *r0 = a.data() - (x0 - 1), *r1 = b.data() - (x0 - 1),
                        *r2 = d.data() - (x0 - 1);
          for (int32_t bias : {0, 25600, 256 * 255 * 255}) {
            const rvk::CnsRowParams p{bias, extra == 0 ? 0 : x1 + 1 + extra};
            std::vector<uint8_t> want(2 * static_cast<size_t>(x1));
            ref_fn(r0, r1, r2, x0, x1, p, want.data());
            std::memset(out.data(), 0x77, out_bytes);
            fn(r0, r1, r2, x0, x1, p, out.data() - 2 * x0);
            ASSERT_EQ(0, std::memcmp(out.data(), want.data() + 2 * x0, out_bytes))
                << "n=" << n << " x0=" << x0 << " bias=" << bias << " at_end=" << at_end
                << " extra=" << extra;
          }
        }
}

// The multi-row kernel directly (its rolling per-row sums), on random row and column ranges of
// frames whose every input and output row ends at (or starts right after) an inaccessible page,
// with read_end at the row's end or exactly x1 + 1: equal to the portable one, and no byte of
// the output outside [2*x0, 2*x1) of rows [y0, y1) changes.
TEST_P(CnsParity, RowsKernelRangesGuarded) {
  const rvk::CnsRowsFn ref_fn = rvk::kRowsTable.get(RVK_ISA_PORTABLE),
                       fn = rvk::kRowsTable.get(isa());
  ASSERT_NE(fn, nullptr);
  const int32_t c = rvk::cns_math::kSimdChunk;
  std::mt19937 rng(29);
  for (int32_t w : {3, 4, 9, 17, 33, 40, c + 1, c + 9, 2 * c + 3})
    for (auto mode : {rvk_test::GuardedPlane::kEndAtPage, rvk_test::GuardedPlane::kStartAtPage})
      for (int trial = 0; trial < 6; ++trial) {
        const int h = 3 + trial % 5;
        rvk_test::GuardedPlane src(static_cast<size_t>(w), h, mode);
        rvk_test::GuardedPlane out(2 * static_cast<size_t>(w), h, mode);
        for (int y = 0; y < h; ++y)
          for (int32_t x = 0; x < w; ++x) {
            const uint32_t r = static_cast<uint32_t>(rng());
            src.row(y)[x] = static_cast<uint8_t>(trial % 2 ? r : (x * 5 + y * 3 + r % 7) & 255);
          }
        const int32_t y0 = 1 + static_cast<int32_t>(rng() % static_cast<uint32_t>(h - 2));
        const int32_t y1 = y0 + static_cast<int32_t>(rng() % static_cast<uint32_t>(h - 1 - y0 + 1));
        const int32_t x0 = 1 + static_cast<int32_t>(rng() % static_cast<uint32_t>(w - 2));
        const int32_t x1 = x0 + static_cast<int32_t>(rng() % static_cast<uint32_t>(w - 1 - x0 + 1));
        for (int32_t bias : {0, 25600}) {
          const rvk::CnsRowParams p{bias, trial % 3 == 0 ? x1 + 1 : w};
          std::vector<uint8_t> want(2 * static_cast<size_t>(w) * h, 0x5A);
          ref_fn(src.data(), src.stride(), y0, y1, x0, x1, p, want.data(), 2 * w);
          for (int y = 0; y < h; ++y) std::memset(out.row(y), 0x5A, 2 * static_cast<size_t>(w));
          fn(src.data(), src.stride(), y0, y1, x0, x1, p, out.data(), out.stride());
          for (int y = 0; y < h; ++y)
            ASSERT_EQ(0, std::memcmp(out.row(y), want.data() + 2 * static_cast<size_t>(w) * y,
                                     2 * static_cast<size_t>(w)))
                << "w=" << w << " h=" << h << " rows " << y0 << ".." << y1 << " cols " << x0 << ".."
                << x1 << " bias=" << bias << " row " << y;
        }
      }
}

// Whole frames whose interior widths straddle chunk boundaries, and ROIs crossing them.
TEST_P(CnsParity, WidthsAndRoisAroundChunkBoundaries) {
  const int32_t c = rvk::cns_math::kSimdChunk;
  for (int w : {c, c + 1, c + 2, c + 3, c + 17, 2 * c + 2, 2 * c + 5, 3 * c - 7})
    for (int pat : {kRandom, kNoisyRamp, kStepX})
      for (int sigma : {0, 10}) {
        const int h = 4;
        std::vector<uint8_t> src(static_cast<size_t>(w) * h), a(2 * src.size()), b(2 * src.size());
        fill(src.data(), w, w, h, pat, 5 + w + sigma);
        run_cns(RVK_ISA_PORTABLE, src.data(), w, w, h, sigma, a.data(), 2 * w);
        run_cns(isa(), src.data(), w, w, h, sigma, b.data(), 2 * w);
        ASSERT_EQ(a, b) << w << " " << pattern_name(pat) << " sigma=" << sigma;
        rvk_cns_params prm;
        prm.struct_size = sizeof prm;
        rvk_cns_params_default(&prm);
        prm.min_contrast = sigma;
        const rvk_rect rects[4] = {
            {c - 5, 0, 11, h}, {3, 1, c + 1, 2}, {c / 2, 0, c, h}, {w - 20, 0, 40, h}};
        std::vector<uint8_t> r(b.size(), 0x3C);
        rvk_test::ScopedIsa scoped(isa());
        ASSERT_EQ(rvk_cns_rois(src.data(), w, w, h, &prm, rects, 4, r.data(), 2 * w), RVK_OK);
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) {
            bool inside = false;
            for (const rvk_rect& t : rects)
              inside |= x >= t.x && x < t.x + t.width && y >= t.y && y < t.y + t.height;
            for (int k = 0; k < 2; ++k)
              ASSERT_EQ(r[2 * (y * w + x) + k], inside ? a[2 * (y * w + x) + k] : 0x3C)
                  << "w=" << w << " x=" << x << " y=" << y;
          }
      }
}

RVK_INSTANTIATE_FOR_SIMD_ISAS(CnsParity, RVK_KERNEL_CNS);

}  // namespace
