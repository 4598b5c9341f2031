// Fuzzes rvk_histogram, rvk_otsu_plane, rvk_otsu_histogram, rvk_otsu_samples and the
// *_with_scratch variants: plane sizes, strides, rectangles (valid and not), result
// struct_size, sample counts, scratch sizes. The histogram must count exactly the rectangle's
// pixels, Otsu over the plane equals Otsu over its histogram, and the scratch variants give
// the same status and bytes as the plain functions whenever their scratch is large enough.
#include <rvk/rvk.h>

#include <cstring>

#include "fuzz/fuzz_input.h"

namespace {

// The scratch variants give exactly the plain functions' status and bytes when their scratch
// is large enough (an exact-size heap buffer, so ASan sees any byte beyond it; allocated once,
// a fresh 256 KiB per input would slow the fuzzer down), and refuse `short_by` bytes too few.
void check_scratch_variants(const uint8_t* src, int64_t ss, int32_t w, int32_t h,
                            const rvk_rect* rp, int32_t st, const uint32_t hist[256],
                            rvk_otsu_result a, int64_t short_by) {
  const int64_t need = rvk_histogram_scratch_bytes(), have = need - short_by;
  static rvk_fuzz::Buffer scratch(static_cast<size_t>(need));
  uint32_t hist2[256];
  const int32_t st2 = rvk_histogram_with_scratch(src, ss, w, h, rp, hist2, scratch.ptr(), have);
  if (short_by > 0) {
    if (st == RVK_OK && st2 != RVK_ERR_BUFFER_TOO_SMALL) __builtin_trap();
    return;
  }
  if (st2 != st || (st == RVK_OK && std::memcmp(hist, hist2, sizeof hist2) != 0)) __builtin_trap();
  rvk_otsu_result d;
  std::memset(&d, 0, sizeof d);
  d.struct_size = a.struct_size;
  const int32_t s3 = rvk_otsu_plane_with_scratch(src, ss, w, h, rp, &d, scratch.ptr(), have);
  const int32_t s4 = rvk_otsu_plane(src, ss, w, h, rp, &a);
  if (s3 != s4 || (s3 == RVK_OK && std::memcmp(&a, &d, a.struct_size) != 0)) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  rvk_fuzz::Input in(data, size);
  const int32_t w = in.size(), h = in.size();
  const int64_t ss = in.stride(w);
  const uint8_t mode = in.take<uint8_t>();
  rvk_rect r{in.take<int8_t>(), in.take<int8_t>(), in.take<int16_t>() % 320,
             in.take<int16_t>() % 320};
  const rvk_rect* rp = (mode & 1) ? &r : nullptr;
  rvk_otsu_result a, b, c;
  std::memset(&a, 0, sizeof a);
  std::memset(&b, 0, sizeof b);
  std::memset(&c, 0, sizeof c);
  a.struct_size = b.struct_size = (mode & 2) ? in.take<uint8_t>() : sizeof(rvk_otsu_result);
  c.struct_size = a.struct_size;
  const int32_t count = (mode & 4) ? in.take<int16_t>() : in.take<uint8_t>() % 64;
  rvk_fuzz::Plane src(w, h, ss, 1);
  const size_t src_bytes = src.bytes;
  rvk_fuzz::Buffer samples(count > 0 ? size_t(count) : 0);
  in.fill(src.ptr(), src_bytes);
  in.fill(samples.ptr(), samples.v.size());
  if (mode & 8) in.pick_isa();
  else rvk_set_isa(RVK_ISA_AUTO);
  uint32_t hist[256];
  const int32_t st = rvk_histogram(src.ptr(), ss, w, h, rp, hist);
  if (st == RVK_OK) {
    if (!src_bytes) __builtin_trap();
    const int64_t x0 = rp ? r.x : 0, y0 = rp ? r.y : 0, rw = rp ? r.width : w,
                  rh = rp ? r.height : h;
    uint32_t ref[256] = {0};
    for (int64_t y = y0; y < y0 + rh; ++y)
      for (int64_t x = x0; x < x0 + rw; ++x) ++ref[src.buf.v[static_cast<size_t>(y * ss + x)]];
    if (std::memcmp(ref, hist, sizeof ref) != 0) __builtin_trap();
    const int32_t s1 = rvk_otsu_plane(src.ptr(), ss, w, h, rp, &a);
    const int32_t s2 = rvk_otsu_histogram(hist, &b);
    if (s1 != s2 || (s1 == RVK_OK && std::memcmp(&a, &b, a.struct_size) != 0)) __builtin_trap();
  } else if (rvk_otsu_plane(src.ptr(), ss, w, h, rp, &a) == RVK_OK && src.decoy) {
    __builtin_trap();  // accepted a plane that cannot exist
  }
  // Half the inputs only: a large region's pair table (zeroed and summed per call, 256 KiB)
  // under coverage instrumentation costs milliseconds.
  if (mode & 128)
    check_scratch_variants(src.ptr(), ss, w, h, rp, st, hist, a,
                           (mode & 64) ? 1 + in.take<uint8_t>() : 0);
  (void)rvk_otsu_samples((mode & 16) ? nullptr : samples.ptr(), count, &c);
  // An arbitrary histogram (possibly summing beyond UINT32_MAX).
  for (uint32_t& v : hist) v = (mode & 32) ? in.take<uint32_t>() : in.take<uint8_t>();
  (void)rvk_otsu_histogram(hist, &b);
  return 0;
}
