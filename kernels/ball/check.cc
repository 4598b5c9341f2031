// The ball check, portable reference (SPEC §5 steps 1-5; formulas in rvk.h).
#include "kernels/ball/check.h"

#include <cmath>
#include <cstring>

#include "kernels/common/otsu.h"

namespace rvk {
namespace ball {
namespace {

// floor(v + 0.5) as a pixel coordinate, saturated to int32 (v is finite or +-inf, never NaN
// for validated inputs; NaN would saturate to INT32_MIN).
inline int32_t round_pixel(double v, double* rounded) {
  const double r = std::floor(v + 0.5);
  *rounded = r;
  if (!(r >= -2147483648.0)) return INT32_MIN;
  if (r > 2147483647.0) return INT32_MAX;
  return static_cast<int32_t>(r);
}

inline bool in_image(double x, double y, int32_t width, int32_t height) {
  return x >= 0.0 && x < static_cast<double>(width) && y >= 0.0 && y < static_cast<double>(height);
}

}  // namespace

BonusFactors image_bonus_factors(double bonus) {
  BonusFactors f;
  for (int i = 0; i < kSampleCount; ++i) {
    const double h = -kSamples[i].y;
    f.f[i] = 1.0 + (1.0 - h) * bonus;
  }
  return f;
}

PlacedSamples place_image(const rvk_ball_candidate& c, int32_t width, int32_t height) {
  PlacedSamples s;
  s.inside = true;
  for (int i = 0; i < kSampleCount; ++i) {
    double x, y;
    s.px[i] = round_pixel(c.cx + c.radius * kSamples[i].x, &x);
    s.py[i] = round_pixel(c.cy + c.radius * kSamples[i].y, &y);
    s.inside = s.inside && in_image(x, y, width, height);
  }
  return s;
}

PlacedSamples place_camera(const rvk_camera& cam, const rvk_ball_candidate_3d& c, double bonus,
                           int32_t width, int32_t height, BonusFactors* factors) {
  // R = Rx(alpha) * Ry(beta), beta = atan2(t.x, t.z), alpha = -atan2(t.y, t.z), with t.z > 0.
  const double nb = std::sqrt(c.x * c.x + c.z * c.z);
  const double na = std::sqrt(c.y * c.y + c.z * c.z);
  const double cb = c.z / nb, sb = c.x / nb;
  const double ca = c.z / na, sa = -c.y / na;
  const double R[3][3] = {{cb, 0.0, sb}, {sa * sb, ca, -sa * cb}, {-ca * sb, sa, ca * cb}};
  const double* U = cam.cam_to_upright;
  PlacedSamples s;
  s.inside = true;
  for (int i = 0; i < kSampleCount; ++i) {
    const Sample& q = kSamples[i];
    const double d[3] = {R[0][0] * q.x + R[0][1] * q.y + R[0][2] * q.z,
                         R[1][0] * q.x + R[1][1] * q.y + R[1][2] * q.z,
                         R[2][0] * q.x + R[2][1] * q.y + R[2][2] * q.z};
    const double h = U[6] * d[0] + U[7] * d[1] + U[8] * d[2];
    factors->f[i] = 1.0 + (1.0 - h) * bonus;
    const double X = c.x + c.radius * d[0];
    const double Y = c.y + c.radius * d[1];
    const double Z = c.z + c.radius * d[2];
    if (!(Z > 0.0)) {
      s.px[i] = s.py[i] = INT32_MIN;
      s.inside = false;
      continue;
    }
    double x, y;
    s.px[i] = round_pixel(cam.fx * (X / Z) + cam.cx, &x);
    s.py[i] = round_pixel(cam.fy * (Y / Z) + cam.cy, &y);
    s.inside = s.inside && in_image(x, y, width, height);
  }
  return s;
}

void check_placed(const uint8_t* gray, int64_t stride, const PlacedSamples& s,
                  const BonusFactors& f, double min_contrast, const PatternSet& table,
                  rvk_ball_check_result* out) {
  std::memcpy(out->px, s.px, sizeof out->px);
  std::memcpy(out->py, s.py, sizeof out->py);
  out->pattern = 0;
  out->threshold = -1;
  out->mean_dark = -1;
  out->mean_bright = -1;
  if (!s.inside) {
    std::memset(out->brightness, 0, sizeof out->brightness);
    out->verdict = RVK_BALL_REJECT_OUTSIDE;
    return;
  }
  // Step 2: brightness with bonus (I * f_i <= 255 * 2001 < 2^31: exact floor in double).
  uint8_t* b = out->brightness;
  for (int i = 0; i < kSampleCount; ++i) {
    const double I = gray[static_cast<int64_t>(s.py[i]) * stride + s.px[i]];
    const double v = std::floor(I * f.f[i]);
    b[i] = v >= 255.0 ? uint8_t{255} : static_cast<uint8_t>(v);
  }
  // Step 3: Otsu over the 20 values.
  const OtsuResult o = otsu_from_samples(b, kSampleCount);
  if (!o.found) {
    out->verdict = RVK_BALL_REJECT_NO_THRESHOLD;
    return;
  }
  const int32_t t = o.threshold;
  out->threshold = t;
  out->pattern = pattern_from_fn([&](int i) { return b[i] > t; });
  // Step 4: integer floor means; count_bright >= 1 and every bright value >= t + 1 >= 1.
  const int32_t md = static_cast<int32_t>(o.sum_dark / o.count_dark);
  const int32_t mb = static_cast<int32_t>(o.sum_bright / o.count_bright);
  out->mean_dark = md;
  out->mean_bright = mb;
  if (!(static_cast<double>(mb - md) / static_cast<double>(mb) >= min_contrast)) {
    out->verdict = RVK_BALL_REJECT_LOW_CONTRAST;
    return;
  }
  // Step 5: the pattern in the table.
  out->verdict = table.contains(out->pattern) ? RVK_BALL_ACCEPTED : RVK_BALL_REJECT_PATTERN;
}

}  // namespace ball
}  // namespace rvk
