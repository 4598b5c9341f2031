// SPEC §7 contour construction and scalar helpers (baseline only): the cosine table, the circle
// contour C(r), D, the refinement step and the camera-model contour.
#include "kernels/common/ball_fit.h"

#include <cmath>

#include "kernels/common/ball_fit_camera.h"

namespace rvk {
namespace fit_math {

// The SPEC's literal integers for j = 0 ... 16, then the signs of cosine.
const int16_t kCos64[64] = {
    16384,  16305,  16069,  15679,  15137,  14449,  13623,  12665,  11585,  10394,  9102,
    7723,   6270,   4756,   3196,   1606,   0,      -1606,  -3196,  -4756,  -6270,  -7723,
    -9102,  -10394, -11585, -12665, -13623, -14449, -15137, -15679, -16069, -16305, -16384,
    -16305, -16069, -15679, -15137, -14449, -13623, -12665, -11585, -10394, -9102,  -7723,
    -6270,  -4756,  -3196,  -1606,  0,      1606,   3196,   4756,   6270,   7723,   9102,
    10394,  11585,  12665,  13623,  14449,  15137,  15679,  16069,  16305};

namespace {
int32_t cos64(int j) { return kCos64[j & 63]; }
int32_t sin64(int j) { return kCos64[(j + 48) & 63]; }
}  // namespace

int32_t circle_contour(int32_t r, FitPoint* pts) {
  const int32_t K = circle_points(r);
  for (int32_t k = 0; k < K; ++k) {
    const int j = k * 64 / K;
    const int64_t c = cos64(j), s = sin64(j);
    pts[k].ox = static_cast<int16_t>(rnd14(r * c));
    pts[k].oy = static_cast<int16_t>(rnd14(r * s));
    pts[k].nx = static_cast<int8_t>(rnd14(90 * c));
    pts[k].ny = static_cast<int8_t>(rnd14(90 * s));
  }
  return K;
}

int64_t contour_d(const FitPoint* pts, int32_t K) {
  int64_t d = 0;
  for (int32_t k = 0; k < K; ++k)
    d += (static_cast<int32_t>(pts[k].nx) * pts[k].nx +
          static_cast<int32_t>(pts[k].ny) * pts[k].ny) /
         4;
  return d;
}

int32_t refine_delta(int32_t qm, int32_t q0, int32_t qp) {
  const int64_t den = static_cast<int64_t>(qm) - 2 * static_cast<int64_t>(q0) + qp;
  if (den >= 0) return 0;
  // delta = round(N / M), N = 8 (qp - qm) (= -8 (qm - qp)), M = -den > 0; halves away from 0.
  const int64_t N = 8 * (static_cast<int64_t>(qp) - qm), M = -den;
  const int64_t a = N < 0 ? -N : N;
  int64_t d = (2 * a + M) / (2 * M);
  if (N < 0) d = -d;
  return static_cast<int32_t>(d < -8 ? -8 : (d > 8 ? 8 : d));
}

}  // namespace fit_math

namespace fit_camera {
namespace {

int32_t cos64(int j) { return fit_math::kCos64[j & 63]; }
int32_t sin64(int j) { return fit_math::kCos64[(j + 48) & 63]; }

inline double round_away(double v) { return v < 0 ? -std::floor(-v + 0.5) : std::floor(v + 0.5); }

}  // namespace

int32_t setup(const rvk_camera& cam, const double P[3], double rho, Setup* out) {
  if (!(P[2] > rho)) return RVK_ERR_BAD_PARAM;  // the whole ball in front of the camera
  out->P[0] = P[0];
  out->P[1] = P[1];
  out->P[2] = P[2];
  out->rho = rho;
  const double L2 = P[0] * P[0] + P[1] * P[1] + P[2] * P[2];
  out->rho_img = cam.fx * rho / std::sqrt(L2 - rho * rho);
  const double X = std::floor((cam.fx * (P[0] / P[2]) + cam.cx) + 0.5);
  const double Y = std::floor((cam.fy * (P[1] / P[2]) + cam.cy) + 0.5);
  if (!(std::fabs(X) <= fit_math::kMaxCoord && std::fabs(Y) <= fit_math::kMaxCoord))
    return RVK_ERR_BAD_PARAM;
  out->x0 = static_cast<int32_t>(X);
  out->y0 = static_cast<int32_t>(Y);
  return RVK_OK;
}

int32_t contour(const rvk_camera& cam, const Setup& su, int32_t s, FitPoint* pts) {
  using namespace fit_math;
  const double lam = 1.0 + s / su.rho_img;
  const double P[3] = {su.P[0] * lam, su.P[1] * lam, su.P[2] * lam};
  if (!(P[2] > su.rho)) return -1;
  const double L2 = P[0] * P[0] + P[1] * P[1] + P[2] * P[2];
  const double rho2 = su.rho * su.rho;
  const double f = 1.0 - rho2 / L2;
  const double C[3] = {P[0] * f, P[1] * f, P[2] * f};
  const double a = su.rho * std::sqrt(f);
  // Basis of the rim plane: u = camera x made orthogonal to P (Gram-Schmidt), v = P^ x u.
  const double L = std::sqrt(L2);
  const double p[3] = {P[0] / L, P[1] / L, P[2] / L};
  double u[3] = {1.0 - p[0] * p[0], 0.0 - p[0] * p[1], 0.0 - p[0] * p[2]};
  const double un = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  u[0] = u[0] / un;
  u[1] = u[1] / un;
  u[2] = u[2] / un;
  const double v[3] = {p[1] * u[2] - p[2] * u[1], p[2] * u[0] - p[0] * u[2],
                       p[0] * u[1] - p[1] * u[0]};
  // Image radius of this step (the on-axis formula), and K from it as for C(r).
  const double rimg = cam.fx * su.rho / std::sqrt(L2 - rho2);
  const double rr = std::floor(rimg + 0.5);
  if (!(rr >= kMinRadius && rr <= kMaxRadius)) return -1;
  const int32_t K = circle_points(static_cast<int32_t>(rr));
  auto project = [&](int k, double* x, double* y) {
    const int j = ((k % K + K) % K) * 64 / K;
    const double t = cos64(j), sn = sin64(j);
    double Q[3];
    for (int i = 0; i < 3; ++i) Q[i] = C[i] + a * (t * u[i] + sn * v[i]) / 16384.0;
    *x = cam.fx * (Q[0] / Q[2]) + cam.cx;
    *y = cam.fy * (Q[1] / Q[2]) + cam.cy;
  };
  const double pcx = cam.fx * (su.P[0] / su.P[2]) + cam.cx;
  const double pcy = cam.fy * (su.P[1] / su.P[2]) + cam.cy;
  for (int32_t k = 0; k < K; ++k) {
    double x, y, xm, ym, xp, yp;
    project(k, &x, &y);
    project(k - 1, &xm, &ym);
    project(k + 1, &xp, &yp);
    const double dx = xp - xm, dy = yp - ym;
    double nx = dy, ny = -dx;
    if (nx * (x - pcx) + ny * (y - pcy) < 0) {
      nx = -nx;
      ny = -ny;
    }
    const double len = std::sqrt(nx * nx + ny * ny);
    if (!(len > 0)) return -1;
    const double ox = std::floor((x - su.x0) + 0.5), oy = std::floor((y - su.y0) + 0.5);
    if (!(std::fabs(ox) <= kMaxOffset && std::fabs(oy) <= kMaxOffset)) return -1;
    pts[k].ox = static_cast<int16_t>(ox);
    pts[k].oy = static_cast<int16_t>(oy);
    pts[k].nx = static_cast<int8_t>(round_away(90.0 * nx / len));
    pts[k].ny = static_cast<int8_t>(round_away(90.0 * ny / len));
  }
  return K;
}

}  // namespace fit_camera
}  // namespace rvk
