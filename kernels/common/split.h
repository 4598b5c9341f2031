// The YUV 4:2:2 split family (SPEC §1): the row-kernel signature every ISA implements and the
// exact scalar formulas the portable path is written in.
#ifndef RVK_KERNELS_COMMON_SPLIT_H
#define RVK_KERNELS_COMMON_SPLIT_H

#include <cmath>
#include <cstdint>

#include "kernels/dispatch/dispatch.h"

namespace rvk {

// Parameters as the row kernels see them (already validated by the ABI layer).
struct SplitRowParams {
  int32_t format;                    // RVK_FORMAT_YUYV or RVK_FORMAT_UYVY
  int32_t max_non_color_saturation;  // 0 ... 256
  int32_t black_white_delimiter;     // 0 ... 256
  int32_t field_hue_min;             // 0 ... 255
  int32_t field_hue_max;             // 0 ... 255
};

// One row: `width` pixels (even, >= 2) of packed 4:2:2 at src; each output pointer may be null.
// Reads exactly 2*width bytes and writes exactly width bytes per non-null output.
using SplitRowFn = void (*)(const uint8_t* src, int32_t width, const SplitRowParams& p,
                            uint8_t* gray, uint8_t* cls, uint8_t* sat, uint8_t* hue);

RVK_DECLARE_ALL_ISAS(void split_row(const uint8_t* src, int32_t width, const SplitRowParams& p,
                                    uint8_t* gray, uint8_t* cls, uint8_t* sat, uint8_t* hue))

namespace split_math {

// Q = floor(sqrt(524288 * r)), r = u^2 + v^2, exactly (Q <= 131072). Saturation only needs Q:
// the largest s with (2s-1)*Y <= Q is floor((Q + Y) / (2Y)), which is SPEC §1's exact rule
// ((2s-1)Y)^2 <= 524288 r, because (2s-1)Y is an integer and Q the integer square root.
inline uint32_t saturation_root(int u, int v) {
  const uint64_t a = 524288ull * static_cast<uint64_t>(u * u + v * v);
  uint64_t q = static_cast<uint64_t>(std::sqrt(static_cast<double>(a)));
  while (q * q > a) --q;
  while ((q + 1) * (q + 1) <= a) ++q;
  return static_cast<uint32_t>(q);
}

inline uint8_t saturation(int y, uint32_t q) {
  if (y == 0) return 0;
  const uint32_t s = (q + static_cast<uint32_t>(y)) / (2u * static_cast<uint32_t>(y));
  return static_cast<uint8_t>(s > 255u ? 255u : s);
}

// round(atan2(v, u) * 128 / pi) mod 256; 0 for u = v = 0. No result lies within 2e-4 of a
// half-integer, so double precision rounds every one of the 65536 (u, v) pairs exactly.
inline uint8_t hue(int u, int v) {
  if (u == 0 && v == 0) return 0;
  const double t = std::atan2(static_cast<double>(v), static_cast<double>(u)) * (128.0 / M_PI);
  const long k = std::lround(t);  // never a tie
  return static_cast<uint8_t>(k & 255);
}

inline bool hue_in_field(int h, const SplitRowParams& p) {
  return p.field_hue_min <= p.field_hue_max
             ? (h >= p.field_hue_min && h <= p.field_hue_max)
             : (h >= p.field_hue_min || h <= p.field_hue_max);
}

inline uint8_t classify(int y, int s, bool field_hue, const SplitRowParams& p) {
  if (s < p.max_non_color_saturation)
    return static_cast<uint8_t>(y >= p.black_white_delimiter ? RVK_CLASS_WHITE : RVK_CLASS_BLACK);
  return static_cast<uint8_t>(field_hue ? RVK_CLASS_FIELD : RVK_CLASS_NONE);
}

}  // namespace split_math
}  // namespace rvk

#endif  // RVK_KERNELS_COMMON_SPLIT_H
