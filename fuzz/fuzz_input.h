// Decodes fuzzer bytes into sizes, strides, parameters and plane contents. Buffers are
// allocated exactly as large as the arguments claim, so ASan reports any byte read or written
// beyond what the ABI allows.
#ifndef RVK_FUZZ_FUZZ_INPUT_H
#define RVK_FUZZ_FUZZ_INPUT_H

#include <cstdint>
#include <cstring>
#include <vector>

#include <rvk/rvk.h>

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
  // A stride relative to a row: mostly row + small padding, sometimes short, sometimes huge (a
  // power of two from 2^16 to 2^62 plus a little, (INT64_MAX - k) / m, raw 64 bits), so that
  // spans beyond the address space and int64 are reached.
  int64_t stride(int64_t row) {
    const uint8_t mode = take<uint8_t>();
    if (mode < 200) return row + (mode % 17);
    if (mode < 226) return row - 1 - (mode % 3);
    if (mode < 240) return (int64_t{1} << (16 + take<uint8_t>() % 47)) + take<uint8_t>() % 17;
    if (mode < 246) return (INT64_MAX - take<uint8_t>()) / (1 + take<uint8_t>() % 8);
    return take<int64_t>();
  }
  // One of the ISA restrictions (every ISA, supported here or not: an unsupported one is
  // refused and leaves the restriction at AUTO).
  void pick_isa() {
    // AUTO, PORTABLE, SSSE3, AVX2, NEON, AVX-512
    static const int32_t kIsas[6] = {0, 1, 2, 4, 8, 16};
    rvk_set_isa(0);
    rvk_set_isa(kIsas[take<uint8_t>() % 6]);
  }
  void fill(uint8_t* dst, size_t bytes) {
    for (size_t i = 0; i < bytes; ++i)
      dst[i] = n_ ? take<uint8_t>() : static_cast<uint8_t>(i * 131 + 7);
  }
  size_t remaining() const { return n_; }

 private:
  const uint8_t* p_;
  size_t n_;
};

// Bytes a plane with these arguments occupies, or 0 if it is invalid/too large for fuzzing.
inline size_t plane_bytes(int32_t w, int32_t h, int64_t stride, int32_t bpp) {
  if (w <= 0 || h <= 0 || stride < int64_t(w) * bpp) return 0;
  if (h > 1 && stride > (int64_t(1) << 22)) return 0;
  const int64_t b = (int64_t(h) - 1) * stride + int64_t(w) * bpp;
  return b > (int64_t(1) << 22) ? 0 : static_cast<size_t>(b);
}

// True if a plane with these arguments cannot exist in any process: its span overflows int64
// or exceeds 2^57 (beyond every user address of x86-64 with 5-level paging and of AArch64).
// The library must refuse such a plane whatever pointer it gets.
inline bool plane_impossible(int32_t w, int32_t h, int64_t stride, int32_t bpp) {
  if (w <= 0 || h <= 0 || stride < int64_t(w) * bpp) return false;
  const __int128 span = static_cast<__int128>(h - 1) * stride + static_cast<__int128>(w) * bpp;
  return span > (static_cast<__int128>(1) << 57);
}

// An exactly-sized heap buffer (nullptr when bytes == 0), so ASan sees the true bounds.
struct Buffer {
  std::vector<uint8_t> v;
  uint8_t* ptr() { return v.empty() ? nullptr : v.data(); }
  explicit Buffer(size_t bytes) : v(bytes) {}
};

// The memory behind a plane argument: exactly its span when that is small enough to allocate
// (real), a small real "decoy" buffer when the plane cannot exist (so the library's refusal is
// reached with a non-null pointer: accepting it would read or write past the decoy, which ASan
// reports), and NULL otherwise (too large to back, or invalid: the library's own checks).
struct Plane {
  Buffer buf;
  size_t bytes;  // the exact span when real, else 0
  bool decoy;
  Plane(int32_t w, int32_t h, int64_t stride, int32_t bpp, bool wanted = true)
      : buf(0),
        bytes(wanted ? plane_bytes(w, h, stride, bpp) : 0),
        decoy(wanted && !bytes && plane_impossible(w, h, stride, bpp)) {
    buf.v.resize(decoy ? 64 : bytes);
  }
  uint8_t* ptr() { return buf.ptr(); }
  bool real() const { return bytes != 0; }
};

// One empty ball table per fuzzer process, created on first use and kept (an allocation per
// input would only slow the fuzzer down).
inline rvk_ball_table* shared_table() {
  static rvk_ball_table* t = [] {
    rvk_ball_table* p = nullptr;
    if (rvk_ball_table_create(&p) != RVK_OK) __builtin_trap();
    return p;
  }();
  return t;
}

// A double: mostly offset + scale * [-1, 1), sometimes raw bits (NaN, inf, denormals, huge).
inline double real_value(Input& in, double scale, double offset) {
  const uint8_t m = in.take<uint8_t>();
  if (m < 200) return offset + scale * (in.take<int16_t>() / 32768.0);
  return in.take<double>();
}

// A pinhole camera: struct_size sizeof or any byte, raw-ish focal lengths and principal point,
// a level rotation or nine raw values.
inline rvk_camera camera(Input& in, bool random_size, bool random_rotation) {
  rvk_camera cam;
  std::memset(&cam, 0, sizeof cam);
  cam.struct_size = random_size ? in.take<uint8_t>() : sizeof cam;
  cam.fx = real_value(in, 600, 600);
  cam.fy = real_value(in, 600, 600);
  cam.cx = real_value(in, 400, 160);
  cam.cy = real_value(in, 400, 120);
  const double level[9] = {0, 0, 1, -1, 0, 0, 0, -1, 0};
  for (int k = 0; k < 9; ++k)
    cam.cam_to_upright[k] = random_rotation ? real_value(in, 1, 0) : level[k];
  return cam;
}

// One ball table with 4096 scattered patterns per fuzzer process (some checks accept), created
// on first use and kept.
inline rvk_ball_table* patterned_table() {
  static rvk_ball_table* t = [] {
    rvk_ball_table* p = nullptr;
    if (rvk_ball_table_create(&p) != RVK_OK) __builtin_trap();
    for (uint32_t k = 0; k < 4096; ++k) rvk_ball_table_insert(p, (k * 2654435761u) & 0xFFFFFu);
    return p;
  }();
  return t;
}

}  // namespace rvk_fuzz

#endif
