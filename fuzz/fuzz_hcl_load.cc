// Fuzzes rvk_hcl_table_load on arbitrary bytes (seed corpus: valid saved tables, bits 1 ... 4, in
// fuzz/seeds/fuzz_hcl_load/, written by fuzz/make_seeds.cc). The buffer is exactly `size` bytes;
// the outputs are exact-size too, and a table that loads must save back to the same bytes. Each
// input runs twice: as it is, and with its CRC-32 recomputed, so that mutations reach the field
// checks behind the checksum.
#include <rvk/rvk.h>

#include <cstring>

#include "fuzz/fuzz_input.h"

namespace {

uint32_t crc32(const uint8_t* p, size_t n) {
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
  }
  return ~c;
}

void one(const uint8_t* data, size_t size, bool fix_crc) {
  rvk_fuzz::Buffer buf(size);
  if (size) std::memcpy(buf.ptr(), data, size);
  if (fix_crc) {
    const uint32_t c = crc32(buf.ptr(), size - 4);
    for (int i = 0; i < 4; ++i) buf.v[size - 4 + i] = static_cast<uint8_t>(c >> (8 * i));
  }
  rvk_hcl_classes cs;
  int32_t by = 0, bu = 0, bv = 0;
  // Verify only, then ask for the bit widths, then load into an exactly sized table.
  int32_t st = rvk_hcl_table_load(buf.ptr() ? buf.ptr() : data, static_cast<int64_t>(size), nullptr,
                                  nullptr, nullptr, nullptr, nullptr, 0);
  if (st != RVK_OK) return;
  cs.struct_size = sizeof cs;
  if (rvk_hcl_table_load(buf.ptr(), size, &cs, &by, &bu, &bv, nullptr, 0) != RVK_OK)
    __builtin_trap();
  int64_t cells = 0;
  if (rvk_hcl_table_size(by, bu, bv, &cells) != RVK_OK) __builtin_trap();
  rvk_fuzz::Buffer table(static_cast<size_t>(cells));
  if (rvk_hcl_table_load(buf.ptr(), size, nullptr, nullptr, nullptr, nullptr, table.ptr(),
                         cells - 1) != RVK_ERR_BUFFER_TOO_SMALL)
    __builtin_trap();
  if (rvk_hcl_table_load(buf.ptr(), size, &cs, &by, &bu, &bv, table.ptr(), cells) != RVK_OK)
    __builtin_trap();
  // Round trip: saving what was loaded reproduces the input byte for byte.
  rvk_fuzz::Buffer out(size);
  int64_t written = 0;
  st = rvk_hcl_table_save(&cs, by, bu, bv, table.ptr(), cells, out.ptr(),
                          static_cast<int64_t>(size), &written);
  if (st != RVK_OK || written != static_cast<int64_t>(size) || out.v != buf.v) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  one(data, size, false);
  if (size >= 8) one(data, size, true);
  return 0;
}
