// Saved-table metadata that no writer of this library produces is refused even with a valid
// checksum (issue 16, item 6): every header field of the ball table against what generation,
// insert and clear can leave there, and the HCL table's fields against rvk_hcl_table_save.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "rvk/rvk.h"
#include "tests/support/isa.h"

namespace {

using Bytes = std::vector<uint8_t>;

void reseal_ball(Bytes* b) {
  const size_t off = b->size() - 8;
  uint64_t h = 0xcbf29ce484222325ull;
  for (size_t i = 0; i < off; ++i) h = (h ^ (*b)[i]) * 0x100000001b3ull;
  for (int k = 0; k < 8; ++k) (*b)[off + k] = static_cast<uint8_t>(h >> (8 * k));
}
void put32(Bytes* b, size_t off, uint32_t v) {
  for (int k = 0; k < 4; ++k) (*b)[off + k] = static_cast<uint8_t>(v >> (8 * k));
}
void putf64(Bytes* b, size_t off, double d) {
  uint64_t v;
  std::memcpy(&v, &d, 8);
  for (int k = 0; k < 8; ++k) (*b)[off + k] = static_cast<uint8_t>(v >> (8 * k));
}
double getf64(const Bytes& b, size_t off) {
  uint64_t v = 0;
  for (int k = 0; k < 8; ++k) v |= static_cast<uint64_t>(b[off + k]) << (8 * k);
  double d;
  std::memcpy(&d, &v, 8);
  return d;
}

struct Table {
  rvk_ball_table* t = nullptr;
  Table() { EXPECT_EQ(rvk_ball_table_create(&t), RVK_OK); }
  ~Table() { rvk_ball_table_destroy(t); }
  Bytes save() const {
    Bytes b(RVK_BALL_TABLE_BYTES);
    int64_t n = 0;
    EXPECT_EQ(rvk_ball_table_save(t, b.data(), RVK_BALL_TABLE_BYTES, &n), RVK_OK);
    return b;
  }
  int32_t load(const Bytes& b) {
    return rvk_ball_table_load(t, b.data(), static_cast<int64_t>(b.size()));
  }
};

rvk_ball_grid small_grid() {
  rvk_ball_grid g;
  g.struct_size = sizeof g;
  rvk_ball_grid_preset(RVK_BALL_GRID_BHUMAN2016, &g);
  g.a_step_deg = g.b_step_deg = g.c_step_deg = 20;
  g.blur_count = 3;
  return g;
}

// Header offsets (rvk.h): texture width 40, height 44, hash 48, blur_count 56, axes 64 + 8k
// (a min/max/step, b ..., c ...), blur da 136 + 8k, db 392 + 8k.
constexpr size_t kAxis = 64, kDa = 136, kDb = 392;

TEST(TableMetadata, BallHeaderFieldsTheWriterCannotProduceAreRefused) {
  Table procedural, texture, empty, edited_empty, edited_generated;
  const rvk_ball_grid g = small_grid();
  ASSERT_EQ(rvk_ball_table_generate(procedural.t, nullptr, &g, rvk_test::test_threads(2), nullptr,
                                    nullptr),
            RVK_OK);
  const uint8_t texels[8] = {0, 255, 0, 255, 255, 0, 255, 0};
  const rvk_ball_texture tex = {sizeof(rvk_ball_texture), 4, 2, 0, texels, 4};
  ASSERT_EQ(
      rvk_ball_table_generate(texture.t, &tex, &g, rvk_test::test_threads(2), nullptr, nullptr),
      RVK_OK);
  ASSERT_EQ(rvk_ball_table_insert(edited_empty.t, 12345), RVK_OK);
  ASSERT_EQ(rvk_ball_table_generate(edited_generated.t, &tex, &g, 1, nullptr, nullptr), RVK_OK);
  ASSERT_EQ(rvk_ball_table_insert(edited_generated.t, 12345), RVK_OK);

  // What the writer produces loads.
  Table dst;
  for (const Table* src : {&procedural, &texture, &empty, &edited_empty, &edited_generated})
    EXPECT_EQ(dst.load(src->save()), RVK_OK);

  struct Forgery {
    const char* what;
    const Table* base;
    std::function<void(Bytes*)> edit;
  };
  const std::vector<Forgery> forgeries = {
      {"non-zero blur da beyond blur_count", &procedural,
       [](Bytes* b) { putf64(b, kDa + 8 * 3, 1.0); }},
      {"non-zero blur db beyond blur_count", &procedural,
       [](Bytes* b) { putf64(b, kDb + 8 * 31, -2.0); }},
      {"negative zero beyond blur_count", &procedural,
       [](Bytes* b) { putf64(b, kDa + 8 * 4, -0.0); }},
      {"a_min below -3600", &procedural, [](Bytes* b) { putf64(b, kAxis + 0, -3600.5); }},
      {"b_max above 3600", &procedural, [](Bytes* b) { putf64(b, kAxis + 32, 4000.0); }},
      {"c_step zero", &procedural, [](Bytes* b) { putf64(b, kAxis + 64, 0.0); }},
      {"a_step negative", &procedural, [](Bytes* b) { putf64(b, kAxis + 16, -20.0); }},
      {"b_min > b_max", &procedural,
       [](Bytes* b) {
         const double mn = getf64(*b, kAxis + 24), mx = getf64(*b, kAxis + 32);
         putf64(b, kAxis + 24, mx);
         putf64(b, kAxis + 32, mn);
       }},
      {"more than 100000 values on an axis", &procedural,
       [](Bytes* b) { putf64(b, kAxis + 16, 1e-3); }},
      {"more than 2^40 rotations", &procedural,
       [](Bytes* b) {
         for (int k = 0; k < 3; ++k) {
           putf64(b, kAxis + 24 * k, -3000);
           putf64(b, kAxis + 24 * k + 8, 3000);
           putf64(b, kAxis + 24 * k + 16, 0.07);
         }
       }},
      {"blur offset above 3600", &procedural, [](Bytes* b) { putf64(b, kDa + 8, 3601.0); }},
      {"infinite blur offset", &procedural, [](Bytes* b) { putf64(b, kDb, 1.0 / 0.0); }},
      {"blur_count 33", &procedural, [](Bytes* b) { put32(b, 56, 33); }},
      {"blur_count -1", &procedural, [](Bytes* b) { put32(b, 56, 0xFFFFFFFFu); }},
      {"texture fields on a procedural table", &procedural,
       [](Bytes* b) {
         put32(b, 40, 4);
         put32(b, 44, 2);
       }},
      {"texture hash on a procedural table", &procedural, [](Bytes* b) { put32(b, 48, 1); }},
      {"texture width above 2^24", &texture, [](Bytes* b) { put32(b, 40, (1u << 24) + 1); }},
      {"texture height above 2^24", &texture, [](Bytes* b) { put32(b, 44, 0x7FFFFFFFu); }},
      {"texture width 0", &texture, [](Bytes* b) { put32(b, 40, 0); }},
      {"a grid on a 'none' table", &empty,
       [](Bytes* b) {
         for (int k = 0; k < 3; ++k) {
           putf64(b, kAxis + 24 * k, -60);
           putf64(b, kAxis + 24 * k + 8, 60);
           putf64(b, kAxis + 24 * k + 16, 2);
         }
       }},
      {"blur_count on a 'none' table", &empty, [](Bytes* b) { put32(b, 56, 2); }},
      {"texture fields on a 'none' table", &empty,
       [](Bytes* b) {
         put32(b, 40, 4);
         put32(b, 44, 2);
       }},
      {"a pattern on a 'none' table", &empty,
       [](Bytes* b) {
         (*b)[648] = 1;
         put32(b, 32, 1);
       }},
      {"a half grid on an 'edited' table", &edited_empty,
       [](Bytes* b) { putf64(b, kAxis + 16, 2); }},
      {"texture fields without a grid on an 'edited' table", &edited_empty,
       [](Bytes* b) {
         put32(b, 40, 4);
         put32(b, 44, 2);
       }},
      {"an out-of-range grid on an 'edited' table", &edited_generated,
       [](Bytes* b) { putf64(b, kAxis + 8, 5000.0); }},
      {"a generated table without patterns", &procedural,
       [](Bytes* b) {
         for (size_t i = 648; i < 648 + 131072; ++i) (*b)[i] = 0;
         put32(b, 32, 0);
       }},
      {"an 'edited' table without patterns", &edited_empty,
       [](Bytes* b) {
         for (size_t i = 648; i < 648 + 131072; ++i) (*b)[i] = 0;
         put32(b, 32, 0);
       }},
  };
  const Bytes before = dst.save();
  for (const Forgery& f : forgeries) {
    Bytes b = f.base->save();
    f.edit(&b);
    reseal_ball(&b);
    EXPECT_EQ(dst.load(b), RVK_ERR_CORRUPT_DATA) << f.what;
    EXPECT_TRUE(dst.save() == before) << f.what << ": the table changed";
  }
}

// HCL: every field of the header against what rvk_hcl_table_save writes (these checks were in
// place; the test pins them down beside the ball table's).
uint32_t crc32(const uint8_t* p, size_t n) {
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
  }
  return c ^ 0xFFFFFFFFu;
}
void reseal_hcl(Bytes* b) {
  const size_t off = b->size() - 4;
  put32(b, off, crc32(b->data(), off));
}

TEST(TableMetadata, HclHeaderFieldsTheWriterCannotProduceAreRefused) {
  const int32_t by = 2, bu = 2, bv = 2;
  std::vector<uint8_t> table(64);
  ASSERT_EQ(rvk_hcl_table_build(nullptr, by, bu, bv, 1, table.data(), 64), RVK_OK);
  int64_t n = 0;
  ASSERT_EQ(rvk_hcl_table_save(nullptr, by, bu, bv, table.data(), 64, nullptr, 0, &n), RVK_OK);
  Bytes good(static_cast<size_t>(n));
  ASSERT_EQ(rvk_hcl_table_save(nullptr, by, bu, bv, table.data(), 64, good.data(), n, &n), RVK_OK);
  ASSERT_EQ(rvk_hcl_table_load(good.data(), n, nullptr, nullptr, nullptr, nullptr, nullptr, 0),
            RVK_OK);
  struct Forgery {
    const char* what;
    std::function<void(Bytes*)> edit;
  };
  const std::vector<Forgery> forgeries = {
      {"bits_y 0", [](Bytes* b) { (*b)[8] = 0; }},
      {"class count 16", [](Bytes* b) { (*b)[11] = 16; }},
      {"class count above the entries given", [](Bytes* b) { (*b)[11] = 6; }},
      {"class id 0", [](Bytes* b) { (*b)[12] = 0; }},
      {"class id 16", [](Bytes* b) { (*b)[12 + 7] = 16; }},
      {"c_min > c_max",
       [](Bytes* b) {
         (*b)[12 + 3] = 200;
         (*b)[12 + 4] = 100;
       }},
      {"l_min > l_max",
       [](Bytes* b) {
         (*b)[12 + 5] = 200;
         (*b)[12 + 6] = 100;
       }},
      {"an unused class entry non-zero", [](Bytes* b) { (*b)[12 + 7 * 10 + 2] = 1; }},
      {"a reserved byte non-zero", [](Bytes* b) { (*b)[118] = 1; }},
      {"cell count wrong", [](Bytes* b) { put32(b, 120, 65); }},
      {"a cell above 15", [](Bytes* b) { (*b)[124 + 5] = 16; }},
  };
  for (const Forgery& f : forgeries) {
    Bytes b = good;
    f.edit(&b);
    reseal_hcl(&b);
    EXPECT_EQ(rvk_hcl_table_load(b.data(), static_cast<int64_t>(b.size()), nullptr, nullptr,
                                 nullptr, nullptr, nullptr, 0),
              RVK_ERR_CORRUPT_DATA)
        << f.what;
  }
}

}  // namespace
