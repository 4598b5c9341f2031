// Otsu (SPEC §4) against an independent restatement written here: every t scored from direct
// sums as the between-class form (n_b S_d - n_d S_b)^2 / (n_d n_b) (equivalent to the SPEC's
// S_d^2/n_d + S_b^2/n_b: their difference is the constant S^2/N, times N), compared exactly
// with a small arbitrary-precision integer product, strict improvement only (ties -> lowest t).
// Also hand-computed cases, the sample-list path, struct_size handling and every error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include "kernels/common/otsu.h"
#include "rvk/rvk.h"

namespace {

// Unsigned big integer, little-endian 32-bit limbs: just multiply and compare.
using Big = std::vector<uint32_t>;

Big big_from(unsigned __int128 v) {
  Big b;
  while (v) {
    b.push_back(static_cast<uint32_t>(v));
    v >>= 32;
  }
  return b;
}

Big big_mul(const Big& a, const Big& b) {
  Big r(a.size() + b.size() + 1, 0);
  for (size_t i = 0; i < a.size(); ++i) {
    uint64_t carry = 0;
    for (size_t j = 0; j < b.size(); ++j) {
      const uint64_t cur = static_cast<uint64_t>(a[i]) * b[j] + r[i + j] + carry;
      r[i + j] = static_cast<uint32_t>(cur);
      carry = cur >> 32;
    }
    for (size_t k = i + b.size(); carry; ++k) {
      const uint64_t cur = static_cast<uint64_t>(r[k]) + carry;
      r[k] = static_cast<uint32_t>(cur);
      carry = cur >> 32;
    }
  }
  while (!r.empty() && r.back() == 0) r.pop_back();
  return r;
}

int big_cmp(const Big& a, const Big& b) {
  if (a.size() != b.size()) return a.size() < b.size() ? -1 : 1;
  for (size_t i = a.size(); i-- > 0;)
    if (a[i] != b[i]) return a[i] < b[i] ? -1 : 1;
  return 0;
}

struct Expected {
  int threshold = -1;  // -1: none
  uint64_t nd = 0, nb = 0, sd = 0, sb = 0;
};

Expected restatement(const uint32_t* hist) {
  Expected best;
  Big best_num, best_den;
  uint64_t n = 0, s = 0;
  for (int v = 0; v < 256; ++v) {
    n += hist[v];
    s += static_cast<uint64_t>(v) * hist[v];
  }
  for (int t = 0; t < 256; ++t) {
    uint64_t nd = 0, sd = 0;
    for (int v = 0; v <= t; ++v) {
      nd += hist[v];
      sd += static_cast<uint64_t>(v) * hist[v];
    }
    const uint64_t nb = n - nd, sb = s - sd;
    if (nd == 0 || nb == 0) continue;
    const __int128 q = static_cast<__int128>(nb) * sd - static_cast<__int128>(nd) * sb;
    const unsigned __int128 aq = static_cast<unsigned __int128>(q < 0 ? -q : q);
    const Big num = big_mul(big_from(aq), big_from(aq));
    const Big den = big_from(static_cast<unsigned __int128>(nd) * nb);
    if (best.threshold < 0 || big_cmp(big_mul(num, best_den), big_mul(best_num, den)) > 0) {
      best = Expected{t, nd, nb, sd, sb};
      best_num = num;
      best_den = den;
    }
  }
  if (best.threshold < 0) best = Expected{-1, n, 0, s, 0};
  return best;
}

void expect_matches(const uint32_t* hist, const rvk::OtsuResult& r, const char* what) {
  const Expected e = restatement(hist);
  SCOPED_TRACE(what);
  EXPECT_EQ(r.found, e.threshold >= 0 ? 1 : 0);
  EXPECT_EQ(r.threshold, e.threshold);
  EXPECT_EQ(r.count_dark, e.nd);
  EXPECT_EQ(r.count_bright, e.nb);
  EXPECT_EQ(r.sum_dark, e.sd);
  EXPECT_EQ(r.sum_bright, e.sb);
  EXPECT_EQ(r.mean_dark, e.nd ? static_cast<double>(e.sd) / static_cast<double>(e.nd) : 0.0);
  EXPECT_EQ(r.mean_bright, e.nb ? static_cast<double>(e.sb) / static_cast<double>(e.nb) : 0.0);
}

rvk_otsu_result call_histogram(const uint32_t* hist) {
  rvk_otsu_result r;
  std::memset(&r, 0xAB, sizeof r);
  r.struct_size = sizeof r;
  EXPECT_EQ(rvk_otsu_histogram(hist, &r), RVK_OK);
  return r;
}

void expect_abi_matches(const uint32_t* hist) {
  const rvk::OtsuResult in = rvk::otsu_from_histogram(hist);
  const rvk_otsu_result r = call_histogram(hist);
  EXPECT_EQ(r.found, in.found);
  EXPECT_EQ(r.threshold, in.threshold);
  EXPECT_EQ(r.count_dark, in.count_dark);
  EXPECT_EQ(r.count_bright, in.count_bright);
  EXPECT_EQ(r.mean_dark, in.mean_dark);
  EXPECT_EQ(r.mean_bright, in.mean_bright);
}

TEST(OtsuRule, HandComputedCases) {
  uint32_t h[256] = {};
  // Two levels: the split is between them, t = the lower one.
  h[10] = 5;
  h[200] = 7;
  rvk::OtsuResult r = rvk::otsu_from_histogram(h);
  EXPECT_EQ(r.found, 1);
  EXPECT_EQ(r.threshold, 10);
  EXPECT_EQ(r.count_dark, 5u);
  EXPECT_EQ(r.count_bright, 7u);
  EXPECT_EQ(r.mean_dark, 10.0);
  EXPECT_EQ(r.mean_bright, 200.0);
  // Exact tie: {0, 1, 2} once each scores 9/2 at t = 0 (0 + 3^2/2) and at t = 1 (1/2 + 4).
  std::memset(h, 0, sizeof h);
  h[0] = h[1] = h[2] = 1;
  r = rvk::otsu_from_histogram(h);
  EXPECT_EQ(r.threshold, 0);
  // {0 x1, 1 x1, 3 x1}: t=0: 16/2 = 8; t=1: 1/2 + 9 = 9.5 -> t = 1.
  std::memset(h, 0, sizeof h);
  h[0] = h[1] = h[3] = 1;
  EXPECT_EQ(rvk::otsu_from_histogram(h).threshold, 1);
  // One level, and nothing at all: no threshold, everything dark.
  std::memset(h, 0, sizeof h);
  h[77] = 1000;
  r = rvk::otsu_from_histogram(h);
  EXPECT_EQ(r.found, 0);
  EXPECT_EQ(r.threshold, -1);
  EXPECT_EQ(r.count_dark, 1000u);
  EXPECT_EQ(r.count_bright, 0u);
  EXPECT_EQ(r.mean_dark, 77.0);
  EXPECT_EQ(r.mean_bright, 0.0);
  std::memset(h, 0, sizeof h);
  r = rvk::otsu_from_histogram(h);
  EXPECT_EQ(r.found, 0);
  EXPECT_EQ(r.count_dark, 0u);
  EXPECT_EQ(r.mean_dark, 0.0);
  // Extremes 0 and 255 only.
  h[0] = 1;
  h[255] = 1;
  EXPECT_EQ(rvk::otsu_from_histogram(h).threshold, 0);
}

TEST(OtsuRule, RandomHistogramsAgainstRestatement) {
  std::mt19937_64 rng(6);
  for (int iter = 0; iter < 3000; ++iter) {
    uint32_t h[256] = {};
    const int kind = iter % 6;
    const uint32_t scale = 1u << (rng() % 25);  // total counts from tiny to ~2^32
    const int used = 1 + static_cast<int>(rng() % 256);
    for (int k = 0; k < used; ++k) {
      const int v = static_cast<int>(rng() % 256);
      const uint32_t c = static_cast<uint32_t>(rng() % (scale + 1));
      if (kind == 0) h[v] += c % 4;                      // tiny counts: many ties
      else if (kind == 1) h[(v / 64) * 64] += c % 1000;  // a few levels with gaps (plateaus)
      else h[v] = c;
    }
    if (kind == 2) {  // bimodal-ish: two bumps
      for (int v = 0; v < 256; ++v)
        h[v] = static_cast<uint32_t>(1000.0 * (std::exp(-(v - 60) * (v - 60) / 200.0) +
                                               std::exp(-(v - 190) * (v - 190) / 300.0)));
      h[rng() % 256] += static_cast<uint32_t>(rng() % 100);
    }
    uint64_t total = 0;
    for (uint32_t c : h) total += c;
    if (total > UINT32_MAX) continue;
    expect_matches(h, rvk::otsu_from_histogram(h), "random histogram");
    expect_abi_matches(h);
  }
}

TEST(OtsuRule, LargestCountsAgainstRestatement) {
  // Totals at the UINT32_MAX limit: the 192-bit comparison must not overflow.
  std::mt19937_64 rng(7);
  for (int iter = 0; iter < 200; ++iter) {
    uint32_t h[256] = {};
    const int a = static_cast<int>(rng() % 256), b = static_cast<int>(rng() % 256);
    const int c = static_cast<int>(rng() % 256);
    const uint32_t na = static_cast<uint32_t>(rng() % (UINT32_MAX / 2));
    const uint32_t nb = static_cast<uint32_t>(rng() % (UINT32_MAX / 2));
    h[a] += na;
    h[b] += nb;
    h[c] += UINT32_MAX - na - nb;
    expect_matches(h, rvk::otsu_from_histogram(h), "huge");
    expect_abi_matches(h);
  }
  uint32_t h[256] = {};
  h[0] = UINT32_MAX - 1;
  h[255] = 1;
  expect_matches(h, rvk::otsu_from_histogram(h), "extreme");
}

TEST(OtsuRule, SampleListsAgainstRestatement) {
  std::mt19937 rng(8);
  for (int n = 0; n <= 200; ++n) {
    for (int rep = 0; rep < (n <= 64 ? 300 : 20); ++rep) {
      std::vector<uint8_t> s(static_cast<size_t>(n));
      const int mode = rep % 4;
      for (auto& v : s) {
        if (mode == 0) v = static_cast<uint8_t>(rng());
        else if (mode == 1) v = static_cast<uint8_t>(rng() % 3 * 100);  // 3 levels
        else if (mode == 2) v = static_cast<uint8_t>(40 + rng() % 4);   // narrow, many ties
        else v = static_cast<uint8_t>(rng() % 2 ? 250 + rng() % 6 : rng() % 6);
      }
      uint32_t h[256] = {};
      for (uint8_t v : s) ++h[v];
      expect_matches(h, rvk::otsu_from_samples(s.data(), n), "samples");
      rvk_otsu_result r;
      r.struct_size = sizeof r;
      ASSERT_EQ(rvk_otsu_samples(n ? s.data() : nullptr, n, &r), RVK_OK);
      const rvk::OtsuResult e = rvk::otsu_from_histogram(h);
      EXPECT_EQ(r.threshold, e.threshold);
      EXPECT_EQ(r.count_dark, e.count_dark);
      EXPECT_EQ(r.mean_dark, e.mean_dark);
      EXPECT_EQ(r.mean_bright, e.mean_bright);
    }
  }
}

TEST(OtsuRule, StructSizeWritesOnlyWholeFields) {
  uint32_t h[256] = {};
  h[3] = 2;
  h[9] = 1;
  const rvk_otsu_result full = call_histogram(h);
  for (uint32_t size = 4; size <= sizeof(rvk_otsu_result); size += 4) {
    rvk_otsu_result r;
    std::memset(&r, 0xCD, sizeof r);
    r.struct_size = size;
    ASSERT_EQ(rvk_otsu_histogram(h, &r), RVK_OK) << size;
    EXPECT_EQ(r.struct_size, size);
    const unsigned char* got = reinterpret_cast<const unsigned char*>(&r);
    const unsigned char* want = reinterpret_cast<const unsigned char*>(&full);
    struct F {
      size_t off, len;
    };
    const F fields[] = {
        {offsetof(rvk_otsu_result, found), 4},      {offsetof(rvk_otsu_result, threshold), 4},
        {offsetof(rvk_otsu_result, count_dark), 4}, {offsetof(rvk_otsu_result, count_bright), 4},
        {offsetof(rvk_otsu_result, mean_dark), 8},  {offsetof(rvk_otsu_result, mean_bright), 8}};
    for (const F& f : fields) {
      for (size_t i = f.off; i < f.off + f.len; ++i) {
        if (f.off + f.len <= size) EXPECT_EQ(got[i], want[i]) << size << " byte " << i;
        else EXPECT_EQ(got[i], 0xCD) << size << " byte " << i;
      }
    }
  }
  EXPECT_EQ(full.threshold, 3);
  EXPECT_EQ(full.count_dark, 2u);
  EXPECT_EQ(full.mean_bright, 9.0);
}

TEST(OtsuRule, Errors) {
  uint32_t h[256] = {};
  h[1] = 1;
  h[2] = 1;
  const uint8_t s[4] = {1, 2, 3, 4};
  rvk_otsu_result r;
  std::memset(&r, 0xEE, sizeof r);
  const rvk_otsu_result untouched = r;
  auto same = [&] { return std::memcmp(&r, &untouched, sizeof r) == 0; };
  EXPECT_EQ(rvk_otsu_histogram(nullptr, &r), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_otsu_histogram(h, nullptr), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_otsu_samples(s, 4, nullptr), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_otsu_samples(nullptr, 4, &r), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_otsu_samples(s, -1, &r), RVK_ERR_BAD_SIZE);
  for (uint32_t bad : {0u, 2u, 6u, 44u, static_cast<uint32_t>(sizeof r) + 4, 0xFFFFFFFFu}) {
    r.struct_size = bad;
    EXPECT_EQ(rvk_otsu_histogram(h, &r), RVK_ERR_BAD_STRUCT_SIZE) << bad;
    EXPECT_EQ(rvk_otsu_samples(s, 4, &r), RVK_ERR_BAD_STRUCT_SIZE) << bad;
    r.struct_size = untouched.struct_size;
  }
  EXPECT_TRUE(same());
  uint32_t big[256] = {};
  big[0] = UINT32_MAX;
  big[1] = 1;
  r.struct_size = sizeof r;
  EXPECT_EQ(rvk_otsu_histogram(big, &r), RVK_ERR_SIZE_OVERFLOW);
  // Overlap of the result with the input.
  alignas(8) uint8_t buf[2048] = {};
  rvk_otsu_result* inside = reinterpret_cast<rvk_otsu_result*>(buf + 512);
  inside->struct_size = sizeof(rvk_otsu_result);
  EXPECT_EQ(rvk_otsu_histogram(reinterpret_cast<const uint32_t*>(buf), inside), RVK_ERR_OVERLAP);
  EXPECT_EQ(rvk_otsu_samples(buf + 500, 100, inside), RVK_ERR_OVERLAP);
  EXPECT_EQ(rvk_otsu_samples(buf, 400, inside), RVK_OK);  // adjacent, not overlapping
  // count 0 is valid, with or without a pointer.
  r.struct_size = sizeof r;
  ASSERT_EQ(rvk_otsu_samples(nullptr, 0, &r), RVK_OK);
  EXPECT_EQ(r.found, 0);
  EXPECT_EQ(r.threshold, -1);
  EXPECT_EQ(r.count_dark, 0u);
}

}  // namespace
