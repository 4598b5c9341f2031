// What rvk_last_error_detail() reports: per thread, the function that failed last and a
// sentence naming the argument, its value and the allowed range (or, for file I/O, the path
// and the errno text). Kept apart from validate.h: the checks there stay status-only, and the
// entry points (or the named wrappers below) turn a failed check into a detail at the return
// site. Compiled for the baseline only.
#ifndef RVK_KERNELS_API_ERROR_DETAIL_H
#define RVK_KERNELS_API_ERROR_DETAIL_H

#include <cstdint>

#include "kernels/api/validate.h"

namespace rvk {

// Starts a call of the C function `function` (a string literal): forgets the detail of any
// earlier call on this thread. Every entry point that records details calls it first.
void detail_begin(const char* function);

// Records "<function>: <printf text>" for this thread and returns `status`, so a return site
// reads `return fail(RVK_ERR_BAD_PARAM, "threads = %d, allowed 0 ... 256", threads);`.
int32_t fail(int32_t status, const char* format, ...) __attribute__((format(printf, 2, 3)));

// Records a detail for a non-OK status `st` of a check whose argument is described by
// `format` (passes RVK_OK through, records nothing for it).
int32_t fail_if(int32_t st, const char* format, ...) __attribute__((format(printf, 2, 3)));

// check_planes() with a detail naming the plane: names[i] is the pointer argument of
// planes[i] ("src", "gray", ...); the stride argument is "<name>_stride".
int32_t check_planes_named(const PlaneRef* planes, const char* const* names, int n);

// check_plane_layout() of one non-null plane with a detail naming it (`name`, "<name>_stride").
int32_t check_plane_named(const PlaneRef& plane, const char* name);

// check_no_overlap() with a detail naming the two planes that overlap.
int32_t check_no_overlap_named(const PlaneRef* planes, const char* const* names, int n);

int32_t fail_struct_size(int32_t st, const char* arg, uint32_t size, unsigned long max,
                         unsigned long align);

// read_params() with a detail naming the struct argument and its struct_size.
template <class T>
int32_t read_params_named(const T* user, T* out, const char* arg) {
  const int32_t st = read_params(user, out);
  if (st != RVK_OK)
    return fail_struct_size(
        st, arg, user ? *static_cast<const uint32_t*>(static_cast<const void*>(user)) : 0u,
        sizeof(T), alignof(T));
  return st;
}

// An rvk_*_default entry point: write_struct(full, user) with a detail for a NULL `user` or a
// struct_size outside the rule (the function's name starts the detail).
template <class T>
int32_t write_defaults_named(const char* function, const T& full, T* user, const char* arg) {
  detail_begin(function);
  if (!user) return fail(RVK_ERR_NULL_POINTER, "%s is NULL", arg);
  const int32_t st = write_struct(full, user);
  if (st != RVK_OK)
    return fail_struct_size(st, arg, *static_cast<const uint32_t*>(static_cast<const void*>(user)),
                            sizeof(T), alignof(T));
  return st;
}

// Width and height > 0 (RVK_ERR_BAD_SIZE with a detail otherwise).
int32_t check_size_named(int32_t width, int32_t height);

// An even width (RVK_ERR_ODD_WIDTH with a detail otherwise) and a packed 4:2:2 format constant
// (RVK_ERR_BAD_FORMAT).
int32_t check_even_width(int32_t width);
int32_t check_format_named(int32_t format);

// An I/O failure of `path`: the errno text of the failed operation (`what`: "open", "write").
int32_t fail_io(const char* what, const char* path, int err);

}  // namespace rvk

#endif  // RVK_KERNELS_API_ERROR_DETAIL_H
