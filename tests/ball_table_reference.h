// The straightforward double-precision ball-table generator of SPEC §5, written independently
// of the library for tests and benchmarks: build M = Rx(a)·Ry(b)·Rz(c) per grid rotation,
// rotate every sample, look it up on the surface, insert the pattern. Plus a libpng loader for
// the ball texture. Header-only; needs RVK_WITH_PNG for the loader.
#ifndef RVK_TESTS_BALL_TABLE_REFERENCE_H
#define RVK_TESTS_BALL_TABLE_REFERENCE_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <cstdint>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#ifdef RVK_WITH_PNG
#include <png.h>
#endif

namespace ball_ref {

// SPEC §5 table, typed in again (not taken from the library).
static const double kS[20][3] = {
    {0, -0.7071067811865476, -0.7071067811865476},
    {0.30290544652768625, -0.6738873386790492, -0.6738873386790492},
    {0.5773502691896258, -0.5773502691896258, -0.5773502691896258},
    {-0.30290544652768625, -0.6738873386790492, -0.6738873386790492},
    {-0.5773502691896258, -0.5773502691896258, -0.5773502691896258},
    {0.7071067811865476, 0, -0.7071067811865476},
    {0.6738873386790492, 0.30290544652768625, -0.6738873386790492},
    {0.6738873386790492, -0.30290544652768625, -0.6738873386790492},
    {-0.7071067811865476, 0, -0.7071067811865476},
    {-0.6738873386790492, 0.30290544652768625, -0.6738873386790492},
    {-0.6738873386790492, -0.30290544652768625, -0.6738873386790492},
    {0, -0.38268343236508984, -0.9238795325112867},
    {0.32505758367186816, -0.32505758367186816, -0.8880738339771151},
    {0, 0, -1.0},
    {-0.32505758367186816, -0.32505758367186816, -0.8880738339771151},
    {0.38268343236508984, 0, -0.9238795325112867},
    {0.32505758367186816, 0.32505758367186816, -0.8880738339771151},
    {0, 0.38268343236508984, -0.9238795325112867},
    {-0.32505758367186816, 0.32505758367186816, -0.8880738339771151},
    {-0.38268343236508984, 0, -0.9238795325112867},
};

// A binarised texture: white[row * w + col] is 1 iff the byte >= 128.
struct Texture {
  int w = 0, h = 0;
  std::vector<uint8_t> gray;   // w * h bytes (the R channel of the PNG)
  std::vector<uint8_t> white;  // w * h flags
};

#ifdef RVK_WITH_PNG
// Reads a PNG, takes the red channel (the ball texture is pure black and white, R = G = B).
inline bool load_png_red(const std::string& path, Texture* t) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) return false;
  img.format = PNG_FORMAT_RGB;
  std::vector<uint8_t> rgb(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, rgb.data(), 0, nullptr)) return false;
  t->w = static_cast<int>(img.width);
  t->h = static_cast<int>(img.height);
  t->gray.resize(static_cast<size_t>(t->w) * t->h);
  t->white.resize(t->gray.size());
  for (size_t i = 0; i < t->gray.size(); ++i) {
    t->gray[i] = rgb[3 * i];
    t->white[i] = rgb[3 * i] >= 128;
  }
  return true;
}
#endif

inline void mat_mul(const double A[3][3], const double B[3][3], double C[3][3]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) C[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
}

inline double rad(double deg) { return deg * M_PI / 180.0; }

// M = Rx(a)·Ry(b)·Rz(c), angles in degrees.
inline void rotation(double a_deg, double b_deg, double c_deg, double M[3][3]) {
  const double a = rad(a_deg), b = rad(b_deg), c = rad(c_deg);
  const double Rx[3][3] = {
      {1, 0, 0}, {0, std::cos(a), -std::sin(a)}, {0, std::sin(a), std::cos(a)}};
  const double Ry[3][3] = {
      {std::cos(b), 0, std::sin(b)}, {0, 1, 0}, {-std::sin(b), 0, std::cos(b)}};
  const double Rz[3][3] = {
      {std::cos(c), -std::sin(c), 0}, {std::sin(c), std::cos(c), 0}, {0, 0, 1}};
  double RxRy[3][3];
  mat_mul(Rx, Ry, RxRy);
  mat_mul(RxRy, Rz, M);
}

// SPEC §5 texture rule, literally: lon = atan2(x, z); rotate p by -lon about y; lat = ...
inline bool texture_white(const Texture& t, double x, double y, double z) {
  const double lon = std::atan2(x, z);
  const double th = -lon;  // Ry(th) = [[cos, 0, sin], [0, 1, 0], [-sin, 0, cos]]
  const double pz = -std::sin(th) * x + std::cos(th) * z;
  const double lat = std::atan2(y, pz) + M_PI / 2;
  int col = static_cast<int>((lon + M_PI) * t.w / (2 * M_PI)) % t.w;
  int row = static_cast<int>(lat * t.h / M_PI) % t.h;
  if (col < 0) col += t.w;
  if (row < 0) row += t.h;
  return t.white[static_cast<size_t>(row) * t.w + col] != 0;
}

// The procedural truncated icosahedron of SPEC §5: 12 pentagons, each given by 5 inward
// great-circle normals.
struct Procedural {
  double centre[12][3];
  double normal[12][5][3];
  Procedural() {
    const double phi = (1 + std::sqrt(5.0)) / 2;
    double v[12][3];
    int n = 0;
    for (int s1 = -1; s1 <= 1; s1 += 2)
      for (int s2 = -1; s2 <= 1; s2 += 2) {
        const double a = s1, b = s2 * phi;
        const double cyc[3][3] = {{0, a, b}, {a, b, 0}, {b, 0, a}};
        for (auto& q : cyc) {
          v[n][0] = q[0], v[n][1] = q[1], v[n][2] = q[2];
          ++n;
        }
      }
    for (int i = 0; i < 12; ++i) {
      const double len = std::sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
      double c[3] = {v[i][0] / len, v[i][1] / len, v[i][2] / len};
      for (int k = 0; k < 3; ++k) centre[i][k] = c[k];
      // Neighbours: the five other vertices at distance 2 (unnormalised).
      std::vector<std::array<double, 3>> corners;
      for (int j = 0; j < 12; ++j) {
        const double dx = v[j][0] - v[i][0], dy = v[j][1] - v[i][1], dz = v[j][2] - v[i][2];
        if (j == i || std::fabs(dx * dx + dy * dy + dz * dz - 4) > 1e-9) continue;
        double q[3] = {2 * v[i][0] + v[j][0], 2 * v[i][1] + v[j][1], 2 * v[i][2] + v[j][2]};
        const double l = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
        corners.push_back({q[0] / l, q[1] / l, q[2] / l});
      }
      // Order the corners by angle around c: basis u, w of c's tangent plane.
      double u[3] = {corners[0][0], corners[0][1], corners[0][2]};
      const double d = u[0] * c[0] + u[1] * c[1] + u[2] * c[2];
      for (int k = 0; k < 3; ++k) u[k] -= d * c[k];
      const double w[3] = {c[1] * u[2] - c[2] * u[1], c[2] * u[0] - c[0] * u[2],
                           c[0] * u[1] - c[1] * u[0]};
      std::sort(corners.begin(), corners.end(),
                [&](const std::array<double, 3>& p, const std::array<double, 3>& q) {
                  return std::atan2(p[0] * w[0] + p[1] * w[1] + p[2] * w[2],
                                    p[0] * u[0] + p[1] * u[1] + p[2] * u[2]) <
                         std::atan2(q[0] * w[0] + q[1] * w[1] + q[2] * w[2],
                                    q[0] * u[0] + q[1] * u[1] + q[2] * u[2]);
                });
      for (int e = 0; e < 5; ++e) {
        const auto& p = corners[e];
        const auto& q = corners[(e + 1) % 5];
        double nrm[3] = {p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2],
                         p[0] * q[1] - p[1] * q[0]};
        if (nrm[0] * c[0] + nrm[1] * c[1] + nrm[2] * c[2] < 0)
          for (double& x : nrm) x = -x;
        for (int k = 0; k < 3; ++k) normal[i][e][k] = nrm[k];
      }
    }
  }
  // Black iff strictly inside one pentagon. margin > 0 makes it report "unsure" (-1) when a
  // dot product is within margin of 0 (for comparing with another implementation).
  int black(double x, double y, double z, double margin = 0) const {
    bool unsure = false;
    for (int i = 0; i < 12; ++i) {
      bool inside = true, near = false;
      for (int e = 0; e < 5; ++e) {
        const double* nv = normal[i][e];
        const double d = nv[0] * x + nv[1] * y + nv[2] * z;
        if (std::fabs(d) <= margin) near = true;
        if (!(d > 0)) inside = false;
      }
      if (inside && !near) return 1;
      if (near) {
        bool others_pos = true;  // on the edge of this pentagon only matters if the rest agree
        for (int e = 0; e < 5; ++e) {
          const double* nv = normal[i][e];
          if (nv[0] * x + nv[1] * y + nv[2] * z < -margin) others_pos = false;
        }
        if (others_pos) unsure = true;
      }
    }
    return unsure ? -1 : 0;
  }
};

// Grid values per SPEC/rvk: n = floor((max - min) / step + 1e-9) + 1, v_i = min + i * step.
inline std::vector<double> axis(double mn, double mx, double step) {
  const long n = static_cast<long>(std::floor((mx - mn) / step + 1e-9)) + 1;
  std::vector<double> v;
  for (long i = 0; i < n; ++i) v.push_back(mn + static_cast<double>(i) * step);
  return v;
}

struct Grid {
  std::vector<double> a, b, c;
  std::vector<std::pair<double, double>> blur;  // (da, db) pairs
};

// Pattern of rotation (a, b, c) on a surface given by white(x, y, z).
template <class White>
uint32_t pattern(double a, double b, double c, const White& white) {
  double M[3][3];
  rotation(a, b, c, M);
  uint32_t bits = 0;
  for (int i = 0; i < 20; ++i) {
    const double* s = kS[i];
    const double x = M[0][0] * s[0] + M[0][1] * s[1] + M[0][2] * s[2];
    const double y = M[1][0] * s[0] + M[1][1] * s[1] + M[1][2] * s[2];
    const double z = M[2][0] * s[0] + M[2][1] * s[1] + M[2][2] * s[2];
    bits = (bits << 1) | (white(x, y, z) ? 1u : 0u);
  }
  return bits;
}

// The whole generator; returns the set as 2^20 flags. `threads` splits the a axis (the
// result does not depend on it; 1 = the straightforward single-threaded loop).
template <class White>
std::vector<uint8_t> generate(const Grid& g, const White& white, int threads = 1) {
  std::vector<std::vector<uint8_t>> sets(threads, std::vector<uint8_t>(1u << 20, 0));
  auto work = [&](int t) {
    std::vector<uint8_t>& set = sets[t];
    for (size_t ia = t; ia < g.a.size(); ia += threads)
      for (double b : g.b)
        for (double c : g.c) {
          const double a = g.a[ia];
          const uint32_t P = pattern(a, b, c, white);
          if (g.blur.empty()) {
            set[P] = 1;
            continue;
          }
          for (const auto& d : g.blur) {
            const uint32_t N = pattern(a + d.first, b + d.second, c, white);
            set[P & N] = 1;
            set[P | N] = 1;
          }
        }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (auto& th : pool) th.join();
  for (int t = 1; t < threads; ++t)
    for (size_t i = 0; i < sets[0].size(); ++i) sets[0][i] |= sets[t][i];
  return sets[0];
}

inline uint32_t count(const std::vector<uint8_t>& set) {
  uint32_t n = 0;
  for (uint8_t v : set) n += v;
  return n;
}

}  // namespace ball_ref

#endif
