// Exact Otsu (SPEC §4) over a histogram or a short sample list.
//
// Score of a split: S_d^2 / n_d + S_b^2 / n_b = A / D with A = S_d^2 n_b + S_b^2 n_d and
// D = n_d n_b. With N = n_d + n_b <= 2^32 - 1 and S <= 255 N: D <= N^2 / 4 < 2^62 and
// A <= 255^2 n_d n_b (n_d + n_b) < 2^16 * 2^62 * 2^32 = 2^110, so A fits unsigned __int128 and
// D uint64_t; A1 / D1 > A2 / D2 is decided as A1 * D2 > A2 * D1 in 192-bit arithmetic.
//
// Only t that is a present value (count > 0) can win: an empty bin t repeats the split of t - 1
// (or of no split at all), and the tie goes to the lower t. The largest present value leaves
// the bright class empty, so it is not a candidate either.
#include "kernels/common/otsu.h"

namespace rvk {
namespace {

using u128 = unsigned __int128;

// x * y as a 192-bit number (hi, mid, lo limbs), x < 2^128, y < 2^64.
struct U192 {
  uint64_t hi, mid, lo;
};

U192 mul_128_64(u128 x, uint64_t y) {
  const u128 lo = static_cast<u128>(static_cast<uint64_t>(x)) * y;
  const u128 hi = static_cast<u128>(static_cast<uint64_t>(x >> 64)) * y;
  const u128 mid = (lo >> 64) + static_cast<uint64_t>(hi);  // < 2^65: no overflow
  return {static_cast<uint64_t>(hi >> 64) + static_cast<uint64_t>(mid >> 64),
          static_cast<uint64_t>(mid), static_cast<uint64_t>(lo)};
}

bool greater(const U192& a, const U192& b) {
  if (a.hi != b.hi) return a.hi > b.hi;
  if (a.mid != b.mid) return a.mid > b.mid;
  return a.lo > b.lo;
}

// a1 / d1 > a2 / d2 exactly. When both numerators fit 64 bits (sample lists, regions up to
// about 100 000 pixels) the products fit 128 bits and one multiply each suffices.
inline bool score_greater(u128 a1, uint64_t d1, u128 a2, uint64_t d2) {
  if (((a1 | a2) >> 64) == 0)
    return static_cast<u128>(static_cast<uint64_t>(a1)) * d2 >
           static_cast<u128>(static_cast<uint64_t>(a2)) * d1;
  return greater(mul_128_64(a1, d2), mul_128_64(a2, d1));
}

// Incremental search over the present values in increasing order. `Runs` yields (value,
// count > 0) pairs through run(i) for i in [0, m).
struct Search {
  uint64_t n_total = 0, s_total = 0;
  bool have = false;
  int32_t best_t = -1;
  u128 best_a = 0;
  uint64_t best_d = 1, best_nd = 0, best_sd = 0;
  uint64_t nd = 0, sd = 0;

  // Adds value v with count c > 0 to the dark class and scores the split t = v.
  void step(int32_t v, uint64_t c) {
    nd += c;
    sd += static_cast<uint64_t>(v) * c;
    const uint64_t nb = n_total - nd, sb = s_total - sd;
    if (nb == 0) return;  // v is the largest value: not a split
    const u128 a = static_cast<u128>(sd) * sd * nb + static_cast<u128>(sb) * sb * nd;
    const uint64_t d = nd * nb;
    // Strictly greater only: ties keep the lower t.
    if (!have || score_greater(a, d, best_a, best_d)) {
      have = true;
      best_t = v;
      best_a = a;
      best_d = d;
      best_nd = nd;
      best_sd = sd;
    }
  }

  OtsuResult result() const {
    OtsuResult r;
    r.found = have ? 1 : 0;
    r.threshold = have ? best_t : -1;
    const uint64_t nd_out = have ? best_nd : n_total, sd_out = have ? best_sd : s_total;
    r.count_dark = static_cast<uint32_t>(nd_out);
    r.count_bright = static_cast<uint32_t>(n_total - nd_out);
    r.sum_dark = sd_out;
    r.sum_bright = s_total - sd_out;
    r.mean_dark = nd_out ? static_cast<double>(r.sum_dark) / static_cast<double>(nd_out) : 0.0;
    r.mean_bright = n_total - nd_out
                        ? static_cast<double>(r.sum_bright) / static_cast<double>(n_total - nd_out)
                        : 0.0;
    return r;
  }
};

}  // namespace

OtsuResult otsu_from_histogram(const uint32_t hist[256]) {
  Search s;
  for (int v = 0; v < 256; ++v) {
    s.n_total += hist[v];
    s.s_total += static_cast<uint64_t>(v) * hist[v];
  }
  for (int v = 0; v < 256; ++v)
    if (hist[v]) s.step(v, hist[v]);
  return s.result();
}

OtsuResult otsu_from_samples(const uint8_t* samples, int32_t n) {
  if (n <= 0) return Search().result();
  if (n > 64) {
    uint32_t hist[256] = {};
    for (int32_t i = 0; i < n; ++i) ++hist[samples[i]];
    return otsu_from_histogram(hist);
  }
  // Insertion sort of a stack copy, then one step per run of equal values.
  uint8_t v[64];
  for (int32_t i = 0; i < n; ++i) {
    const uint8_t x = samples[i];
    int32_t j = i;
    for (; j > 0 && v[j - 1] > x; --j) v[j] = v[j - 1];
    v[j] = x;
  }
  Search s;
  s.n_total = static_cast<uint64_t>(n);
  for (int32_t i = 0; i < n; ++i) s.s_total += v[i];
  for (int32_t i = 0; i < n;) {
    int32_t j = i + 1;
    while (j < n && v[j] == v[i]) ++j;
    s.step(v[i], static_cast<uint64_t>(j - i));
    i = j;
  }
  return s.result();
}

}  // namespace rvk
