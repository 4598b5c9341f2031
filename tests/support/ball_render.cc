#include "tests/support/ball_render.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace rvk_test {
namespace {

struct V3 {
  double x, y, z;
};
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
V3 unit(V3 a) { return (1.0 / std::sqrt(dot(a, a))) * a; }

// The 12 pentagons: centre direction and the 5 inward edge-plane normals.
struct Pentagon {
  V3 centre;
  V3 edge[5];
};

std::vector<Pentagon> make_pentagons() {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<V3> v;
  for (int s1 : {-1, 1})
    for (int s2 : {-1, 1}) {
      v.push_back({0, double(s1), s2 * phi});
      v.push_back({double(s1), s2 * phi, 0});
      v.push_back({s1 * phi, 0, double(s2)});
    }
  std::vector<Pentagon> out;
  for (const V3& c : v) {
    // Neighbours: the five vertices at distance 2 (edge length of this icosahedron).
    std::vector<V3> corners;
    for (const V3& n : v) {
      const V3 d{n.x - c.x, n.y - c.y, n.z - c.z};
      if (std::fabs(dot(d, d) - 4.0) < 1e-9) corners.push_back(unit(2.0 * c + n));
    }
    // Order the corners by angle around c.
    const V3 cu = unit(c);
    const V3 e1 = unit(cross(cu, std::fabs(cu.x) < 0.9 ? V3{1, 0, 0} : V3{0, 1, 0}));
    const V3 e2 = cross(cu, e1);
    std::sort(corners.begin(), corners.end(), [&](V3 a, V3 b) {
      return std::atan2(dot(a, e2), dot(a, e1)) < std::atan2(dot(b, e2), dot(b, e1));
    });
    Pentagon p;
    p.centre = cu;
    for (int j = 0; j < 5; ++j) {
      V3 n = cross(corners[j], corners[(j + 1) % 5]);
      if (dot(n, cu) < 0) n = -1.0 * n;
      p.edge[j] = n;
    }
    out.push_back(p);
  }
  return out;
}

const std::vector<Pentagon>& pentagons() {
  static const std::vector<Pentagon> p = make_pentagons();
  return p;
}

}  // namespace

bool procedural_ball_black(const double p[3]) {
  const V3 q{p[0], p[1], p[2]};
  for (const Pentagon& pg : pentagons()) {
    if (dot(q, pg.centre) < 0.5) continue;  // pentagons span < 30 degrees
    bool inside = true;
    for (const V3& e : pg.edge) inside = inside && dot(q, e) > 0;
    if (inside) return true;
  }
  return false;
}

void rotation_xyz(double a, double b, double c, double m[9]) {
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
  const double cc = std::cos(c), sc = std::sin(c);
  const double X[9] = {1, 0, 0, 0, ca, -sa, 0, sa, ca};
  const double Y[9] = {cb, 0, sb, 0, 1, 0, -sb, 0, cb};
  const double Z[9] = {cc, -sc, 0, sc, cc, 0, 0, 0, 1};
  double XY[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      XY[3 * i + j] = 0;
      for (int k = 0; k < 3; ++k) XY[3 * i + j] += X[3 * i + k] * Y[3 * k + j];
    }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      m[3 * i + j] = 0;
      for (int k = 0; k < 3; ++k) m[3 * i + j] += XY[3 * i + k] * Z[3 * k + j];
    }
}

void render_ball(uint8_t* gray, int64_t stride, int32_t width, int32_t height,
                 const BallRenderParams& p) {
  std::mt19937 rng(p.seed);
  std::normal_distribution<double> noise(0.0, p.noise_sigma > 0 ? p.noise_sigma : 1.0);
  const int ss = std::max(1, p.supersample);
  const int x0 = std::max(0, static_cast<int>(std::floor(p.cx - p.radius - 1)));
  const int x1 = std::min(width - 1, static_cast<int>(std::ceil(p.cx + p.radius + 1)));
  const int y0 = std::max(0, static_cast<int>(std::floor(p.cy - p.radius - 1)));
  const int y1 = std::min(height - 1, static_cast<int>(std::ceil(p.cy + p.radius + 1)));
  const double* M = p.rot;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      uint8_t& px = gray[static_cast<int64_t>(y) * stride + x];
      double sum = 0;
      int covered = 0;
      for (int j = 0; j < ss; ++j)
        for (int i = 0; i < ss; ++i) {
          const double u = (x - 0.5 + (i + 0.5) / ss - p.cx) / p.radius;
          const double v = (y - 0.5 + (j + 0.5) / ss - p.cy) / p.radius;
          const double rr = u * u + v * v;
          if (rr >= 1.0) continue;
          const double q[3] = {u, v, -std::sqrt(1.0 - rr)};
          const double m[3] = {M[0] * q[0] + M[1] * q[1] + M[2] * q[2],
                               M[3] * q[0] + M[4] * q[1] + M[5] * q[2],
                               M[6] * q[0] + M[7] * q[1] + M[8] * q[2]};
          const double level = procedural_ball_black(m) ? p.black : p.white;
          const double height_over_centre = -v;  // 1 top, -1 bottom
          const double gain = 1.0 - (1.0 - p.bottom_gain) * (1.0 - height_over_centre) / 2.0;
          sum += level * gain;
          ++covered;
        }
      if (covered == 0) continue;
      double value = (sum + (ss * ss - covered) * px) / (ss * ss);
      if (p.noise_sigma > 0) value += noise(rng);
      px = static_cast<uint8_t>(std::clamp(std::lround(value), 0L, 255L));
    }
}

}  // namespace rvk_test
