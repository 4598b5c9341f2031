// rvk_render_demo_frame: rvk's built-in synthetic field frame, for the demo, the examples and
// tests that need a plausible picture without ../shared.
//
// Everything is integer arithmetic (no libm, no floating point), so the bytes are the same on
// every machine and compiler. The scene is drawn on a virtual 640 x 480 canvas in units of
// 1/16 virtual pixel and stretched to the requested size: pixel (x, y) samples the canvas at
// its centre, ((2x + 1) * 5120 / width, (2y + 1) * 3840 / height). The texture noise is
// hashed from the real pixel coordinates, so it stays one pixel fine at every size.
//
// Colours are plausible RGB converted to full-range BT.601 (JFIF) YUYV with the 16-bit
// fixed-point formulas of ../shared/data/real/README.md (libjpeg's coefficients): each pixel
// gets its own Y, the pair shares the rounded mean chroma.
#include <cstdint>

#include "kernels/api/error_detail.h"
#include "kernels/api/validate.h"

namespace rvk {
namespace {

constexpr int64_t kUnit = 16;  // canvas sub-pixel units per virtual pixel

struct Rgb {
  int r, g, b;
};

// Canvas point, in 1/16 virtual pixels.
struct Pt {
  int64_t x, y;
};

constexpr int64_t V(int64_t virtual_px) { return virtual_px * kUnit; }

inline int clamp255(int v) { return v < 0 ? 0 : (v > 255 ? 255 : v); }

// A small integer hash (xorshift-multiply finaliser) of a pixel position and a salt.
inline uint32_t hash3(uint32_t x, uint32_t y, uint32_t salt) {
  uint32_t h = x * 0x9E3779B1u ^ (y + 0x7F4A7C15u) * 0x85EBCA77u ^ salt * 0xC2B2AE3Du;
  h ^= h >> 15;
  h *= 0x2C1B3C6Du;
  h ^= h >> 12;
  h *= 0x297A2D39u;
  h ^= h >> 15;
  return h;
}

// Uniform noise in [-amp, amp] (amp < 128).
inline int noise(uint32_t x, uint32_t y, uint32_t salt, int amp) {
  return static_cast<int>(hash3(x, y, salt) % static_cast<uint32_t>(2 * amp + 1)) - amp;
}

// Colour scaled by f / 256.
inline Rgb scale(Rgb c, int f) { return {c.r * f / 256, c.g * f / 256, c.b * f / 256}; }

inline bool in_disc(Pt p, Pt c, int64_t radius) {
  const int64_t dx = p.x - c.x, dy = p.y - c.y;
  return dx * dx + dy * dy <= radius * radius;
}

// Axis-aligned ellipse with semi-axes a, b: dx^2 b^2 + dy^2 a^2 <= a^2 b^2 (fits int64 for the
// canvas sizes used here: |dx|, a, b < 2^14).
inline bool in_ellipse(Pt p, Pt c, int64_t a, int64_t b) {
  if (a <= 0 || b <= 0) return false;
  const int64_t dx = p.x - c.x, dy = p.y - c.y;
  return dx * dx * b * b + dy * dy * a * a <= a * a * b * b;
}

// Rounded rectangle [x0, x1] x [y0, y1] with corner radius r (canvas units).
inline bool in_rounded_rect(Pt p, int64_t x0, int64_t y0, int64_t x1, int64_t y1, int64_t r) {
  if (p.x < x0 || p.x > x1 || p.y < y0 || p.y > y1) return false;
  int64_t dx = 0, dy = 0;
  if (p.x < x0 + r) dx = x0 + r - p.x;
  if (p.x > x1 - r) dx = p.x - (x1 - r);
  if (p.y < y0 + r) dy = y0 + r - p.y;
  if (p.y > y1 - r) dy = p.y - (y1 - r);
  return dx * dx + dy * dy <= r * r;
}

inline bool in_rounded_rect_v(Pt p, int x0, int y0, int x1, int y1, int r) {
  return in_rounded_rect(p, V(x0), V(y0), V(x1), V(y1), V(r));
}

// Distance from p to segment ab is at most half_width (exact integer test, no square root).
inline bool near_segment(Pt p, Pt a, Pt b, int64_t half_width) {
  const int64_t ex = b.x - a.x, ey = b.y - a.y;
  const int64_t px = p.x - a.x, py = p.y - a.y;
  const int64_t len2 = ex * ex + ey * ey;
  const int64_t t = px * ex + py * ey;
  const int64_t hw2 = half_width * half_width;
  if (t <= 0) return px * px + py * py <= hw2;
  if (t >= len2) {
    const int64_t qx = p.x - b.x, qy = p.y - b.y;
    return qx * qx + qy * qy <= hw2;
  }
  const int64_t cross = px * ey - py * ex;  // |cross| <= 2^28 on the canvas
  return cross * cross <= hw2 * len2;
}

// The ball is the procedural truncated icosahedron of SPEC §5 seen from the camera, turned by
// M = Rx(12 deg) Ry(12 deg) Rz(-2 deg) (a rotation on B-Human's 2016 grid, chosen so that every
// sample point of the ball check lies at least 0.099 radii from a pentagon edge): the surface
// point seen in camera direction q is M q, black iff it lies on the inner side of the five
// edge great circles of one pentagon. kBallEdgeNormal holds those edge normals n already
// turned back, M^T n, times 2^14, so the test is n' . q >= 0 in integers.
// Generated offline (double precision) from the SPEC's construction.
constexpr int32_t kBallEdgeNormal[12][5][3] = {
    {{13223, 163, 9673},
     {9723, 12745, -3388},
     {-8333, 12114, -7228},
     {-15992, -857, 3460},
     {-2670, -8243, 13905}},
    {{-4736, 9309, 12623},
     {10989, -368, 12147},
     {14877, -4074, -5525},
     {1555, 3312, -15970},
     {-10567, 11583, -4754}},
    {{6849, 14513, -3301},
     {-5376, 11609, 10236},
     {-5543, -6475, 13992},
     {6578, -14746, 2776},
     {14237, -1775, -7912}},
    {{-13253, -3468, -8987},
     {-9482, 13210, -2003},
     {8573, 13841, 1837},
     {15961, -2448, -2773},
     {2472, -13145, -9463}},
    {{1437, -9425, -13325},
     {14926, 1273, -6635},
     {11038, 4979, 11036},
     {-4854, -3427, 15269},
     {-10788, -12329, 213}},
    {{5868, -14069, 6006},
     {37, -11795, -11372},
     {205, 6288, -15128},
     {6139, 15190, -72},
     {9639, 2609, 12990}},
    {{-15961, 2448, 2773},
     {-8573, -13841, -1837},
     {9482, -13210, 2003},
     {13253, 3468, 8987},
     {-2472, 13145, 9463}},
    {{4854, 3427, -15269},
     {-11038, -4979, -11036},
     {-14926, -1273, 6635},
     {-1437, 9425, 13325},
     {10788, 12329, -213}},
    {{-6139, -15190, 72},
     {-205, -6288, 15128},
     {-37, 11795, 11372},
     {-5868, 14069, -6006},
     {-9639, -2609, -12990}},
    {{15992, 857, -3460},
     {8333, -12114, 7228},
     {-9723, -12745, 3388},
     {-13223, -163, -9673},
     {2670, 8243, -13905}},
    {{-1555, -3312, 15970},
     {-14877, 4074, 5525},
     {-10989, 368, -12147},
     {4736, -9309, -12623},
     {10567, -11583, 4754}},
    {{-6578, 14746, -2776},
     {5543, 6475, -13992},
     {5376, -11609, -10236},
     {-6849, -14513, 3301},
     {-14237, 1775, 7912}},
};

// floor(sqrt(v)) for v < 2^62, bit by bit (integer only, so the same on every machine).
inline int64_t isqrt(int64_t v) {
  int64_t r = 0;
  for (int64_t bit = int64_t{1} << 60; bit != 0; bit >>= 2) {
    if (v >= r + bit) {
      v -= r + bit;
      r = (r >> 1) + bit;
    } else {
      r >>= 1;
    }
  }
  return r;
}

// ---- the scene (virtual 640 x 480 canvas) -------------------------------------------------

constexpr Rgb kField{40, 110, 40};
constexpr Rgb kLine{230, 230, 230};
constexpr Rgb kBlack{20, 20, 20};
constexpr Rgb kRobotWhite{232, 232, 236};
constexpr Rgb kRobotGrey{128, 128, 134};
constexpr Rgb kRobotDark{52, 52, 60};
constexpr Rgb kEyeBlue{70, 140, 225};

// Horizon: the bottom of the hall, slightly tilted like a camera that is not level.
inline int64_t horizon_y(int64_t x) { return V(96) - x * 12 / 640; }

// Line half-width grows towards the bottom (nearer to the camera).
inline int64_t line_half_width(int64_t y) { return V(2) + y / 64; }

Rgb hall(Pt p, uint32_t px, uint32_t py) {
  // Dark wall panels, a darker advertising board just above the carpet, a lit band at the top.
  const int64_t hy = horizon_y(p.x);
  Rgb c{72, 66, 62};
  if ((p.x / V(80)) & 1) c = {62, 60, 58};
  if (p.y < V(22)) c = {96, 94, 90};
  if (p.y > hy - V(14)) c = {34, 34, 40};
  const int n = noise(px, py, 1, 5);
  return {c.r + n, c.g + n, c.b + n};
}

Rgb carpet(Pt p, uint32_t px, uint32_t py) {
  // Slightly brighter towards the camera, with fine luma noise, a little green-channel noise
  // and a coarse blotch pattern (8 x 8 pixel cells) so that edge detectors find texture.
  const int grad = static_cast<int>((p.y - V(96)) * 14 / V(384));
  const int n = noise(px, py, 2, 7) + noise(px >> 3, py >> 3, 3, 3);
  const int ng = noise(px, py, 4, 3);
  return {kField.r + grad / 2 + n, kField.g + grad + n + ng, kField.b + grad / 2 + n};
}

bool on_field_line(Pt p) {
  const int64_t hw = line_half_width(p.y);
  // Touch line across the picture, along the horizon's tilt.
  if (near_segment(p, {V(-20), V(148)}, {V(660), V(136)}, hw)) return true;
  // Halfway line, slanted by perspective.
  if (near_segment(p, {V(300), V(142)}, {V(262), V(500)}, hw)) return true;
  // Centre circle seen from the side: an elliptic ring.
  const Pt cc{V(292), V(300)};
  const int64_t a = V(230), b = V(95);
  if (in_ellipse(p, cc, a + hw, b + hw) && !in_ellipse(p, cc, a - hw, b - hw)) return true;
  // Centre mark.
  return in_disc(p, cc, V(7));
}

// The ball, centre (130, 420), radius 40: per pixel the direction q = (X, Y, Z) / 2^14 of the
// visible sphere point (camera axes: x right, y down, z forward, so the visible cap has Z < 0),
// black or white by kBallEdgeNormal, darker towards its bottom. Returns false off the ball.
bool ball(Pt p, Rgb* out) {
  const Pt c{V(130), V(420)};
  const int64_t r = V(40);
  if (!in_disc(p, c, r)) return false;
  const int64_t x = (p.x - c.x) * 16384 / r, y = (p.y - c.y) * 16384 / r;
  const int64_t rest = (int64_t{1} << 28) - x * x - y * y;
  const int64_t z = -isqrt(rest > 0 ? rest : 0);
  bool black = false;
  for (const auto& pentagon : kBallEdgeNormal) {
    bool inside = true;
    for (const auto& n : pentagon) inside = inside && n[0] * x + n[1] * y + n[2] * z >= 0;
    black = black || inside;
  }
  const int shade = 256 - static_cast<int>(96 * (p.y - (c.y - r)) / (2 * r));  // 1.0 ... 0.63
  *out = scale(black ? kBlack : Rgb{242, 242, 242}, shade);
  return true;
}

// The robot (a rough NAO from the front): white shells, grey joints, a dark face band with blue
// eyes. Returns false when p is not on the robot.
bool robot(Pt p, Rgb* out) {
  if (p.x < V(440) || p.x > V(604) || p.y < V(168) || p.y > V(436)) return false;
  const Rgb* c = nullptr;
  // Later parts are drawn over earlier ones.
  if (in_rounded_rect_v(p, 480, 318, 512, 425, 10) ||
      in_rounded_rect_v(p, 530, 318, 562, 425, 10) || in_rounded_rect_v(p, 472, 408, 518, 434, 9) ||
      in_rounded_rect_v(p, 524, 408, 570, 434, 9))
    c = &kRobotWhite;  // legs and feet
  if (in_disc(p, {V(496), V(362)}, V(11)) || in_disc(p, {V(546), V(362)}, V(11)))
    c = &kRobotGrey;                                                 // knees
  if (in_rounded_rect_v(p, 478, 298, 564, 332, 9)) c = &kRobotGrey;  // hips
  if (in_rounded_rect_v(p, 446, 232, 474, 322, 11) || in_rounded_rect_v(p, 568, 232, 596, 322, 11))
    c = &kRobotWhite;                                                  // arms
  if (in_rounded_rect_v(p, 468, 224, 574, 310, 18)) c = &kRobotWhite;  // torso
  if (in_disc(p, {V(460), V(240)}, V(13)) || in_disc(p, {V(582), V(240)}, V(13)))
    c = &kRobotGrey;                                                 // shoulders
  if (in_disc(p, {V(521), V(252)}, V(7))) c = &kRobotDark;           // chest button
  if (in_rounded_rect_v(p, 512, 214, 530, 230, 4)) c = &kRobotGrey;  // neck
  if (in_disc(p, {V(489), V(198)}, V(9)) || in_disc(p, {V(553), V(198)}, V(9)))
    c = &kRobotGrey;                                                   // ears
  if (in_rounded_rect_v(p, 490, 170, 552, 224, 18)) c = &kRobotWhite;  // head
  if (in_rounded_rect_v(p, 497, 188, 545, 206, 6)) c = &kRobotDark;    // face band
  if (in_disc(p, {V(510), V(197)}, V(5)) || in_disc(p, {V(532), V(197)}, V(5))) c = &kEyeBlue;
  if (!c) return false;
  const int shade = 256 - static_cast<int>(36 * (p.y - V(168)) / V(268));  // 1.0 ... 0.86
  *out = scale(*c, shade);
  return true;
}

// A goal post at the left: white, from the hall down to the touch line.
bool goal_post(Pt p) { return in_rounded_rect_v(p, 18, 18, 30, 150, 3); }

// Soft shadows below the ball and the robot darken the carpet.
int shadow_factor(Pt p) {
  if (in_ellipse(p, {V(138), V(458)}, V(46), V(11))) return 150;
  if (in_ellipse(p, {V(522), V(434)}, V(74), V(12))) return 170;
  return 256;
}

Rgb pixel_rgb(uint32_t px, uint32_t py, int64_t width, int64_t height) {
  const Pt p{(2 * static_cast<int64_t>(px) + 1) * (640 * kUnit / 2) / width,
             (2 * static_cast<int64_t>(py) + 1) * (480 * kUnit / 2) / height};
  Rgb c;
  if (robot(p, &c) || ball(p, &c)) {
    // drawn
  } else if (goal_post(p)) {
    c = scale(kLine, 250 - static_cast<int>(p.y / V(8)));
  } else if (p.y < horizon_y(p.x)) {
    c = hall(p, px, py);
  } else {
    if (on_field_line(p)) {
      const int n = noise(px, py, 5, 6);
      c = {kLine.r + n, kLine.g + n, kLine.b + n};
    } else {
      c = carpet(p, px, py);
    }
    c = scale(c, shadow_factor(p));
  }
  return {clamp255(c.r), clamp255(c.g), clamp255(c.b)};
}

// Full-range BT.601 (JFIF), libjpeg's 16-bit fixed point; both numerators of U, V are >= 0.
inline uint8_t luma(Rgb c) {
  return static_cast<uint8_t>((19595 * c.r + 38470 * c.g + 7471 * c.b + 32768) >> 16);
}

inline uint8_t chroma(int32_t numerator) {
  const int32_t v = numerator >> 17;
  return static_cast<uint8_t>(v > 255 ? 255 : v);
}

}  // namespace
}  // namespace rvk

extern "C" {

RVK_API int32_t rvk_render_demo_frame(int32_t width, int32_t height, uint8_t* dst,
                                      int64_t dst_stride) {
  using namespace rvk;
  detail_begin("rvk_render_demo_frame");
  if (!dst) return fail(RVK_ERR_NULL_POINTER, "dst is NULL");
  if (width < 16 || height < 16)
    return fail(RVK_ERR_BAD_SIZE, "width = %d, height = %d, allowed: both >= 16", width, height);
  int32_t st = check_even_width(width);
  if (st != RVK_OK) return st;
  if ((st = check_plane_named({dst, dst_stride, width, height, 2}, "dst")) != RVK_OK) return st;

  for (int32_t y = 0; y < height; ++y) {
    uint8_t* row = dst + static_cast<int64_t>(y) * dst_stride;
    for (int32_t x = 0; x < width; x += 2) {
      const Rgb a = pixel_rgb(static_cast<uint32_t>(x), static_cast<uint32_t>(y), width, height);
      const Rgb b =
          pixel_rgb(static_cast<uint32_t>(x + 1), static_cast<uint32_t>(y), width, height);
      const int32_t rs = a.r + b.r, gs = a.g + b.g, bs = a.b + b.b;
      row[2 * x + 0] = luma(a);
      row[2 * x + 1] = chroma(-11059 * rs - 21709 * gs + 32768 * bs + (128 << 17) + (1 << 16));
      row[2 * x + 2] = luma(b);
      row[2 * x + 3] = chroma(32768 * rs - 27439 * gs - 5329 * bs + (128 << 17) + (1 << 16));
    }
  }
  return RVK_OK;
}

}  // extern "C"
