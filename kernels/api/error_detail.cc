// rvk_last_error_detail and the per-thread detail record (see error_detail.h).
#include "kernels/api/error_detail.h"

#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstring>

namespace rvk {
namespace {

constexpr int kDetailBytes = 512;
thread_local const char* t_function = nullptr;
thread_local char t_detail[kDetailBytes];

void vrecord(const char* format, va_list args) {
  int n = std::snprintf(t_detail, kDetailBytes, "%s: ", t_function ? t_function : "rvk");
  if (n < 0 || n >= kDetailBytes) n = 0;
  std::vsnprintf(t_detail + n, static_cast<size_t>(kDetailBytes - n), format, args);
}

}  // namespace

void detail_begin(const char* function) {
  t_function = function;
  t_detail[0] = '\0';
}

int32_t fail(int32_t status, const char* format, ...) {
  va_list args;
  va_start(args, format);
  vrecord(format, args);
  va_end(args);
  return status;
}

int32_t fail_if(int32_t st, const char* format, ...) {
  if (st == RVK_OK) return st;
  va_list args;
  va_start(args, format);
  vrecord(format, args);
  va_end(args);
  return st;
}

int32_t check_planes_named(const PlaneRef* planes, const char* const* names, int n) {
  const int32_t st = check_planes(planes, n);
  if (st == RVK_OK) return st;
  if (st == RVK_ERR_NULL_POINTER) return fail(st, "%s is NULL", names[0]);
  if (st == RVK_ERR_NO_OUTPUT) {
    char list[160] = "";
    for (int i = 1; i < n; ++i) {
      std::strncat(list, names[i], sizeof list - std::strlen(list) - 1);
      if (i + 1 < n) std::strncat(list, ", ", sizeof list - std::strlen(list) - 1);
    }
    return fail(st, "every output (%s) is NULL: give at least one", list);
  }
  for (int i = 0; i < n; ++i)
    if (planes[i].data && check_plane_layout(planes[i]) != RVK_OK)
      return check_plane_named(planes[i], names[i]);
  return fail(st, "bad plane");
}

int32_t check_plane_named(const PlaneRef& p, const char* name) {
  const int32_t st = check_plane_layout(p);
  if (st == RVK_OK) return st;
  const int64_t row = static_cast<int64_t>(p.width) * p.bpp;
  if (st == RVK_ERR_STRIDE_TOO_SMALL)
    return fail(st, "%s_stride = %lld, allowed >= width * %d = %lld (one row of %s)", name,
                static_cast<long long>(p.stride), p.bpp, static_cast<long long>(row), name);
  return fail(st, "%s: %d rows of stride %lld from %p do not fit the address space", name, p.height,
              static_cast<long long>(p.stride), p.data);
}

int32_t check_no_overlap_named(const PlaneRef* planes, const char* const* names, int n) {
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (planes[i].data && planes[j].data && planes_overlap(planes[i], planes[j]))
        return fail(RVK_ERR_OVERLAP, "%s (%p, %lld bytes) and %s (%p, %lld bytes) overlap",
                    names[i], planes[i].data, static_cast<long long>(plane_span(planes[i])),
                    names[j], planes[j].data, static_cast<long long>(plane_span(planes[j])));
  return RVK_OK;
}

int32_t fail_struct_size(int32_t st, const char* arg, uint32_t size, unsigned long max,
                         unsigned long align) {
  return fail(
      st, "%s->struct_size = %u, allowed 4 or a multiple of %lu up to %lu (sizeof in this library)",
      arg, size, align, max);
}

int32_t check_size_named(int32_t width, int32_t height) {
  if (width > 0 && height > 0) return RVK_OK;
  return fail(RVK_ERR_BAD_SIZE, "width = %d, height = %d, allowed: both >= 1", width, height);
}

int32_t check_even_width(int32_t width) {
  if (!(width & 1)) return RVK_OK;
  return fail(RVK_ERR_ODD_WIDTH, "width = %d is odd, allowed: even widths >= 2 (4:2:2 pixel pairs)",
              width);
}

int32_t check_format_named(int32_t format) {
  if (format == RVK_FORMAT_YUYV || format == RVK_FORMAT_UYVY) return RVK_OK;
  return fail(RVK_ERR_BAD_FORMAT,
              "format = %d, allowed RVK_FORMAT_YUYV (%d) or RVK_FORMAT_UYVY (%d)", format,
              RVK_FORMAT_YUYV, RVK_FORMAT_UYVY);
}

int32_t fail_io(const char* what, const char* path, int err) {
  return fail(RVK_ERR_IO, "cannot %s \"%s\": %s", what, path ? path : "(null)", std::strerror(err));
}

}  // namespace rvk

extern "C" {

RVK_API const char* rvk_last_error_detail(void) { return rvk::t_detail; }

}  // extern "C"
