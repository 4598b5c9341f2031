// rvk_histogram and the Otsu entry points (SPEC §4): validate, pick the histogram path once,
// loop the row kernel over the region, then the exact Otsu rule of kernels/common/otsu.cc.
#include <cstring>

#include "kernels/api/error_detail.h"
#include "kernels/api/validate.h"
#include "kernels/common/histogram.h"
#include "kernels/common/otsu.h"

namespace rvk {

const IsaTable<HistogramRowFn>& histogram_table() {
  static const IsaTable<HistogramRowFn> table = RVK_ISA_TABLE_NO_AVX512(histogram_row);
  return table;
}

uint32_t histogram_isa_paths() { return histogram_table().paths(); }

void histogram_region(HistogramRowFn row, const uint8_t* src, int64_t stride, int32_t width,
                      int32_t height, uint32_t hist[256]) {
  HistogramBanks banks;
  std::memset(&banks, 0, sizeof banks);
  if (width > 0)
    for (int32_t y = 0; y < height; ++y) row(src + y * stride, width, &banks);
  for (int v = 0; v < 256; ++v) {
    uint32_t s = 0;
    for (int k = 0; k < kHistogramBanks; ++k) s += banks.bin[k][v];
    hist[v] = s;
  }
}

namespace {

bool ranges_overlap(const void* a, size_t na, const void* b, size_t nb) {
  const uintptr_t a0 = reinterpret_cast<uintptr_t>(a), b0 = reinterpret_cast<uintptr_t>(b);
  return na && nb && a0 < b0 + nb && b0 < a0 + na;
}

// The region of a plane that rvk_histogram / rvk_otsu_plane count, after validation.
struct Region {
  const uint8_t* data;
  int64_t stride;
  int32_t width, height;
};

// Checks plane and rect (pointers already checked) in the documented order and returns the
// region to count.
int32_t check_region(const uint8_t* src, int64_t stride, int32_t width, int32_t height,
                     const rvk_rect* rect, Region* out) {
  int32_t st = check_size_named(width, height);
  if (st != RVK_OK) return st;
  if ((st = check_plane_named(PlaneRef{src, stride, width, height, 1}, "src")) != RVK_OK) return st;
  Region r{src, stride, width, height};
  if (rect) {
    const int64_t x = rect->x, y = rect->y, w = rect->width, h = rect->height;
    if (x < 0 || y < 0 || w < 0 || h < 0 || x + w > width || y + h > height)
      return fail(
          RVK_ERR_BAD_PARAM,
          "rect = {x %lld, y %lld, width %lld, height %lld}, allowed: inside the %dx%d plane, "
          "x, y, width, height >= 0 (not clipped)",
          static_cast<long long>(x), static_cast<long long>(y), static_cast<long long>(w),
          static_cast<long long>(h), width, height);
    r.data = src + y * stride + x;
    r.width = rect->width;
    r.height = rect->height;
  }
  if (static_cast<uint64_t>(r.width) * static_cast<uint64_t>(r.height) > UINT32_MAX)
    return fail(
        RVK_ERR_SIZE_OVERFLOW, "%dx%d = %llu pixels, allowed <= 2^32 - 1 (the counts are uint32)",
        r.width, r.height,
        static_cast<unsigned long long>(r.width) * static_cast<unsigned long long>(r.height));
  *out = r;
  return RVK_OK;
}

// struct_size of a caller's result struct: a multiple of 4 in [4, sizeof(rvk_otsu_result)].
int32_t result_size(const rvk_otsu_result* out, uint32_t* size) {
  std::memcpy(size, out, sizeof *size);
  if (*size < 4 || *size > sizeof(rvk_otsu_result) || *size % 4 != 0)
    return fail(RVK_ERR_BAD_STRUCT_SIZE,
                "result->struct_size = %u, allowed a multiple of 4 in 4 ... %u", *size,
                static_cast<unsigned>(sizeof(rvk_otsu_result)));
  return RVK_OK;
}

// Writes the fields of `r` that lie wholly inside the caller's struct_size.
void write_result(const OtsuResult& r, rvk_otsu_result* out, uint32_t size) {
  rvk_otsu_result full;
  std::memset(&full, 0, sizeof full);
  full.found = r.found;
  full.threshold = r.threshold;
  full.count_dark = r.count_dark;
  full.count_bright = r.count_bright;
  full.mean_dark = r.mean_dark;
  full.mean_bright = r.mean_bright;
  static const size_t field_end[] = {
      offsetof(rvk_otsu_result, found) + sizeof full.found,
      offsetof(rvk_otsu_result, threshold) + sizeof full.threshold,
      offsetof(rvk_otsu_result, count_dark) + sizeof full.count_dark,
      offsetof(rvk_otsu_result, count_bright) + sizeof full.count_bright,
      offsetof(rvk_otsu_result, mean_dark) + sizeof full.mean_dark,
      offsetof(rvk_otsu_result, mean_bright) + sizeof full.mean_bright};
  size_t end = sizeof(uint32_t);
  for (size_t e : field_end)
    if (e <= size) end = e;
  const size_t begin = sizeof(uint32_t);  // struct_size itself is never written
  if (end > begin)
    std::memcpy(reinterpret_cast<uint8_t*>(out) + begin,
                reinterpret_cast<const uint8_t*>(&full) + begin, end - begin);
}

// The last checks of the *_with_scratch entry points (pointers, region and out's struct size
// already checked): `out` (out_bytes) clear of the plane, then the scratch big enough and its
// used bytes clear of the plane and of out.
int32_t check_out_and_scratch(const PlaneRef& plane, const void* out, uint32_t out_bytes,
                              const void* scratch, int64_t scratch_bytes) {
  if (planes_overlap(plane, PlaneRef{out, out_bytes, static_cast<int32_t>(out_bytes), 1, 1}))
    return fail(RVK_ERR_OVERLAP, "the output (hist or result) overlaps src");
  if (scratch_bytes < kPairScratchBytes)
    return fail(RVK_ERR_BUFFER_TOO_SMALL,
                "scratch_bytes = %lld, allowed >= rvk_histogram_scratch_bytes() = %lld",
                static_cast<long long>(scratch_bytes), static_cast<long long>(kPairScratchBytes));
  const PlaneRef s{scratch, kPairScratchBytes, static_cast<int32_t>(kPairScratchBytes), 1, 1};
  if (planes_overlap(plane, s) || ranges_overlap(scratch, kPairScratchBytes, out, out_bytes))
    return fail(RVK_ERR_OVERLAP, "scratch overlaps %s",
                planes_overlap(plane, s) ? "src" : "the output");
  return RVK_OK;
}

// The histogram of a checked region with scratch: the pair table, or the banks when the region
// is too small for the table to pay.
void histogram_with_scratch(const Region& r, void* scratch, uint32_t hist[256]) {
  if (static_cast<int64_t>(r.width) * r.height < kPairMinPixels)
    histogram_region(histogram_table().select(), r.data, r.stride, r.width, r.height, hist);
  else histogram_region_pairs(r.data, r.stride, r.width, r.height, scratch, hist);
}

}  // namespace
}  // namespace rvk

extern "C" {

RVK_API int32_t rvk_histogram(const uint8_t* src, int64_t src_stride, int32_t width, int32_t height,
                              const rvk_rect* rect, uint32_t hist[256]) {
  using namespace rvk;
  detail_begin("rvk_histogram");
  if (!src || !hist) return fail(RVK_ERR_NULL_POINTER, "%s is NULL", src ? "hist" : "src");
  Region r;
  const int32_t st = check_region(src, src_stride, width, height, rect, &r);
  if (st != RVK_OK) return st;
  if (planes_overlap(PlaneRef{src, src_stride, width, height, 1}, PlaneRef{hist, 1024, 1024, 1, 1}))
    return fail(RVK_ERR_OVERLAP, "hist overlaps src");
  histogram_region(histogram_table().select(), r.data, r.stride, r.width, r.height, hist);
  return RVK_OK;
}

RVK_API int32_t rvk_otsu_histogram(const uint32_t hist[256], rvk_otsu_result* result) {
  using namespace rvk;
  detail_begin("rvk_otsu_histogram");
  ScopedDefaultFloatEnv fenv;  // the means: correctly rounded in the default mode
  if (!hist || !result) return fail(RVK_ERR_NULL_POINTER, "%s is NULL", hist ? "result" : "hist");
  uint64_t total = 0;
  for (int v = 0; v < 256; ++v) total += hist[v];
  if (total > UINT32_MAX)
    return fail(RVK_ERR_SIZE_OVERFLOW, "the counts sum to %llu, allowed <= 2^32 - 1",
                static_cast<unsigned long long>(total));
  uint32_t size;
  int32_t st = result_size(result, &size);
  if (st != RVK_OK) return st;
  if (ranges_overlap(hist, 1024, result, size))
    return fail(RVK_ERR_OVERLAP, "result overlaps hist");
  write_result(otsu_from_histogram(hist), result, size);
  return RVK_OK;
}

RVK_API int32_t rvk_otsu_plane(const uint8_t* src, int64_t src_stride, int32_t width,
                               int32_t height, const rvk_rect* rect, rvk_otsu_result* result) {
  using namespace rvk;
  detail_begin("rvk_otsu_plane");
  ScopedDefaultFloatEnv fenv;
  if (!src || !result) return fail(RVK_ERR_NULL_POINTER, "%s is NULL", src ? "result" : "src");
  Region r;
  int32_t st = check_region(src, src_stride, width, height, rect, &r);
  if (st != RVK_OK) return st;
  uint32_t size;
  if ((st = result_size(result, &size)) != RVK_OK) return st;
  if (planes_overlap(PlaneRef{src, src_stride, width, height, 1},
                     PlaneRef{result, size, static_cast<int32_t>(size), 1, 1}))
    return fail(RVK_ERR_OVERLAP, "result overlaps src");
  uint32_t hist[256];
  histogram_region(histogram_table().select(), r.data, r.stride, r.width, r.height, hist);
  write_result(otsu_from_histogram(hist), result, size);
  return RVK_OK;
}

RVK_API int64_t rvk_histogram_scratch_bytes(void) { return rvk::kPairScratchBytes; }

RVK_API int32_t rvk_histogram_with_scratch(const uint8_t* src, int64_t src_stride, int32_t width,
                                           int32_t height, const rvk_rect* rect, uint32_t hist[256],
                                           void* scratch, int64_t scratch_bytes) {
  using namespace rvk;
  detail_begin("rvk_histogram_with_scratch");
  if (!src || !hist || !scratch)
    return fail(RVK_ERR_NULL_POINTER, "%s is NULL", !src ? "src" : !hist ? "hist" : "scratch");
  Region r;
  int32_t st = check_region(src, src_stride, width, height, rect, &r);
  if (st != RVK_OK) return st;
  st = check_out_and_scratch(PlaneRef{src, src_stride, width, height, 1}, hist, 1024, scratch,
                             scratch_bytes);
  if (st != RVK_OK) return st;
  histogram_with_scratch(r, scratch, hist);
  return RVK_OK;
}

RVK_API int32_t rvk_otsu_plane_with_scratch(const uint8_t* src, int64_t src_stride, int32_t width,
                                            int32_t height, const rvk_rect* rect,
                                            rvk_otsu_result* result, void* scratch,
                                            int64_t scratch_bytes) {
  using namespace rvk;
  detail_begin("rvk_otsu_plane_with_scratch");
  ScopedDefaultFloatEnv fenv;
  if (!src || !result || !scratch)
    return fail(RVK_ERR_NULL_POINTER, "%s is NULL", !src ? "src" : !result ? "result" : "scratch");
  Region r;
  int32_t st = check_region(src, src_stride, width, height, rect, &r);
  if (st != RVK_OK) return st;
  uint32_t size;
  if ((st = result_size(result, &size)) != RVK_OK) return st;
  st = check_out_and_scratch(PlaneRef{src, src_stride, width, height, 1}, result, size, scratch,
                             scratch_bytes);
  if (st != RVK_OK) return st;
  uint32_t hist[256];
  histogram_with_scratch(r, scratch, hist);
  write_result(otsu_from_histogram(hist), result, size);
  return RVK_OK;
}

RVK_API int32_t rvk_otsu_samples(const uint8_t* samples, int32_t count, rvk_otsu_result* result) {
  using namespace rvk;
  detail_begin("rvk_otsu_samples");
  ScopedDefaultFloatEnv fenv;
  if (!result || (!samples && count != 0))
    return fail(RVK_ERR_NULL_POINTER, "%s is NULL",
                !result ? "result" : "samples (with count > 0)");
  if (count < 0) return fail(RVK_ERR_BAD_SIZE, "count = %d, allowed >= 0", count);
  uint32_t size;
  const int32_t st = result_size(result, &size);
  if (st != RVK_OK) return st;
  if (ranges_overlap(samples, static_cast<size_t>(count), result, size))
    return fail(RVK_ERR_OVERLAP, "result overlaps samples");
  write_result(otsu_from_samples(samples, count), result, size);
  return RVK_OK;
}

}  // extern "C"
