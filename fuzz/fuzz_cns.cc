// Fuzzes rvk_cns and rvk_cns_rois: sizes, strides, min_contrast and struct_size (valid and not),
// rectangles (inside, clipped, empty, negative, outside). The rois output must equal the full
// output inside the rectangles and leave every other byte untouched.
#include <rvk/rvk.h>

#include <cstring>

#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  rvk_fuzz::Input in(data, size);
  const int32_t w = in.size(), h = in.size();
  const int64_t ss = in.stride(w), ds = in.stride(int64_t(w) * 2);
  const uint8_t mode = in.take<uint8_t>();
  rvk_cns_params p;
  p.struct_size = sizeof p;
  rvk_cns_params_default(&p);
  if (mode & 1) p.min_contrast = (mode & 2) ? in.take<int32_t>() : in.take<uint8_t>();
  if (mode & 4) p.struct_size = in.take<uint8_t>();
  const int32_t n_rects = (mode & 8) ? in.take<int8_t>() : in.take<uint8_t>() % 5;
  rvk_rect rects[8];
  for (rvk_rect& r : rects) {
    r.x = in.take<int8_t>() * 3;
    r.y = in.take<int8_t>() * 3;
    r.width = (mode & 16) ? in.take<int16_t>() : in.take<uint8_t>();
    r.height = (mode & 16) ? in.take<int16_t>() : in.take<uint8_t>();
  }
  rvk_fuzz::Plane src(w, h, ss, 1), full(w, h, ds, 2), rois(w, h, ds, 2);
  const size_t dst_bytes = full.bytes;
  in.fill(src.ptr(), src.bytes);
  if (dst_bytes) std::memset(rois.ptr(), 0x5A, dst_bytes);
  if (mode & 32) in.pick_isa();
  else rvk_set_isa(RVK_ISA_AUTO);
  const rvk_cns_params* pp = (mode & 64) ? nullptr : &p;
  const int32_t st = rvk_cns(src.ptr(), ss, w, h, pp, full.ptr(), ds);
  if (st == RVK_OK && (!src.real() || !full.real())) __builtin_trap();
  const int32_t n = n_rects > 8 ? 8 : n_rects;
  const int32_t st2 =
      rvk_cns_rois(src.ptr(), ss, w, h, pp, (mode & 128) ? nullptr : rects, n, rois.ptr(), ds);
  if (st2 == RVK_OK && n > 0 && (!src.real() || !rois.real())) __builtin_trap();
  if (st2 != RVK_OK || st != RVK_OK) return 0;
  for (int64_t y = 0; y < h; ++y)
    for (int64_t x = 0; x < w; ++x) {
      bool inside = false;
      for (int32_t i = 0; i < n; ++i)
        inside |= x >= rects[i].x && x < int64_t(rects[i].x) + rects[i].width && y >= rects[i].y &&
                  y < int64_t(rects[i].y) + rects[i].height;
      for (int k = 0; k < 2; ++k) {
        const size_t o = static_cast<size_t>(y * ds + 2 * x + k);
        if (rois.buf.v[o] != (inside ? full.buf.v[o] : 0x5A)) __builtin_trap();
      }
    }
  return 0;
}
