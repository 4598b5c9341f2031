#include "tests/support/page_buffer.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace rvk_test {

size_t page_size() {
  static const size_t ps = static_cast<size_t>(sysconf(_SC_PAGESIZE));
  return ps;
}

namespace {
size_t round_up(size_t n, size_t m) { return (n + m - 1) / m * m; }

uint8_t* map_or_die(size_t bytes) {
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) {
    std::perror("mmap");
    std::abort();
  }
  return static_cast<uint8_t*>(p);
}

void protect_or_die(uint8_t* p, size_t bytes) {
  if (mprotect(p, bytes, PROT_NONE) != 0) {
    std::perror("mprotect");
    std::abort();
  }
}
}  // namespace

GuardedRow::GuardedRow(size_t bytes, bool at_end) : bytes_(bytes) {
  const size_t ps = page_size();
  const size_t body = round_up(bytes ? bytes : 1, ps);
  map_bytes_ = body + 2 * ps;
  base_ = map_or_die(map_bytes_);
  protect_or_die(base_, ps);
  protect_or_die(base_ + ps + body, ps);
  data_ = at_end ? base_ + ps + body - bytes : base_ + ps;
}

GuardedRow::~GuardedRow() { munmap(base_, map_bytes_); }

GuardedPlane::GuardedPlane(size_t row_bytes, int height, Mode mode)
    : row_bytes_(row_bytes), height_(height) {
  const size_t ps = page_size();
  // Each row gets its own run of pages followed (or preceded) by a guard page.
  const size_t body = round_up(row_bytes ? row_bytes : 1, ps);
  stride_ = static_cast<int64_t>(body + ps);
  map_bytes_ = static_cast<size_t>(stride_) * static_cast<size_t>(height) + ps;
  base_ = map_or_die(map_bytes_);
  // Layout: [guard][body0][guard][body1][guard]...
  for (int y = 0; y <= height; ++y) protect_or_die(base_ + static_cast<size_t>(y) * stride_, ps);
  data_ = mode == kEndAtPage ? base_ + ps + body - row_bytes : base_ + ps;
}

GuardedPlane::~GuardedPlane() { munmap(base_, map_bytes_); }

}  // namespace rvk_test
