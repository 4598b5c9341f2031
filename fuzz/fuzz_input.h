// Decodes fuzzer bytes into sizes, strides, parameters and plane contents. Buffers are
// allocated exactly as large as the arguments claim, so ASan reports any byte read or written
// beyond what the ABI allows.
#ifndef RVK_FUZZ_FUZZ_INPUT_H
#define RVK_FUZZ_FUZZ_INPUT_H

#include <cstdint>
#include <cstring>
#include <vector>

namespace rvk_fuzz {

class Input {
 public:
  Input(const uint8_t* data, size_t size) : p_(data), n_(size) {}
  template <class T>
  T take() {
    T v{};
    const size_t k = n_ < sizeof(T) ? n_ : sizeof(T);
    std::memcpy(&v, p_, k);
    p_ += k;
    n_ -= k;
    return v;
  }
  // A small signed size, mostly in [-4, 300], sometimes anything.
  int32_t size() {
    const uint8_t mode = take<uint8_t>();
    if (mode < 240) return static_cast<int32_t>(take<uint16_t>() % 305) - 4;
    return take<int32_t>();
  }
  // A stride relative to a row: mostly row + small padding, sometimes short or wild.
  int64_t stride(int64_t row) {
    const uint8_t mode = take<uint8_t>();
    if (mode < 200) return row + (mode % 17);
    if (mode < 230) return row - 1 - (mode % 3);
    return take<int64_t>();
  }
  void fill(uint8_t* dst, size_t bytes) {
    for (size_t i = 0; i < bytes; ++i) dst[i] = n_ ? take<uint8_t>() : static_cast<uint8_t>(i * 131 + 7);
  }
  size_t remaining() const { return n_; }

 private:
  const uint8_t* p_;
  size_t n_;
};

// Bytes a plane with these arguments occupies, or 0 if it is invalid/too large for fuzzing.
inline size_t plane_bytes(int32_t w, int32_t h, int64_t stride, int32_t bpp) {
  if (w <= 0 || h <= 0 || stride < int64_t(w) * bpp || stride > (1 << 16)) return 0;
  const int64_t b = (int64_t(h) - 1) * stride + int64_t(w) * bpp;
  return b > (int64_t(1) << 22) ? 0 : static_cast<size_t>(b);
}

// An exactly-sized heap buffer (nullptr when bytes == 0), so ASan sees the true bounds.
struct Buffer {
  std::vector<uint8_t> v;
  uint8_t* ptr() { return v.empty() ? nullptr : v.data(); }
  explicit Buffer(size_t bytes) : v(bytes) {}
};

}  // namespace rvk_fuzz

#endif
