// Ball-table serialization (SPEC §5): round trips through a buffer and a file keep the set and
// the parameters; every damaged, truncated, extended or foreign table is refused and leaves the
// destination unchanged; the header layout is the documented one.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "rvk/rvk.h"
#include "tests/support/isa.h"

namespace {

struct Table {
  rvk_ball_table* t = nullptr;
  Table() { EXPECT_EQ(rvk_ball_table_create(&t), RVK_OK); }
  ~Table() { rvk_ball_table_destroy(t); }
};

std::vector<uint8_t> bits_of(const rvk_ball_table* t) {
  std::vector<uint8_t> b(131072);
  EXPECT_EQ(rvk_ball_table_bits(t, b.data(), static_cast<int64_t>(b.size())), RVK_OK);
  return b;
}

std::vector<uint8_t> save(const rvk_ball_table* t) {
  int64_t n = 0;
  EXPECT_EQ(rvk_ball_table_save(t, nullptr, 0, &n), RVK_OK);
  EXPECT_EQ(n, RVK_BALL_TABLE_BYTES);
  std::vector<uint8_t> buf(static_cast<size_t>(n));
  int64_t written = 0;
  EXPECT_EQ(rvk_ball_table_save(t, buf.data(), n, &written), RVK_OK);
  EXPECT_EQ(written, n);
  return buf;
}

// FNV-1a 64, restated for re-sealing deliberately altered tables.
uint64_t fnv(const uint8_t* p, size_t n) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}
void reseal(std::vector<uint8_t>* b) {
  const size_t off = b->size() - 8;
  const uint64_t h = fnv(b->data(), off);
  for (int k = 0; k < 8; ++k) (*b)[off + k] = static_cast<uint8_t>(h >> (8 * k));
}
uint32_t get32(const std::vector<uint8_t>& b, size_t off) {
  uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v |= static_cast<uint32_t>(b[off + k]) << (8 * k);
  return v;
}
void put32(std::vector<uint8_t>* b, size_t off, uint32_t v) {
  for (int k = 0; k < 4; ++k) (*b)[off + k] = static_cast<uint8_t>(v >> (8 * k));
}

// A generated table (procedural, small blur grid) with a few extra patterns.
void fill(rvk_ball_table* t) {
  rvk_ball_grid g;
  g.struct_size = sizeof g;
  rvk_ball_grid_preset(RVK_BALL_GRID_BHUMAN2016, &g);
  g.a_step_deg = g.b_step_deg = g.c_step_deg = 20;
  g.blur_count = 3;
  ASSERT_EQ(rvk_ball_table_generate(t, nullptr, &g, rvk_test::test_threads(2), nullptr, nullptr),
            RVK_OK);
}

TEST(BallTableFormat, BufferRoundTrip) {
  Table a, b;
  fill(a.t);
  const std::vector<uint8_t> buf = save(a.t);
  ASSERT_EQ(rvk_ball_table_load(b.t, buf.data(), static_cast<int64_t>(buf.size())), RVK_OK);
  EXPECT_EQ(bits_of(a.t), bits_of(b.t));
  rvk_ball_table_info ia, ib;
  ia.struct_size = sizeof ia;
  rvk_ball_table_info_get(a.t, &ia);
  ib.struct_size = sizeof ib;
  rvk_ball_table_info_get(b.t, &ib);
  EXPECT_EQ(std::memcmp(&ia, &ib, sizeof ia), 0);
  EXPECT_EQ(ib.surface, RVK_BALL_SURFACE_PROCEDURAL);
  EXPECT_EQ(ib.grid.blur_count, 3);
  EXPECT_EQ(ib.grid.a_step_deg, 20.0);
  EXPECT_GT(ib.pattern_count, 0u);
  // Saving again gives the same bytes.
  EXPECT_EQ(save(b.t), buf);
  // Documented layout: magic, version, header size, sample count, bit order, count.
  EXPECT_EQ(std::memcmp(buf.data(), "RVKBALL\0", 8), 0);
  EXPECT_EQ(get32(buf, 8), 1u);
  EXPECT_EQ(get32(buf, 12), 648u);
  EXPECT_EQ(get32(buf, 16), 20u);
  EXPECT_EQ(get32(buf, 20), 1u);
  EXPECT_EQ(get32(buf, 32), ib.pattern_count);
  // Bit p & 7 of byte 648 + (p >> 3) is pattern p.
  const std::vector<uint8_t> bits = bits_of(a.t);
  EXPECT_EQ(std::memcmp(buf.data() + 648, bits.data(), bits.size()), 0);
}

TEST(BallTableFormat, FileRoundTrip) {
  Table a, b;
  fill(a.t);
  ASSERT_EQ(rvk_ball_table_insert(a.t, 0x12345), RVK_OK);
  const std::string path = ::testing::TempDir() + "rvk_ball_table_format_test.bin";
  ASSERT_EQ(rvk_ball_table_save_file(a.t, path.c_str()), RVK_OK);
  ASSERT_EQ(rvk_ball_table_load_file(b.t, path.c_str()), RVK_OK);
  EXPECT_EQ(bits_of(a.t), bits_of(b.t));
  rvk_ball_table_info ib;
  ib.struct_size = sizeof ib;
  rvk_ball_table_info_get(b.t, &ib);
  EXPECT_EQ(ib.surface, RVK_BALL_SURFACE_EDITED);
  // A longer file (appended byte) and a shorter one are refused.
  std::FILE* f = std::fopen(path.c_str(), "ab");
  ASSERT_TRUE(f);
  std::fputc(0, f);
  std::fclose(f);
  EXPECT_EQ(rvk_ball_table_load_file(b.t, path.c_str()), RVK_ERR_CORRUPT_DATA);
  std::remove(path.c_str());
  EXPECT_EQ(rvk_ball_table_load_file(b.t, path.c_str()), RVK_ERR_IO);
  EXPECT_EQ(rvk_ball_table_save_file(a.t, "/nonexistent-dir/x.bin"), RVK_ERR_IO);
  EXPECT_EQ(rvk_ball_table_save_file(nullptr, path.c_str()), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_ball_table_load_file(b.t, nullptr), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(bits_of(a.t), bits_of(b.t));  // unchanged by the failed loads
}

TEST(BallTableFormat, EveryDamageIsRefused) {
  Table a, b;
  fill(a.t);
  const std::vector<uint8_t> good = save(a.t);
  ASSERT_EQ(rvk_ball_table_insert(b.t, 7), RVK_OK);
  const std::vector<uint8_t> before = bits_of(b.t);
  auto refused = [&](const std::vector<uint8_t>& buf, int64_t n) {
    const int32_t st = rvk_ball_table_load(b.t, buf.data(), n);
    EXPECT_TRUE(st == RVK_ERR_CORRUPT_DATA || st == RVK_ERR_INCOMPATIBLE_DATA) << st;
    return st;
  };
  // Every header byte and a sample of the bit set and checksum, each bit flipped.
  std::mt19937 rng(5);
  std::vector<size_t> positions;
  for (size_t i = 0; i < 648; ++i) positions.push_back(i);
  for (int i = 0; i < 2000; ++i) positions.push_back(648 + rng() % 131072);
  for (size_t i = good.size() - 8; i < good.size(); ++i) positions.push_back(i);
  for (size_t pos : positions) {
    std::vector<uint8_t> bad = good;
    bad[pos] ^= static_cast<uint8_t>(1u << (rng() % 8));
    refused(bad, static_cast<int64_t>(bad.size()));
  }
  // Truncated at every length class, extended by a byte.
  for (int64_t n : {int64_t{0}, int64_t{1}, int64_t{7}, int64_t{8}, int64_t{23}, int64_t{24},
                    int64_t{648}, int64_t{RVK_BALL_TABLE_BYTES - 1}})
    EXPECT_EQ(rvk_ball_table_load(b.t, good.data(), n), RVK_ERR_CORRUPT_DATA) << n;
  std::vector<uint8_t> longer = good;
  longer.push_back(0);
  EXPECT_EQ(rvk_ball_table_load(b.t, longer.data(), static_cast<int64_t>(longer.size())),
            RVK_ERR_CORRUPT_DATA);
  // Foreign: other magic, other version (both with a valid checksum) -> incompatible.
  std::vector<uint8_t> bad = good;
  bad[0] = 'X';
  reseal(&bad);
  EXPECT_EQ(refused(bad, static_cast<int64_t>(bad.size())), RVK_ERR_INCOMPATIBLE_DATA);
  bad = good;
  put32(&bad, 8, 2);
  reseal(&bad);
  EXPECT_EQ(refused(bad, static_cast<int64_t>(bad.size())), RVK_ERR_INCOMPATIBLE_DATA);
  // Made for other samples (sample hash), other sample count or bit order -> incompatible.
  for (size_t off : {size_t{16}, size_t{20}, size_t{24}}) {
    bad = good;
    bad[off] ^= 1;
    reseal(&bad);
    EXPECT_EQ(refused(bad, static_cast<int64_t>(bad.size())), RVK_ERR_INCOMPATIBLE_DATA) << off;
  }
  // Sealed but inconsistent: pattern count, header size, surface kind, blur count, reserved,
  // a NaN grid value, an extra pattern bit -> corrupt.
  for (size_t off : {size_t{32}, size_t{12}, size_t{36}, size_t{56}, size_t{60}}) {
    bad = good;
    put32(&bad, off, get32(bad, off) + 77);
    reseal(&bad);
    EXPECT_EQ(refused(bad, static_cast<int64_t>(bad.size())), RVK_ERR_CORRUPT_DATA) << off;
  }
  bad = good;
  for (int k = 0; k < 8; ++k) bad[64 + k] = 0xFF;  // a_min = NaN
  reseal(&bad);
  EXPECT_EQ(refused(bad, static_cast<int64_t>(bad.size())), RVK_ERR_CORRUPT_DATA);
  bad = good;
  bad[648 + 1000] ^= 0x10;  // one pattern more or less: count mismatch
  reseal(&bad);
  EXPECT_EQ(refused(bad, static_cast<int64_t>(bad.size())), RVK_ERR_CORRUPT_DATA);
  EXPECT_EQ(bits_of(b.t), before);  // nothing was loaded
}

TEST(BallTableFormat, SaveArguments) {
  Table a;
  std::vector<uint8_t> buf(RVK_BALL_TABLE_BYTES, 0xAB);
  int64_t n = 5;
  EXPECT_EQ(rvk_ball_table_save(a.t, buf.data(), RVK_BALL_TABLE_BYTES - 1, &n),
            RVK_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(n, RVK_BALL_TABLE_BYTES);
  for (uint8_t v : buf) ASSERT_EQ(v, 0xAB);  // nothing written
  EXPECT_EQ(rvk_ball_table_save(a.t, buf.data(), RVK_BALL_TABLE_BYTES, nullptr),
            RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_ball_table_save(nullptr, buf.data(), RVK_BALL_TABLE_BYTES, &n),
            RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_ball_table_load(a.t, nullptr, 10), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_ball_table_load(nullptr, buf.data(), 10), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_ball_table_load(a.t, buf.data(), -1), RVK_ERR_BAD_SIZE);
  // An empty table round-trips too.
  Table b;
  const std::vector<uint8_t> e = save(a.t);
  ASSERT_EQ(rvk_ball_table_load(b.t, e.data(), static_cast<int64_t>(e.size())), RVK_OK);
  uint32_t count = 1;
  rvk_ball_table_count(b.t, &count);
  EXPECT_EQ(count, 0u);
}

}  // namespace
