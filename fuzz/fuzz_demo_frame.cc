// Fuzzes rvk_render_demo_frame: sizes (valid, odd, small, huge) and strides (padded, short,
// beyond the address space, backed by a decoy buffer then). An accepted call must have had
// a real plane, write only its rows' 2*width bytes (the padding keeps its fill) and be
// deterministic.
#include <rvk/rvk.h>

#include <cstring>

#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  rvk_fuzz::Input in(data, size);
  const uint8_t mode = in.take<uint8_t>();
  const int32_t w = (mode & 1) ? in.take<int32_t>() : in.take<uint16_t>() % 200;
  const int32_t h = (mode & 2) ? in.take<int32_t>() : in.take<uint16_t>() % 120;
  const int64_t stride = in.stride(int64_t(w) * 2);
  rvk_fuzz::Plane dst(w, h, stride, 2), again(w, h, stride, 2);
  if (dst.bytes) {
    std::memset(dst.ptr(), 0x3C, dst.bytes);
    std::memset(again.ptr(), 0x3C, again.bytes);
  }
  const int32_t st = rvk_render_demo_frame(w, h, (mode & 4) ? nullptr : dst.ptr(), stride);
  if (st != RVK_OK) return 0;
  if (!dst.real()) __builtin_trap();  // accepted a plane without (enough) memory
  for (int64_t y = 0; y + 1 < h; ++y)
    for (int64_t x = 2 * int64_t(w); x < stride; ++x)
      if (dst.buf.v[static_cast<size_t>(y * stride + x)] != 0x3C) __builtin_trap();
  if (rvk_render_demo_frame(w, h, again.ptr(), stride) != RVK_OK || again.buf.v != dst.buf.v)
    __builtin_trap();
  return 0;
}
