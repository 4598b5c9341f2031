// Ball-table set operations and lookups: single and batched contains against a std::set model,
// bit export, sample points, and argument errors.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <set>
#include <vector>

#include "rvk/rvk.h"
#include "tests/ball_table_reference.h"

namespace {

TEST(BallTableLookup, SingleAndBatchMatchModel) {
  rvk_ball_table* t = nullptr;
  ASSERT_EQ(rvk_ball_table_create(&t), RVK_OK);
  std::mt19937 rng(11);
  std::set<uint32_t> model;
  for (int i = 0; i < 5000; ++i) {
    const uint32_t p = rng() & 0xFFFFF;
    model.insert(p);
    ASSERT_EQ(rvk_ball_table_insert(t, p), RVK_OK);
  }
  for (uint32_t p : {0u, 0xFFFFFu}) {
    model.insert(p);
    rvk_ball_table_insert(t, p);
  }
  uint32_t count = 0;
  ASSERT_EQ(rvk_ball_table_count(t, &count), RVK_OK);
  EXPECT_EQ(count, model.size());
  // Every pattern, single lookups.
  for (uint32_t p = 0; p < (1u << 20); ++p) {
    int32_t found = -1;
    ASSERT_EQ(rvk_ball_table_contains(t, p, &found), RVK_OK);
    ASSERT_EQ(found, model.count(p) ? 1 : 0) << p;
  }
  // Batches of every length 0 ... 70, then all 2^20 at once.
  std::vector<uint32_t> q(1u << 20);
  for (uint32_t p = 0; p < q.size(); ++p) q[p] = (p * 2654435761u) & 0xFFFFF;
  std::vector<uint8_t> found(q.size(), 9);
  for (int n = 0; n <= 70; ++n) {
    std::fill(found.begin(), found.end(), 9);
    ASSERT_EQ(rvk_ball_table_contains_batch(t, q.data() + n, n, found.data()), RVK_OK);
    for (int i = 0; i < n; ++i) ASSERT_EQ(found[i], model.count(q[n + i]) ? 1 : 0);
    EXPECT_EQ(found[n], 9);  // nothing written past count
  }
  ASSERT_EQ(
      rvk_ball_table_contains_batch(t, q.data(), static_cast<int32_t>(q.size()), found.data()),
      RVK_OK);
  for (size_t i = 0; i < q.size(); ++i) ASSERT_EQ(found[i], model.count(q[i]) ? 1 : 0);
  // Bits export.
  std::vector<uint8_t> bits(131072);
  ASSERT_EQ(rvk_ball_table_bits(t, bits.data(), 131072), RVK_OK);
  for (uint32_t p = 0; p < (1u << 20); p += 97)
    ASSERT_EQ((bits[p >> 3] >> (p & 7)) & 1, model.count(p) ? 1 : 0);
  EXPECT_EQ(rvk_ball_table_bits(t, bits.data(), 131071), RVK_ERR_BUFFER_TOO_SMALL);
  // Clear.
  ASSERT_EQ(rvk_ball_table_clear(t), RVK_OK);
  rvk_ball_table_count(t, &count);
  EXPECT_EQ(count, 0u);
  rvk_ball_table_destroy(t);
}

TEST(BallTableLookup, Errors) {
  rvk_ball_table* t = nullptr;
  EXPECT_EQ(rvk_ball_table_create(nullptr), RVK_ERR_NULL_POINTER);
  ASSERT_EQ(rvk_ball_table_create(&t), RVK_OK);
  rvk_ball_table_destroy(nullptr);  // accepted
  int32_t found = 7;
  EXPECT_EQ(rvk_ball_table_contains(t, 1u << 20, &found), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(found, 7);
  EXPECT_EQ(rvk_ball_table_contains(t, 0, nullptr), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_ball_table_contains(nullptr, 0, &found), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_ball_table_insert(t, 1u << 20), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(rvk_ball_table_insert(nullptr, 1), RVK_ERR_NULL_POINTER);
  uint32_t q[3] = {1, 0x100000, 2};
  uint8_t f[3] = {9, 9, 9};
  EXPECT_EQ(rvk_ball_table_contains_batch(t, q, 3, f), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(f[0], 9);  // no write on error
  EXPECT_EQ(rvk_ball_table_contains_batch(t, q, -1, f), RVK_ERR_BAD_SIZE);
  EXPECT_EQ(rvk_ball_table_contains_batch(t, nullptr, 1, f), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_ball_table_contains_batch(t, q, 1, nullptr), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_ball_table_contains_batch(t, nullptr, 0, nullptr), RVK_OK);
  EXPECT_EQ(rvk_ball_table_contains_batch(t, q, 1, reinterpret_cast<uint8_t*>(q) + 2),
            RVK_ERR_OVERLAP);
  EXPECT_EQ(rvk_ball_table_count(t, nullptr), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_ball_table_clear(nullptr), RVK_ERR_NULL_POINTER);
  rvk_ball_table_info info;
  EXPECT_EQ(rvk_ball_table_info_get(t, nullptr), RVK_ERR_NULL_POINTER);
  info.struct_size = sizeof info;
  ASSERT_EQ(rvk_ball_table_info_get(t, &info), RVK_OK);
  EXPECT_EQ(info.surface, RVK_BALL_SURFACE_NONE);
  EXPECT_EQ(info.struct_size, sizeof info);
  rvk_ball_table_destroy(t);
  EXPECT_STRNE(rvk_status_string(RVK_ERR_CANCELLED), rvk_status_string(12345));
}

TEST(BallTableLookup, SamplePointsAreTheSpecs) {
  double xyz[60];
  EXPECT_EQ(rvk_ball_sample_points(nullptr), RVK_ERR_NULL_POINTER);
  ASSERT_EQ(rvk_ball_sample_points(xyz), RVK_OK);
  for (int i = 0; i < 20; ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(xyz[3 * i + k], ball_ref::kS[i][k]) << i;
    const double n =
        xyz[3 * i] * xyz[3 * i] + xyz[3 * i + 1] * xyz[3 * i + 1] + xyz[3 * i + 2] * xyz[3 * i + 2];
    EXPECT_NEAR(n, 1.0, 1e-15);
    EXPECT_LE(xyz[3 * i + 1], 0.5);  // SPEC: y <= 0.5 and z <= -0.5
    EXPECT_LE(xyz[3 * i + 2], -0.5);
  }
}

}  // namespace
