// rvk_hcl_table_save / _load: the format restated in the test (layout, CRC-32 written here
// bit by bit), round trips, every flipped byte and every truncation detected, loads of damaged
// buffers that end at an inaccessible page, no write on error.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "rvk/rvk.h"
#include "tests/support/page_buffer.h"

namespace rvk_test {
namespace {

uint32_t crc32_bitwise(const uint8_t* p, size_t n) {  // IEEE 802.3, one bit at a time
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

struct Saved {
  rvk_hcl_classes classes;
  std::vector<uint8_t> table, bytes;
};

Saved make_saved(int by, int bu, int bv) {
  Saved s;
  s.classes.struct_size = sizeof s.classes;
  rvk_hcl_classes_default(&s.classes);
  int64_t n = 0;
  EXPECT_EQ(rvk_hcl_table_size(by, bu, bv, &n), RVK_OK);
  s.table.resize(n);
  EXPECT_EQ(rvk_hcl_table_build(&s.classes, by, bu, bv, 1, s.table.data(), n), RVK_OK);
  int64_t need = 0;
  EXPECT_EQ(rvk_hcl_table_save(&s.classes, by, bu, bv, s.table.data(), n, nullptr, 0, &need),
            RVK_OK);
  EXPECT_EQ(need, 128 + n);
  s.bytes.resize(need);
  int64_t written = 0;
  EXPECT_EQ(
      rvk_hcl_table_save(&s.classes, by, bu, bv, s.table.data(), n, s.bytes.data(), need, &written),
      RVK_OK);
  EXPECT_EQ(written, need);
  return s;
}

bool is_load_error(int32_t st) {
  return st == RVK_ERR_CORRUPT_DATA || st == RVK_ERR_INCOMPATIBLE_DATA ||
         st == RVK_ERR_BUFFER_TOO_SMALL;
}

TEST(HclFormat, LayoutAsDocumented) {
  const Saved s = make_saved(4, 5, 3);
  const std::vector<uint8_t>& b = s.bytes;
  ASSERT_EQ(b.size(), 128u + 4096u);
  EXPECT_EQ(0, std::memcmp(b.data(), "RVKHCL", 6));
  EXPECT_EQ(b[6] | b[7] << 8, RVK_HCL_FORMAT_VERSION);
  EXPECT_EQ(b[8], 4);
  EXPECT_EQ(b[9], 5);
  EXPECT_EQ(b[10], 3);
  EXPECT_EQ(b[11], s.classes.count);
  for (int k = 0; k < 15; ++k) {
    const uint8_t* e = &b[12 + 7 * k];
    if (k < s.classes.count) {
      const rvk_hcl_class& c = s.classes.classes[k];
      const int f[7] = {c.id, c.h_min, c.h_max, c.c_min, c.c_max, c.l_min, c.l_max};
      for (int i = 0; i < 7; ++i) EXPECT_EQ(e[i], f[i]);
    } else {
      for (int i = 0; i < 7; ++i) EXPECT_EQ(e[i], 0);
    }
  }
  EXPECT_EQ(b[120] | b[121] << 8 | b[122] << 16 | static_cast<uint32_t>(b[123]) << 24, 4096u);
  EXPECT_EQ(0, std::memcmp(&b[124], s.table.data(), 4096));
  const size_t e = 124 + 4096;
  const uint32_t stored =
      b[e] | b[e + 1] << 8 | b[e + 2] << 16 | static_cast<uint32_t>(b[e + 3]) << 24;
  EXPECT_EQ(stored, crc32_bitwise(b.data(), e));
  EXPECT_EQ(crc32_bitwise(reinterpret_cast<const uint8_t*>("123456789"), 9), 0xCBF43926u);
}

TEST(HclFormat, RoundTrip) {
  static const int kBits[][3] = {{6, 6, 6}, {1, 1, 1}, {8, 8, 8}, {2, 8, 7}};
  for (const int* bits : kBits) {
    const Saved s = make_saved(bits[0], bits[1], bits[2]);
    int32_t by = 0, bu = 0, bv = 0;
    rvk_hcl_classes cs;
    std::memset(&cs, 0x5A, sizeof cs);
    cs.struct_size = sizeof cs;
    // Query (table NULL), then load.
    ASSERT_EQ(rvk_hcl_table_load(s.bytes.data(), s.bytes.size(), &cs, &by, &bu, &bv, nullptr, 0),
              RVK_OK);
    EXPECT_EQ(by, bits[0]);
    EXPECT_EQ(bu, bits[1]);
    EXPECT_EQ(bv, bits[2]);
    EXPECT_EQ(0, std::memcmp(&cs, &s.classes, sizeof cs));  // unused entries zeroed too
    int64_t n = 0;
    ASSERT_EQ(rvk_hcl_table_size(by, bu, bv, &n), RVK_OK);
    std::vector<uint8_t> t(n + 1, 0xEE);
    ASSERT_EQ(rvk_hcl_table_load(s.bytes.data(), s.bytes.size(), nullptr, nullptr, nullptr, nullptr,
                                 t.data(), n),
              RVK_OK);
    EXPECT_TRUE(std::equal(s.table.begin(), s.table.end(), t.begin()));
    EXPECT_EQ(t[n], 0xEE);
    // Verify-only mode.
    EXPECT_EQ(rvk_hcl_table_load(s.bytes.data(), s.bytes.size(), nullptr, nullptr, nullptr, nullptr,
                                 nullptr, 0),
              RVK_OK);
  }
}

TEST(HclFormat, EveryFlippedByteIsDetected) {
  const Saved s = make_saved(4, 4, 4);
  std::vector<uint8_t> b = s.bytes, t(4096);
  for (size_t i = 0; i < b.size(); ++i) {
    for (uint8_t x : {0x01, 0x80, 0xFF, 0x10}) {
      b[i] ^= x;
      const int32_t st = rvk_hcl_table_load(b.data(), b.size(), nullptr, nullptr, nullptr, nullptr,
                                            t.data(), t.size());
      ASSERT_TRUE(is_load_error(st)) << "byte " << i << " xor " << int(x) << " status " << st;
      b[i] ^= x;
    }
  }
}

TEST(HclFormat, EveryTruncationIsDetected) {
  const Saved s = make_saved(4, 4, 4);
  std::vector<uint8_t> t(4096);
  for (size_t n = 0; n < s.bytes.size(); ++n) {
    const int32_t st = rvk_hcl_table_load(s.bytes.data(), n, nullptr, nullptr, nullptr, nullptr,
                                          t.data(), t.size());
    ASSERT_TRUE(is_load_error(st)) << "length " << n << " status " << st;
  }
  std::vector<uint8_t> longer = s.bytes;
  longer.push_back(0);
  EXPECT_EQ(rvk_hcl_table_load(longer.data(), longer.size(), nullptr, nullptr, nullptr, nullptr,
                               t.data(), t.size()),
            RVK_ERR_CORRUPT_DATA);
}

// Damaged buffers placed so that their last byte is followed by an inaccessible page: a load
// that read past the stated length would fault.
TEST(HclFormat, DamagedBuffersAtPageEnd) {
  const Saved s = make_saved(4, 4, 4);
  std::vector<uint8_t> t(4096);
  for (size_t n : {size_t{0}, size_t{1}, size_t{5}, size_t{6}, size_t{7}, size_t{8}, size_t{100},
                   size_t{127}, size_t{128}, size_t{1000}, s.bytes.size() - 1, s.bytes.size()}) {
    GuardedRow row(n);
    std::memcpy(row.data(), s.bytes.data(), n);
    if (n == s.bytes.size()) row.data()[n / 2] ^= 0x40;  // full length, damaged cell
    const int32_t st =
        rvk_hcl_table_load(row.data(), n, nullptr, nullptr, nullptr, nullptr, t.data(), t.size());
    EXPECT_TRUE(is_load_error(st)) << n;
  }
  // A header that claims 8/8/8 bits in a short buffer.
  std::vector<uint8_t> lie(s.bytes.begin(), s.bytes.begin() + 200);
  lie[8] = lie[9] = lie[10] = 8;
  GuardedRow row(lie.size());
  std::memcpy(row.data(), lie.data(), lie.size());
  EXPECT_EQ(
      rvk_hcl_table_load(row.data(), lie.size(), nullptr, nullptr, nullptr, nullptr, nullptr, 0),
      RVK_ERR_CORRUPT_DATA);
}

TEST(HclFormat, ForeignAndOtherVersions) {
  std::mt19937 rng(9);
  std::vector<uint8_t> junk(5000);
  for (auto& x : junk) x = static_cast<uint8_t>(rng());
  EXPECT_EQ(
      rvk_hcl_table_load(junk.data(), junk.size(), nullptr, nullptr, nullptr, nullptr, nullptr, 0),
      RVK_ERR_INCOMPATIBLE_DATA);
  Saved s = make_saved(3, 3, 3);
  s.bytes[6] = 2;  // version 2
  EXPECT_EQ(rvk_hcl_table_load(s.bytes.data(), s.bytes.size(), nullptr, nullptr, nullptr, nullptr,
                               nullptr, 0),
            RVK_ERR_INCOMPATIBLE_DATA);
  EXPECT_EQ(rvk_hcl_table_load(nullptr, 10, nullptr, nullptr, nullptr, nullptr, nullptr, 0),
            RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_hcl_table_load(s.bytes.data(), -1, nullptr, nullptr, nullptr, nullptr, nullptr, 0),
            RVK_ERR_CORRUPT_DATA);
  // A consistent file (valid CRC) whose fields are out of range is still refused.
  Saved z = make_saved(3, 3, 3);
  z.bytes[12] = 0;  // class id 0
  const size_t e = z.bytes.size() - 4;
  const uint32_t c = crc32_bitwise(z.bytes.data(), e);
  for (int i = 0; i < 4; ++i) z.bytes[e + i] = static_cast<uint8_t>(c >> (8 * i));
  EXPECT_EQ(rvk_hcl_table_load(z.bytes.data(), z.bytes.size(), nullptr, nullptr, nullptr, nullptr,
                               nullptr, 0),
            RVK_ERR_CORRUPT_DATA);
}

TEST(HclFormat, NoWriteOnError) {
  const Saved s = make_saved(4, 4, 4);
  // Save into a buffer one byte short: refused, size reported, buffer untouched.
  std::vector<uint8_t> buf(s.bytes.size() - 1, 0xCD);
  int64_t written = 0;
  EXPECT_EQ(rvk_hcl_table_save(&s.classes, 4, 4, 4, s.table.data(), 4096, buf.data(), buf.size(),
                               &written),
            RVK_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(written, static_cast<int64_t>(s.bytes.size()));
  for (uint8_t x : buf) ASSERT_EQ(x, 0xCD);
  // Load into a table one byte short: refused, no output written.
  std::vector<uint8_t> t(4095, 0xCD);
  int32_t by = -1;
  EXPECT_EQ(rvk_hcl_table_load(s.bytes.data(), s.bytes.size(), nullptr, &by, nullptr, nullptr,
                               t.data(), t.size()),
            RVK_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(by, -1);
  for (uint8_t x : t) ASSERT_EQ(x, 0xCD);
  // Output class set of a wrong struct_size.
  rvk_hcl_classes cs;
  cs.struct_size = 8;
  EXPECT_EQ(rvk_hcl_table_load(s.bytes.data(), s.bytes.size(), &cs, nullptr, nullptr, nullptr,
                               nullptr, 0),
            RVK_ERR_BAD_STRUCT_SIZE);
  // Cells that are not class ids cannot be saved.
  std::vector<uint8_t> bad = s.table;
  bad[17] = 16;
  std::vector<uint8_t> out(s.bytes.size());
  EXPECT_EQ(
      rvk_hcl_table_save(&s.classes, 4, 4, 4, bad.data(), 4096, out.data(), out.size(), &written),
      RVK_ERR_BAD_PARAM);
  // Overlap of the save buffer and the table.
  std::vector<uint8_t> both(s.bytes.size() + 4096);
  std::memcpy(both.data(), s.table.data(), 4096);
  EXPECT_EQ(rvk_hcl_table_save(&s.classes, 4, 4, 4, both.data(), 4096, both.data() + 100,
                               s.bytes.size(), &written),
            RVK_ERR_OVERLAP);
}

}  // namespace
}  // namespace rvk_test
