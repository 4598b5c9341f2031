// Buffers whose rows touch inaccessible pages (libyuv-style page-end tests): a kernel that reads
// or writes one byte before a row's start or after its end faults at once.
#ifndef RVK_TESTS_SUPPORT_PAGE_BUFFER_H
#define RVK_TESTS_SUPPORT_PAGE_BUFFER_H

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rvk_test {

// One row of `bytes` bytes that ends exactly at a PROT_NONE page (and, with
// guard_front = true, starts right after another one when bytes is a multiple of the page
// size; otherwise the front guard is the page before the row's page).
class GuardedRow {
 public:
  explicit GuardedRow(size_t bytes, bool at_end = true);
  ~GuardedRow();
  GuardedRow(const GuardedRow&) = delete;
  GuardedRow& operator=(const GuardedRow&) = delete;
  uint8_t* data() { return data_; }
  size_t size() const { return bytes_; }

 private:
  uint8_t* base_ = nullptr;
  size_t map_bytes_ = 0;
  uint8_t* data_ = nullptr;
  size_t bytes_ = 0;
};

// A plane of `height` rows of `row_bytes` bytes, `stride` apart, inside one mapping, with the
// row ends and the plane's start and end bordered by inaccessible pages where possible:
// with stride == row_bytes rounded up to pages, every row ends at a guard page.
class GuardedPlane {
 public:
  // mode kEndAtPage: each row ends at a guard page (stride = whole pages + row padding before).
  // mode kStartAtPage: each row starts right after a guard page.
  enum Mode { kEndAtPage, kStartAtPage };
  GuardedPlane(size_t row_bytes, int height, Mode mode);
  ~GuardedPlane();
  GuardedPlane(const GuardedPlane&) = delete;
  GuardedPlane& operator=(const GuardedPlane&) = delete;
  uint8_t* row(int y) { return data_ + static_cast<ptrdiff_t>(y) * stride_; }
  uint8_t* data() { return data_; }
  int64_t stride() const { return stride_; }
  size_t row_bytes() const { return row_bytes_; }
  int height() const { return height_; }

 private:
  uint8_t* base_ = nullptr;
  size_t map_bytes_ = 0;
  uint8_t* data_ = nullptr;
  int64_t stride_ = 0;
  size_t row_bytes_ = 0;
  int height_ = 0;
};

size_t page_size();

}  // namespace rvk_test

#endif
