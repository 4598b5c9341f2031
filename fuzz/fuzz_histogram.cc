// Fuzzes rvk_histogram, rvk_otsu_plane, rvk_otsu_histogram and rvk_otsu_samples: plane sizes,
// strides, rectangles (valid and not), result struct_size, sample counts. The histogram must
// count exactly the rectangle's pixels, and Otsu over the plane equals Otsu over its histogram.
#include <rvk/rvk.h>

#include <cstring>

#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  rvk_fuzz::Input in(data, size);
  const int32_t w = in.size(), h = in.size();
  const int64_t ss = in.stride(w);
  const uint8_t mode = in.take<uint8_t>();
  rvk_rect r{in.take<int8_t>(), in.take<int8_t>(), in.take<int16_t>() % 320, in.take<int16_t>() % 320};
  const rvk_rect* rp = (mode & 1) ? &r : nullptr;
  rvk_otsu_result a, b, c;
  std::memset(&a, 0, sizeof a);
  std::memset(&b, 0, sizeof b);
  std::memset(&c, 0, sizeof c);
  a.struct_size = b.struct_size = (mode & 2) ? in.take<uint8_t>() : sizeof(rvk_otsu_result);
  c.struct_size = a.struct_size;
  const int32_t count = (mode & 4) ? in.take<int16_t>() : in.take<uint8_t>() % 64;
  const size_t src_bytes = rvk_fuzz::plane_bytes(w, h, ss, 1);
  rvk_fuzz::Buffer src(src_bytes), samples(count > 0 ? size_t(count) : 0);
  in.fill(src.ptr(), src_bytes);
  in.fill(samples.ptr(), samples.v.size());
  rvk_set_isa((mode & 8) ? RVK_ISA_PORTABLE : RVK_ISA_AUTO);
  uint32_t hist[256];
  const int32_t st = rvk_histogram(src.ptr(), ss, w, h, rp, hist);
  if (st == RVK_OK) {
    if (!src_bytes) __builtin_trap();
    const int64_t x0 = rp ? r.x : 0, y0 = rp ? r.y : 0, rw = rp ? r.width : w, rh = rp ? r.height : h;
    uint32_t ref[256] = {0};
    for (int64_t y = y0; y < y0 + rh; ++y)
      for (int64_t x = x0; x < x0 + rw; ++x) ++ref[src.v[static_cast<size_t>(y * ss + x)]];
    if (std::memcmp(ref, hist, sizeof ref) != 0) __builtin_trap();
    const int32_t s1 = rvk_otsu_plane(src.ptr(), ss, w, h, rp, &a);
    const int32_t s2 = rvk_otsu_histogram(hist, &b);
    if (s1 != s2 || (s1 == RVK_OK && std::memcmp(&a, &b, a.struct_size) != 0)) __builtin_trap();
  } else {
    (void)rvk_otsu_plane(src.ptr(), ss, w, h, rp, &a);
  }
  (void)rvk_otsu_samples((mode & 16) ? nullptr : samples.ptr(), count, &c);
  // An arbitrary histogram (possibly summing beyond UINT32_MAX).
  for (uint32_t& v : hist) v = (mode & 32) ? in.take<uint32_t>() : in.take<uint8_t>();
  (void)rvk_otsu_histogram(hist, &b);
  return 0;
}
