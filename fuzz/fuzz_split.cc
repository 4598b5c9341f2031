// Fuzzes rvk_yuv422_split: sizes, strides, format, parameters (valid and not), which outputs.
#include <rvk/rvk.h>

#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  rvk_fuzz::Input in(data, size);
  const int32_t w = in.size(), h = in.size();
  const int32_t format = in.take<uint8_t>() % 4;
  const uint8_t mask = in.take<uint8_t>();
  const int64_t ss = in.stride(int64_t(w) * 2);
  int64_t os[4];
  for (int64_t& s : os) s = in.stride(w);
  rvk_split_params p;
  p.struct_size = sizeof p;
  rvk_split_params_default(&p);
  const uint8_t pmode = in.take<uint8_t>();
  if (pmode & 1) {
    p.max_non_color_saturation = in.take<int16_t>();
    p.black_white_delimiter = in.take<int16_t>();
    p.field_hue_min = in.take<int16_t>();
    p.field_hue_max = in.take<int16_t>();
  }
  if (pmode & 2) p.struct_size = in.take<uint8_t>();
  rvk_fuzz::Plane src(w, h, ss, 2);
  in.fill(src.ptr(), src.bytes);
  rvk_fuzz::Plane out[4] = {
      rvk_fuzz::Plane(w, h, os[0], 1, mask & 1), rvk_fuzz::Plane(w, h, os[1], 1, mask & 2),
      rvk_fuzz::Plane(w, h, os[2], 1, mask & 4), rvk_fuzz::Plane(w, h, os[3], 1, mask & 8)};
  in.pick_isa();
  // A buffer pointer is passed only when it really is as large as the arguments claim, or is a
  // small decoy for a plane that cannot exist (which must be refused); for arguments the
  // harness cannot back with memory it passes NULL.
  const int32_t st = rvk_yuv422_split(src.ptr(), ss, w, h, format == 0 ? 3 : format,
                                      (pmode & 4) ? nullptr : &p, out[0].ptr(), os[0], out[1].ptr(),
                                      os[1], out[2].ptr(), os[2], out[3].ptr(), os[3]);
  if (st == RVK_OK && !src.real()) __builtin_trap();  // accepted a plane without memory
  for (const rvk_fuzz::Plane& o : out)
    if (st == RVK_OK && o.decoy) __builtin_trap();  // accepted a plane that cannot exist
  return 0;
}
