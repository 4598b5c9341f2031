// The one ScopedIsa, shared by the tests (tests/support/isa.h) and the benchmarks
// (bench/support/bench_util.h). Header-only and free of GoogleTest and Google Benchmark, so
// both can include it; each says through OnFailure what a refused restriction means to it (the
// tests record a failure, the benchmarks read ok() and skip).
#ifndef RVK_TESTS_SUPPORT_SCOPED_ISA_H
#define RVK_TESTS_SUPPORT_SCOPED_ISA_H

#include <cstdint>

#include "rvk/rvk.h"

namespace rvk_support {

// OnFailure for callers that only read ok().
struct IgnoreIsaFailure {
  static void report(int32_t /*isa*/, int32_t /*status*/) {}
};

// Restricts the library to one ISA (rvk_set_isa) for the lifetime of the object and restores the
// restriction it found. If rvk_set_isa refuses, OnFailure::report(isa, status) is called once,
// ok() is false and the restriction is left as it was.
template <class OnFailure = IgnoreIsaFailure>
class ScopedIsa {
 public:
  explicit ScopedIsa(int32_t isa) : saved_(rvk_get_isa()), status_(rvk_set_isa(isa)) {
    if (status_ != RVK_OK) OnFailure::report(isa, status_);
  }
  ~ScopedIsa() { rvk_set_isa(saved_); }
  ScopedIsa(const ScopedIsa&) = delete;
  ScopedIsa& operator=(const ScopedIsa&) = delete;

  bool ok() const { return status_ == RVK_OK; }
  int32_t status() const { return status_; }  // of rvk_set_isa

 private:
  int32_t saved_;
  int32_t status_;
};

}  // namespace rvk_support

#endif  // RVK_TESTS_SUPPORT_SCOPED_ISA_H
