#include "tests/support/split_reference.h"

#include <cmath>

namespace rvk_test {

uint8_t ref_saturation(int y, int U, int V) {
  if (y == 0) return 0;
  const long double u = U - 128, v = V - 128;
  const long double x = 256.0L * std::sqrt(2.0L * (u * u + v * v)) / y;
  const long double s = std::floor(x + 0.5L);
  return static_cast<uint8_t>(s > 255.0L ? 255 : static_cast<int>(s));
}

uint8_t ref_saturation_exact(int y, int U, int V) {
  if (y == 0) return 0;  // the table's first case; the inequality alone would give 255
  const int64_t u = U - 128, v = V - 128, r = u * u + v * v;
  int s = 255;
  while (s > 0) {
    const int64_t t = (2 * s - 1) * static_cast<int64_t>(y);
    if (t * t <= 524288 * r) break;
    --s;
  }
  return static_cast<uint8_t>(s);
}

uint8_t ref_hue(int U, int V) {
  const int u = U - 128, v = V - 128;
  if (u == 0 && v == 0) return 0;
  const long double pi = 3.141592653589793238462643383279502884L;
  const long double t =
      std::atan2(static_cast<long double>(v), static_cast<long double>(u)) * 128.0L / pi;
  const long long k = static_cast<long long>(std::floor(t + 0.5L));
  return static_cast<uint8_t>(((k % 256) + 256) % 256);
}

long double ref_hue_margin(int U, int V) {
  const int u = U - 128, v = V - 128;
  if (u == 0 && v == 0) return 0.5L;
  const long double pi = 3.141592653589793238462643383279502884L;
  const long double t =
      std::atan2(static_cast<long double>(v), static_cast<long double>(u)) * 128.0L / pi;
  const long double f = t - std::floor(t);  // in [0, 1)
  return std::fabs(f - 0.5L);
}

uint8_t ref_class(int y, uint8_t sat, uint8_t hue, const rvk_split_params& p) {
  const bool coloured = sat >= p.max_non_color_saturation;
  if (!coloured) return y >= p.black_white_delimiter ? RVK_CLASS_WHITE : RVK_CLASS_BLACK;
  const bool field = p.field_hue_min <= p.field_hue_max
                         ? (hue >= p.field_hue_min && hue <= p.field_hue_max)
                         : (hue >= p.field_hue_min || hue <= p.field_hue_max);
  return field ? RVK_CLASS_FIELD : RVK_CLASS_NONE;
}

RefPlanes ref_split(const uint8_t* src, int32_t width, int32_t height, int32_t format,
                    const rvk_split_params& p) {
  RefPlanes out;
  const size_t n = static_cast<size_t>(width) * height;
  out.gray.resize(n);
  out.cls.resize(n);
  out.sat.resize(n);
  out.hue.resize(n);
  const bool yuyv = format == RVK_FORMAT_YUYV;
  for (int32_t yy = 0; yy < height; ++yy) {
    const uint8_t* row = src + static_cast<size_t>(yy) * width * 2;
    for (int32_t x = 0; x < width; ++x) {
      const uint8_t* q = row + (x / 2) * 4;
      const int Y = yuyv ? q[(x & 1) * 2] : q[(x & 1) * 2 + 1];
      const int U = yuyv ? q[1] : q[0];
      const int V = yuyv ? q[3] : q[2];
      const size_t i = static_cast<size_t>(yy) * width + x;
      out.gray[i] = static_cast<uint8_t>(Y);
      out.sat[i] = ref_saturation(Y, U, V);
      out.hue[i] = ref_hue(U, V);
      out.cls[i] = ref_class(Y, out.sat[i], out.hue[i], p);
    }
  }
  return out;
}

}  // namespace rvk_test
