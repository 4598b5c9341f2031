// Fuzzes rvk_ball_table_load on arbitrary bytes (seeds: an empty and a small generated table in
// fuzz/seeds/fuzz_ball_table_load/, written by fuzz/make_seeds.cc), then the look-ups on the
// loaded table: contains, contains_batch (patterns valid and not), count, bits, and the round
// trip through rvk_ball_table_save. A failed load must leave the table unchanged. An input of the
// table's size runs twice: as it is, and with its FNV-1a checksum recomputed, so that mutations
// reach the field checks behind the checksum.
#include <rvk/rvk.h>

#include <cstring>
#include <vector>

#include "fuzz/fuzz_input.h"

namespace {
void one(const uint8_t* data, size_t size, bool fix_sum) {
  rvk_ball_table* t = rvk_fuzz::shared_table();
  rvk_ball_table_clear(t);
  rvk_ball_table_insert(t, 12345);  // a marker: an error must leave it in place
  rvk_fuzz::Buffer buf(size);
  if (size) std::memcpy(buf.ptr(), data, size);
  if (fix_sum) {
    uint64_t h = 0xcbf29ce484222325ull;
    for (size_t i = 0; i + 8 < size; ++i) h = (h ^ buf.v[i]) * 0x100000001b3ull;
    for (int i = 0; i < 8; ++i) buf.v[size - 8 + i] = static_cast<uint8_t>(h >> (8 * i));
  }
  data = buf.ptr() ? buf.ptr() : data;
  const int32_t st = rvk_ball_table_load(t, data, static_cast<int64_t>(size));
  uint32_t count = 0;
  int32_t found = 0;
  if (rvk_ball_table_count(t, &count) != RVK_OK) __builtin_trap();
  if (st != RVK_OK) {
    if (count != 1 || rvk_ball_table_contains(t, 12345, &found) != RVK_OK || !found)
      __builtin_trap();
    return;
  }
  if (size != RVK_BALL_TABLE_BYTES) __builtin_trap();
  // Round trip.
  rvk_fuzz::Buffer out(RVK_BALL_TABLE_BYTES);
  int64_t written = 0;
  if (rvk_ball_table_save(t, out.ptr(), RVK_BALL_TABLE_BYTES, &written) != RVK_OK || out.v != buf.v)
    __builtin_trap();
  // Look-ups: patterns taken from the tail of the input (the bit set), some out of range.
  const size_t n = 64;
  std::vector<uint32_t> pats(n);
  for (size_t i = 0; i < n; ++i) {
    uint32_t v;
    std::memcpy(&v, data + 648 + 4 * i, 4);
    pats[i] = (v & 0x80000000u) ? v : (v & 0xFFFFFu);
  }
  rvk_fuzz::Buffer res(n);
  const int32_t sb =
      rvk_ball_table_contains_batch(t, pats.data(), static_cast<int32_t>(n), res.ptr());
  bool any_bad = false;
  uint32_t popcount = 0;
  for (size_t i = 0; i < n; ++i) {
    const int32_t s1 = rvk_ball_table_contains(t, pats[i], &found);
    any_bad |= s1 != RVK_OK;
    if (s1 == RVK_OK) {
      const bool bit = (buf.v[648 + (pats[i] >> 3)] >> (pats[i] & 7)) & 1;
      if (found != int32_t(bit) || (sb == RVK_OK && res.v[i] != bit)) __builtin_trap();
    }
  }
  if ((sb == RVK_OK) == any_bad) __builtin_trap();
  rvk_fuzz::Buffer bits(RVK_BALL_PATTERN_COUNT / 8);
  if (rvk_ball_table_bits(t, bits.ptr(), static_cast<int64_t>(bits.v.size())) != RVK_OK ||
      std::memcmp(bits.ptr(), buf.ptr() + 648, bits.v.size()) != 0)
    __builtin_trap();
  for (uint8_t byte : bits.v) popcount += __builtin_popcount(byte);
  if (popcount != count) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  one(data, size, false);
  if (size == RVK_BALL_TABLE_BYTES) one(data, size, true);
  return 0;
}
