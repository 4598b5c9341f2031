// Portable reference of the YUV 4:2:2 split (SPEC §1): exact integer saturation, double atan2
// hue, one pixel pair at a time.
#include "kernels/common/split.h"

namespace rvk {
namespace portable {

void split_row(const uint8_t* src, int32_t width, const SplitRowParams& p, uint8_t* gray,
               uint8_t* cls, uint8_t* sat, uint8_t* hue) {
  // Byte positions of Y0, U, Y1, V inside a 4-byte group.
  const bool yuyv = p.format == RVK_FORMAT_YUYV;
  const int iy0 = yuyv ? 0 : 1, iu = yuyv ? 1 : 0, iy1 = yuyv ? 2 : 3, iv = yuyv ? 3 : 2;
  const bool need_colour = cls || sat || hue;
  for (int32_t x = 0; x < width; x += 2, src += 4) {
    const int y0 = src[iy0], y1 = src[iy1];
    if (gray) {
      gray[x] = static_cast<uint8_t>(y0);
      gray[x + 1] = static_cast<uint8_t>(y1);
    }
    if (!need_colour) continue;
    const int u = src[iu] - 128, v = src[iv] - 128;
    const uint32_t q = split_math::saturation_root(u, v);
    const uint8_t s0 = split_math::saturation(y0, q), s1 = split_math::saturation(y1, q);
    const uint8_t h = split_math::hue(u, v);
    if (sat) {
      sat[x] = s0;
      sat[x + 1] = s1;
    }
    if (hue) hue[x] = hue[x + 1] = h;
    if (cls) {
      const bool field = split_math::hue_in_field(h, p);
      cls[x] = split_math::classify(y0, s0, field, p);
      cls[x + 1] = split_math::classify(y1, s1, field, p);
    }
  }
}

}  // namespace portable
}  // namespace rvk
