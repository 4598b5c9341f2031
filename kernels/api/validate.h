// Argument checks shared by every entry point of the C ABI: one error vocabulary, one order
// (pointers, sizes, strides, parameters, overlap). Compiled for the baseline only.
#ifndef RVK_KERNELS_API_VALIDATE_H
#define RVK_KERNELS_API_VALIDATE_H

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "kernels/dispatch/dispatch.h"
#include "rvk/rvk.h"

namespace rvk {

// True if `bytes` bytes starting at p can exist: they end at or below user_address_end()
// (dispatch.h: the highest user-space address of the platform), so no plane reaching beyond
// any address a process can have is accepted (its rows would fault).
inline bool range_fits(const void* p, uint64_t bytes) {
  const uintptr_t end = user_address_end();
  const uintptr_t start = untagged_address(p);
  return bytes <= static_cast<uint64_t>(PTRDIFF_MAX) && bytes <= end && start <= end - bytes;
}

// A plane as an entry point received it: data, stride, size in pixels, bytes per pixel.
struct PlaneRef {
  const void* data;
  int64_t stride;
  int32_t width;
  int32_t height;
  int32_t bpp;
};

// Bytes a plane spans, (height - 1) * stride + width * bpp, or -1 if that overflows int64 or
// the plane would reach beyond the highest user-space address (range_fits).
inline int64_t plane_span(const PlaneRef& p) {
  const int64_t row = static_cast<int64_t>(p.width) * p.bpp;  // < 2^34, no overflow
  if (p.height <= 0 || p.width <= 0) return -1;
  const int64_t rows = static_cast<int64_t>(p.height) - 1;
  if (rows > 0 && p.stride > (INT64_MAX - row) / rows) return -1;
  const int64_t span = rows * p.stride + row;
  if (!range_fits(p.data, static_cast<uint64_t>(span))) return -1;
  return span;
}

// Stride and overflow checks of one plane whose pointer is known non-null and size valid.
inline int32_t check_plane_layout(const PlaneRef& p) {
  if (p.stride < static_cast<int64_t>(p.width) * p.bpp) return RVK_ERR_STRIDE_TOO_SMALL;
  if (plane_span(p) < 0) return RVK_ERR_SIZE_OVERFLOW;
  return RVK_OK;
}

// True if the byte ranges of two planes intersect (conservatively: by their spans).
inline bool planes_overlap(const PlaneRef& a, const PlaneRef& b) {
  const uintptr_t a0 = reinterpret_cast<uintptr_t>(a.data),
                  b0 = reinterpret_cast<uintptr_t>(b.data);
  const uintptr_t a1 = a0 + static_cast<uintptr_t>(plane_span(a));
  const uintptr_t b1 = b0 + static_cast<uintptr_t>(plane_span(b));
  return a0 < b1 && b0 < a1;
}

// Checks a set of planes of which planes[0] is the input and the rest outputs (nulls skipped,
// at least one output required). Sizes must already be positive.
inline int32_t check_planes(const PlaneRef* planes, int n) {
  if (!planes[0].data) return RVK_ERR_NULL_POINTER;
  bool any_output = false;
  for (int i = 1; i < n; ++i) any_output |= planes[i].data != nullptr;
  if (!any_output) return RVK_ERR_NO_OUTPUT;
  for (int i = 0; i < n; ++i) {
    if (!planes[i].data) continue;
    const int32_t st = check_plane_layout(planes[i]);
    if (st != RVK_OK) return st;
  }
  return RVK_OK;
}

inline int32_t check_no_overlap(const PlaneRef* planes, int n) {
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (planes[i].data && planes[j].data && planes_overlap(planes[i], planes[j]))
        return RVK_ERR_OVERLAP;
  return RVK_OK;
}

// The struct_size rule of the header for T: in [4, sizeof(T)] and 4 or a multiple of
// alignof(T) (4, or 8 for structs with doubles or pointers), so it never ends inside a field.
template <class T>
bool struct_size_ok(uint32_t size) {
  return size >= sizeof(uint32_t) && size <= sizeof(T) &&
         (size == sizeof(uint32_t) || size % alignof(T) == 0);
}

// Hands a filled struct to a caller who set user->struct_size: bytes [4, struct_size) of
// `full` (the fields the caller's, possibly older and smaller, struct has) are copied, struct_size
// itself is never written, and a struct_size outside the rule writes nothing. This is how every
// rvk function that fills a caller's struct stays inside it when the library is newer than the
// caller's header.
template <class T>
int32_t write_struct(const T& full, T* user) {
  static_assert(alignof(T) >= 4, "structs begin with uint32_t struct_size");
  uint32_t size = 0;
  std::memcpy(&size, user, sizeof size);
  if (!struct_size_ok<T>(size)) return RVK_ERR_BAD_STRUCT_SIZE;
  std::memcpy(reinterpret_cast<char*>(user) + sizeof(uint32_t),
              reinterpret_cast<const char*>(&full) + sizeof(uint32_t), size - sizeof(uint32_t));
  return RVK_OK;
}

// Reads a caller's parameter struct that begins with uint32_t struct_size into `out`, which
// holds the defaults: NULL keeps them all; a smaller (older) struct overrides only the fields
// it has; struct_size must be in [4, sizeof(T)] and 4 or a multiple of alignof(T) (4, or 8
// for structs with doubles or pointers), so that it never ends inside a field.
template <class T>
int32_t read_params(const T* user, T* out) {
  static_assert(alignof(T) >= 4, "parameter structs begin with uint32_t struct_size");
  if (!user) return RVK_OK;
  uint32_t size = 0;
  std::memcpy(&size, user, sizeof size);
  if (!struct_size_ok<T>(size)) return RVK_ERR_BAD_STRUCT_SIZE;
  const uint32_t keep = out->struct_size;
  std::memcpy(static_cast<void*>(out), static_cast<const void*>(user), size);
  out->struct_size = keep;
  return RVK_OK;
}

inline bool in_range(int64_t v, int64_t lo, int64_t hi) { return v >= lo && v <= hi; }

}  // namespace rvk

#endif  // RVK_KERNELS_API_VALIDATE_H
