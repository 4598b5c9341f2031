// rvk_hcl_apply: every ISA against a per-pixel look-up written in the test, on real frames,
// odd sizes, strides, misaligned and page-end buffers (source, class plane and table), both
// formats; golden hashes of the default class set on the real frames.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <vector>

#include "rvk/rvk.h"
#include "tests/hcl_test_reference.h"
#include "tests/support/frames.h"
#include "tests/support/isa.h"
#include "tests/support/page_buffer.h"
#include "tests/support/sha256.h"

namespace rvk_test {
namespace {

struct Bits {
  int y, u, v;
};
const Bits kBits[] = {{8, 8, 8}, {6, 6, 6}, {1, 1, 1}, {4, 5, 3}, {2, 8, 7}, {7, 3, 8}, {5, 8, 8}};

// Pseudo-random cells (a hash of the index): every index bit changes the answer.
std::vector<uint8_t> random_table(const Bits& b, uint32_t seed) {
  std::vector<uint8_t> t(size_t{1} << (b.y + b.u + b.v));
  for (size_t i = 0; i < t.size(); ++i) {
    uint32_t x = (static_cast<uint32_t>(i) + seed * 0x9E3779B9u) * 0x85EBCA6Bu;
    x ^= x >> 13;
    x *= 0xC2B2AE35u;
    x ^= x >> 16;
    t[i] = static_cast<uint8_t>(x & 15);
  }
  return t;
}

// The SPEC §2 index of one pixel, as the test reads it.
void expected_row(const uint8_t* src, int w, int format, const uint8_t* table, const Bits& b,
                  uint8_t* out) {
  for (int x = 0; x < w; ++x) {
    const uint8_t* q = src + 4 * (x / 2);
    const int Y = format == RVK_FORMAT_YUYV ? q[(x & 1) ? 2 : 0] : q[(x & 1) ? 3 : 1];
    const int U = format == RVK_FORMAT_YUYV ? q[1] : q[0];
    const int V = format == RVK_FORMAT_YUYV ? q[3] : q[2];
    const size_t i = (static_cast<size_t>(Y >> (8 - b.y)) << (b.u + b.v)) |
                     (static_cast<size_t>(U >> (8 - b.u)) << b.v) |
                     static_cast<size_t>(V >> (8 - b.v));
    out[x] = table[i];
  }
}

void fill(std::vector<uint8_t>& v, int pattern, std::mt19937& rng) {
  for (size_t i = 0; i < v.size(); ++i) {
    switch (pattern) {
      case 0: v[i] = static_cast<uint8_t>(rng()); break;
      case 1: v[i] = 0; break;
      case 2: v[i] = 255; break;
      case 3: v[i] = static_cast<uint8_t>(i * 7); break;
      default: v[i] = (i / 13) & 1 ? 255 : 0; break;
    }
  }
}

class HclApply : public IsaTest {};

TEST_P(HclApply, SizesStridesAlignment) {
  ScopedIsa scope(isa());
  ASSERT_EQ(rvk_selected_isa(RVK_KERNEL_HCL_APPLY), isa());
  std::mt19937 rng(1);
  int n = 0;
  for (const Bits& b : kBits) {
    const std::vector<uint8_t> table = random_table(b, 7 + n);
    for (int format : {RVK_FORMAT_YUYV, RVK_FORMAT_UYVY}) {
      for (int w = 2; w <= 3 * 64 + 2; w += 2) {  // 3 AVX-512 blocks + 2
        for (int h = 1; h <= 5; h += (w % 6 == 0 ? 1 : 4)) {
          const int pad = (n++ % 3) * 5, off = n % 64, doff = (n * 7) % 64;
          const int64_t ss = 2 * w + pad, ds = w + pad;
          std::vector<uint8_t> src(off + ss * h), dst(doff + ds * h + 8, 0xAB), want(dst);
          fill(src, n % 5, rng);
          for (int y = 0; y < h; ++y)
            expected_row(&src[off + y * ss], w, format, table.data(), b, &want[doff + y * ds]);
          ASSERT_EQ(rvk_hcl_apply(&src[off], ss, w, h, format, table.data(), table.size(), b.y, b.u,
                                  b.v, &dst[doff], ds),
                    RVK_OK);
          ASSERT_TRUE(dst == want)
              << "w " << w << " h " << h << " bits " << b.y << b.u << b.v << " format " << format;
        }
      }
    }
  }
}

// Source rows, class rows and the table itself end at (or start after) an inaccessible page.
TEST_P(HclApply, PageEndBuffers) {
  ScopedIsa scope(isa());
  std::mt19937 rng(2);
  const Bits bits[] = {{1, 1, 1}, {4, 4, 4}, {8, 8, 8}, {2, 3, 4}};
  for (const Bits& b : bits) {
    const std::vector<uint8_t> t = random_table(b, 3);
    for (bool table_at_end : {true, false}) {
      GuardedRow table(t.size(), table_at_end);
      std::memcpy(table.data(), t.data(), t.size());
      for (int w : {2, 14, 16, 18, 30, 32, 34, 62, 64, 66, 98, 126, 128, 130, 194, 640}) {
        for (auto mode : {GuardedPlane::kEndAtPage, GuardedPlane::kStartAtPage}) {
          const int h = 3;
          GuardedPlane src(2 * w, h, mode), dst(w, h, mode);
          std::vector<uint8_t> want(w);
          for (int y = 0; y < h; ++y)
            for (int x = 0; x < 2 * w; ++x) src.row(y)[x] = static_cast<uint8_t>(rng());
          for (int format : {RVK_FORMAT_YUYV, RVK_FORMAT_UYVY}) {
            ASSERT_EQ(rvk_hcl_apply(src.data(), src.stride(), w, h, format, table.data(), t.size(),
                                    b.y, b.u, b.v, dst.data(), dst.stride()),
                      RVK_OK);
            for (int y = 0; y < h; ++y) {
              expected_row(src.row(y), w, format, t.data(), b, want.data());
              ASSERT_EQ(0, std::memcmp(dst.row(y), want.data(), w)) << "w " << w;
            }
          }
        }
      }
    }
  }
}

// A table at every address mod 4 (the AVX-512 path gathers aligned words only from a 4-byte
// aligned table and reads a misaligned one with scalar loads), ending at an inaccessible page.
TEST_P(HclApply, MisalignedTable) {
  ScopedIsa scope(isa());
  std::mt19937 rng(4);
  for (const Bits& b : {Bits{1, 1, 1}, Bits{4, 4, 4}, Bits{2, 3, 4}}) {
    const std::vector<uint8_t> t = random_table(b, 11);
    for (int mis = 0; mis < 4; ++mis) {
      GuardedRow buf(t.size() + 3, true);
      uint8_t* table = buf.data() + (3 - mis);  // ends exactly at the page; start mod 4 varies
      std::memcpy(table, t.data(), t.size());
      for (int w : {2, 62, 64, 66, 130, 640}) {
        std::vector<uint8_t> src(2 * w), dst(w), want(w);
        for (uint8_t& v : src) v = static_cast<uint8_t>(rng());
        for (int format : {RVK_FORMAT_YUYV, RVK_FORMAT_UYVY}) {
          ASSERT_EQ(rvk_hcl_apply(src.data(), 2 * w, w, 1, format, table,
                                  static_cast<int64_t>(t.size()), b.y, b.u, b.v, dst.data(), w),
                    RVK_OK);
          expected_row(src.data(), w, format, t.data(), b, want.data());
          ASSERT_TRUE(dst == want)
              << "w " << w << " table address mod 4 " << (reinterpret_cast<uintptr_t>(table) & 3);
        }
      }
    }
  }
}

TEST_P(HclApply, RealFrames) {
  RVK_REQUIRE_SHARED_DATA();
  ScopedIsa scope(isa());
  const std::vector<Frame> frames = real_frames();
  ASSERT_FALSE(frames.empty());
  int n = 0;
  for (const Frame& f : frames) {
    for (const Bits& b : {kBits[0], kBits[1], kBits[3]}) {
      const std::vector<uint8_t> t = random_table(b, 100 + n++);
      std::vector<uint8_t> dst(static_cast<size_t>(f.width) * f.height), want(dst.size());
      for (int y = 0; y < f.height; ++y)
        expected_row(&f.yuyv[2 * static_cast<size_t>(f.width) * y], f.width, RVK_FORMAT_YUYV,
                     t.data(), b, &want[static_cast<size_t>(f.width) * y]);
      ASSERT_EQ(rvk_hcl_apply(f.yuyv.data(), 2 * f.width, f.width, f.height, RVK_FORMAT_YUYV,
                              t.data(), t.size(), b.y, b.u, b.v, dst.data(), f.width),
                RVK_OK);
      ASSERT_TRUE(dst == want) << f.name;
    }
  }
}

std::string golden_path() { return std::string(RVK_SOURCE_DIR) + "/tests/golden/hcl.sha256"; }

// Default class set, 8/8/8 table: hashes of the class plane computed with the restatement
// (every pixel classified from its own Y and its pair's U, V); each ISA's build + apply must
// give them. RVK_WRITE_GOLDEN=1 rewrites the file from the restatement.
TEST_P(HclApply, GoldenRealFrames) {
  RVK_REQUIRE_SHARED_DATA();
  const std::vector<Frame> frames = real_frames();
  ASSERT_FALSE(frames.empty());
  rvk_hcl_classes cs;
  cs.struct_size = sizeof cs;
  rvk_hcl_classes_default(&cs);
  std::map<std::string, std::string> ref;  // restatement's hashes
  for (const Frame& f : frames) {
    std::vector<uint8_t> cls(static_cast<size_t>(f.width) * f.height);
    for (size_t p = 0; p < cls.size(); ++p) {
      const uint8_t* q = &f.yuyv[4 * (p / 2)];
      const hcl_ref::Rgb c = hcl_ref::rgb(q[(p & 1) ? 2 : 0], q[1], q[3]);
      cls[p] = static_cast<uint8_t>(hcl_ref::classify(cs, hcl_ref::hcl(c.r, c.g, c.b)));
    }
    ref[f.name] = sha256_hex(cls.data(), cls.size());
  }
  if (std::getenv("RVK_WRITE_GOLDEN") && isa() == RVK_ISA_PORTABLE) {
    std::ofstream out(golden_path());
    for (const auto& kv : ref) out << kv.second << "  " << kv.first << "  hcl_class\n";
  }
  std::map<std::string, std::string> golden;
  std::ifstream in(golden_path());
  ASSERT_TRUE(in.good()) << golden_path();
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string hash, name, kind;
    ls >> hash >> name >> kind;
    if (kind == "hcl_class") golden[name] = hash;
  }
  ScopedIsa scope(isa());
  std::vector<uint8_t> table(1 << 24);
  ASSERT_EQ(rvk_hcl_table_build(&cs, 8, 8, 8, test_threads(0), table.data(), table.size()), RVK_OK);
  for (const Frame& f : frames) {
    ASSERT_EQ(golden.count(f.name), 1u) << "no golden hash for " << f.name;
    EXPECT_EQ(ref[f.name], golden[f.name]) << "restatement differs from golden: " << f.name;
    std::vector<uint8_t> cls(static_cast<size_t>(f.width) * f.height);
    ASSERT_EQ(rvk_hcl_apply(f.yuyv.data(), 2 * f.width, f.width, f.height, RVK_FORMAT_YUYV,
                            table.data(), table.size(), 8, 8, 8, cls.data(), f.width),
              RVK_OK);
    EXPECT_EQ(sha256_hex(cls.data(), cls.size()), golden[f.name]) << f.name;
  }
}

RVK_INSTANTIATE_FOR_ALL_ISAS(HclApply, RVK_KERNEL_HCL_APPLY);

}  // namespace
}  // namespace rvk_test
