// Fuzzes rvk_hcl_table_build (small bit widths, class sets valid and not, struct_size, threads),
// then rvk_hcl_apply and rvk_hcl_planes on a decoded frame with that table (sizes, strides,
// formats, table size and bit widths, valid and not).
#include <rvk/rvk.h>

#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  rvk_fuzz::Input in(data, size);
  const uint8_t mode = in.take<uint8_t>();
  // Bit widths mostly 1 ... 3 (tables of at most 512 bytes), sometimes anything.
  int32_t b[3];
  for (int32_t& v : b) v = (mode & 1) ? in.take<int8_t>() : 1 + in.take<uint8_t>() % 3;
  rvk_hcl_classes cs;
  cs.struct_size = sizeof cs;
  rvk_hcl_classes_default(&cs);
  cs.count = (mode & 2) ? in.take<int8_t>() : in.take<uint8_t>() % 16;
  for (rvk_hcl_class& c : cs.classes) {
    int32_t* f = &c.id;
    for (int i = 0; i < 7; ++i) f[i] = (mode & 4) ? in.take<int16_t>() : in.take<uint8_t>();
    if (!(mode & 4)) c.id = 1 + c.id % 15;
  }
  if (mode & 8) cs.struct_size = in.take<uint16_t>();
  const int32_t threads = (mode & 16) ? in.take<int8_t>() : in.take<uint8_t>() % 4;
  int64_t cells = 0;
  const bool bits_ok = rvk_hcl_table_size(b[0], b[1], b[2], &cells) == RVK_OK && cells <= (1 << 12);
  const int64_t table_bytes = bits_ok ? cells - ((mode & 32) ? in.take<uint8_t>() % 2 : 0) : 0;
  // Invalid bit widths get a 1-byte table so that the bit-width check itself is reached.
  rvk_fuzz::Buffer table(static_cast<size_t>(table_bytes > 0 ? table_bytes : 1));
  in.fill(table.ptr(), table.v.size());
  in.pick_isa();
  int32_t st = rvk_hcl_table_build((mode & 64) ? nullptr : &cs, b[0], b[1], b[2], threads,
                                   table.ptr(), table_bytes);
  if (st == RVK_OK && (!bits_ok || table_bytes < cells)) __builtin_trap();
  for (uint8_t v : table.v)
    if (st == RVK_OK && v > 15) __builtin_trap();  // a class id is at most 15

  // Apply and planes on a frame of decoded size.
  const int32_t w = in.size(), h = in.size();
  const int32_t format = in.take<uint8_t>() % 4;
  const int64_t ss = in.stride(int64_t(w) * 2);
  int64_t os[4];
  for (int64_t& s : os) s = in.stride(w);
  const uint8_t outs = in.take<uint8_t>();
  rvk_fuzz::Plane src(w, h, ss, 2);
  in.fill(src.ptr(), src.bytes);
  rvk_fuzz::Plane dst[4] = {
      rvk_fuzz::Plane(w, h, os[0], 1), rvk_fuzz::Plane(w, h, os[1], 1, outs & 1),
      rvk_fuzz::Plane(w, h, os[2], 1, outs & 2), rvk_fuzz::Plane(w, h, os[3], 1, outs & 4)};
  if (outs & 8) in.pick_isa();
  else rvk_set_isa(RVK_ISA_AUTO);
  const int32_t fmt = format == 0 ? 7 : format;
  st = rvk_hcl_apply(src.ptr(), ss, w, h, fmt, table.ptr(), table_bytes, b[0], b[1], b[2],
                     dst[0].ptr(), os[0]);
  if (st == RVK_OK && (!src.real() || !dst[0].real() || !bits_ok)) __builtin_trap();
  st = rvk_hcl_planes(src.ptr(), ss, w, h, fmt, dst[1].ptr(), os[1], dst[2].ptr(), os[2],
                      dst[3].ptr(), os[3]);
  if (st == RVK_OK && (!src.real() || dst[1].decoy || dst[2].decoy || dst[3].decoy))
    __builtin_trap();
  return 0;
}
