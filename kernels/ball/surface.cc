// Ball surfaces: the procedural truncated icosahedron (built with Eigen) and the exact texture
// rule.
#include "kernels/ball/surface.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace rvk {
namespace ball {

bool texture_white_exact(const TextureSurface& t, double x, double y, double z) {
  const double lon = std::atan2(x, z);
  const double pz = std::sin(lon) * x + std::cos(lon) * z;
  const double lat = std::atan2(y, pz) + M_PI / 2;
  // lon + π >= 0 and lat may be a hair below 0: int() truncates towards 0 (as B-Human's cast).
  int32_t col = static_cast<int32_t>((lon + M_PI) * t.width / (2 * M_PI)) % t.width;
  int32_t row = static_cast<int32_t>(lat * t.height / M_PI) % t.height;
  if (col < 0) col += t.width;
  if (row < 0) row += t.height;
  return t.white[static_cast<size_t>(row) * static_cast<size_t>(t.width) +
                 static_cast<size_t>(col)] != 0;
}

namespace {

ProceduralSurface build_procedural() {
  using V = Eigen::Vector3d;
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  // Vertices (0, ±1, ±φ), (±1, ±φ, 0), (±φ, 0, ±1), listed so that 2j+1 is the antipode of 2j.
  const V v[12] = {V(0, 1, phi), V(0, -1, -phi), V(0, -1, phi), V(0, 1, -phi),
                   V(1, phi, 0), V(-1, -phi, 0), V(1, -phi, 0), V(-1, phi, 0),
                   V(phi, 0, 1), V(-phi, 0, -1), V(phi, 0, -1), V(-phi, 0, 1)};
  ProceduralSurface s{};
  for (int k = 0; k < 12; ++k) {
    const V c = v[k].normalized();
    std::vector<V> corners;
    for (int j = 0; j < 12; ++j)
      if (j != k && std::fabs((v[j] - v[k]).squaredNorm() - 4.0) < 1e-9)
        corners.push_back((2.0 * v[k] + v[j]).normalized());
    // Angular order around c in its tangent plane.
    const V u = (corners[0] - corners[0].dot(c) * c).normalized();
    const V w = c.cross(u);
    std::sort(corners.begin(), corners.end(), [&](const V& p, const V& q) {
      return std::atan2(p.dot(w), p.dot(u)) < std::atan2(q.dot(w), q.dot(u));
    });
    for (int i = 0; i < 3; ++i) s.centre[k][i] = c[i];
    for (int e = 0; e < 5; ++e) {
      V n = corners[e].cross(corners[(e + 1) % 5]);
      if (n.dot(c) < 0) n = -n;
      for (int i = 0; i < 3; ++i) s.normal[k][e][i] = n[i];
    }
  }
  return s;
}

inline bool inside(const ProceduralSurface& s, int k, double x, double y, double z) {
  for (int e = 0; e < 5; ++e) {
    const double* n = s.normal[k][e];
    if (!(n[0] * x + n[1] * y + n[2] * z > 0)) return false;
  }
  return true;
}

}  // namespace

const ProceduralSurface& procedural_surface() {
  static const ProceduralSurface s = build_procedural();
  return s;
}

bool procedural_white_exact(const ProceduralSurface& s, double x, double y, double z) {
  for (int k = 0; k < 12; ++k)
    if (inside(s, k, x, y, z)) return false;
  return true;
}

bool procedural_white_fast(const ProceduralSurface& s, double x, double y, double z) {
  int best = 0;
  double best_d = -1e300;
  for (int j = 0; j < 6; ++j) {
    const double* c = s.centre[2 * j];
    const double d = c[0] * x + c[1] * y + c[2] * z;
    if (std::fabs(d) > best_d) {
      best_d = std::fabs(d);
      best = d >= 0 ? 2 * j : 2 * j + 1;
    }
  }
  return !inside(s, best, x, y, z);
}

}  // namespace ball
}  // namespace rvk
