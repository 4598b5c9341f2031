// SPEC §7 contour fit: an independent restatement of the SPEC (written from SPEC.md, not from
// the kernel: its own cosine table from std::cos, its own rounding, a brute-force search with the
// tie rule spelled out, the refinement's rounding by exhaustive nearest-integer search) compared
// with rvk_ball_fit / rvk_contour_fit on every ISA, on random and structured CNS content,
// random windows, radius ranges, image sizes and centres at and beyond the image edges; and
// every SIMD ISA against portable on planes whose rows end at (or start after) an inaccessible
// page.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "kernels/common/ball_fit.h"
#include "rvk/rvk.h"
#include "tests/support/isa.h"
#include "tests/support/page_buffer.h"

namespace {

// ---- The restatement ----------------------------------------------------------------------

struct P4 {
  int ox, oy, nx, ny;
};

// sign(a) * floor(|a| / 16384 + 1/2), as an exact integer division.
long long rnd_ref(long long a) {
  const long long m = a < 0 ? -a : a;
  const long long q = (2 * m + 16384) / 32768;
  return a < 0 ? -q : q;
}

long long T_ref(int j) {
  const double pi = 3.14159265358979323846;
  return std::llround(16384.0 * std::cos(2.0 * pi * (j % 64) / 64.0));
}

std::vector<P4> circle_ref(int r) {
  const int K = r < 6 ? 16 : (r < 12 ? 32 : 64);
  std::vector<P4> c;
  for (int k = 0; k < K; ++k) {
    const int j = k * 64 / K;
    const long long t = T_ref(j), s = T_ref(j + 48);
    c.push_back({static_cast<int>(rnd_ref(r * t)), static_cast<int>(rnd_ref(r * s)),
                 static_cast<int>(rnd_ref(90 * t)), static_cast<int>(rnd_ref(90 * s))});
  }
  return c;
}

struct Cns {
  int w, h;
  std::vector<uint8_t> px;  // 2 bytes per pixel, tight rows
  int gx(int x, int y) const {
    return x < 0 || y < 0 || x >= w || y >= h ? 0 : px[2 * (static_cast<size_t>(y) * w + x)] - 128;
  }
  int gy(int x, int y) const {
    return x < 0 || y < 0 || x >= w || y >= h ? 0
                                              : px[2 * (static_cast<size_t>(y) * w + x) + 1] - 128;
  }
};

long long Q_ref(const Cns& c, const std::vector<P4>& pts, long long px, long long py) {
  long long R = 0, D = 0;
  for (const P4& p : pts) {
    const long long v =
        static_cast<long long>(c.gx(static_cast<int>(px + p.ox), static_cast<int>(py + p.oy))) *
            p.nx +
        static_cast<long long>(c.gy(static_cast<int>(px + p.ox), static_cast<int>(py + p.oy))) *
            p.ny;
    R += (v * v) / 65536;  // v^2 >= 0: truncation is floor
    D += (static_cast<long long>(p.nx) * p.nx + static_cast<long long>(p.ny) * p.ny) / 4;
  }
  const long long q = 65535 * R / D;
  return q < 65535 ? q : 65535;
}

// The integer d in [-8, 8] nearest to 8 (qm - qp) / den (den < 0), halves away from zero, found
// by trying every integer; 0 unless den < 0.
int delta_ref(long long qm, long long q0, long long qp) {
  const long long den = qm - 2 * q0 + qp;
  if (den >= 0) return 0;
  const long long num = 8 * (qm - qp);  // value num / den
  int best = 0;
  long long best_err = -1;  // |num - d den| * 1 compared over d (den fixed)
  for (int d = -20; d <= 20; ++d) {
    const long long err = std::llabs(num - d * den);
    if (best_err < 0 || err < best_err || (err == best_err && std::abs(d) > std::abs(best))) {
      best = d;
      best_err = err;
    }
  }
  return best < -8 ? -8 : (best > 8 ? 8 : best);
}

struct Fit {
  int x, y, r, x16, y16, r16, q;
};

Fit fit_ref(const Cns& c, int x0, int y0, int S, int rmin, int rmax, std::vector<uint16_t>* grid) {
  Fit b{0, 0, 0, 0, 0, 0, -1};
  for (int r = rmin; r <= rmax; ++r) {
    const std::vector<P4> pts = circle_ref(r);
    for (int dy = -S; dy <= S; ++dy)
      for (int dx = -S; dx <= S; ++dx) {
        const long long q = Q_ref(c, pts, x0 + dx, y0 + dy);
        if (grid) grid->push_back(static_cast<uint16_t>(q));
        // maximum Q; ties: smallest r, then dy, then dx (the loops run in that order)
        const bool better = q > b.q;
        if (better) b = Fit{x0 + dx, y0 + dy, r, 0, 0, 0, static_cast<int>(q)};
      }
  }
  const std::vector<P4> pts = circle_ref(b.r);
  const int dx = delta_ref(Q_ref(c, pts, b.x - 1, b.y), b.q, Q_ref(c, pts, b.x + 1, b.y));
  const int dy = delta_ref(Q_ref(c, pts, b.x, b.y - 1), b.q, Q_ref(c, pts, b.x, b.y + 1));
  int dr = 0;
  if (b.r - 1 >= 2 && b.r + 1 <= 512)
    dr = delta_ref(Q_ref(c, circle_ref(b.r - 1), b.x, b.y), b.q,
                   Q_ref(c, circle_ref(b.r + 1), b.x, b.y));
  b.x16 = 16 * b.x + dx;
  b.y16 = 16 * b.y + dy;
  b.r16 = 16 * b.r + dr;
  return b;
}

// ---- Content ------------------------------------------------------------------------------

// kind 0: random bytes; 1: mostly flat (128) with random pixels; 2: rvk_cns of a rendered
// disc (plus noise) so that Q has a clear peak and the refinement matters.
Cns make_cns(std::mt19937& rng, int w, int h, int kind, double* disc) {
  Cns c{w, h, std::vector<uint8_t>(2 * static_cast<size_t>(w) * h, 128)};
  if (kind == 0) {
    for (auto& b : c.px) b = static_cast<uint8_t>(rng());
  } else if (kind == 1) {
    for (auto& b : c.px) {
      const uint32_t u = static_cast<uint32_t>(rng());
      if (u % 7 == 0) b = static_cast<uint8_t>(u >> 8);
    }
  } else {
    std::uniform_real_distribution<double> ux(0, w), uy(0, h), ur(3, 30);
    const double cx = ux(rng);
    const double cy = uy(rng);
    const double r = ur(rng);
    std::vector<uint8_t> gray(static_cast<size_t>(w) * h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const double d = std::hypot(x - cx, y - cy);
        const double inside = std::min(1.0, std::max(0.0, r - d + 0.5));
        const int noise = static_cast<int>(rng() % 9) - 4;
        gray[static_cast<size_t>(y) * w + x] = static_cast<uint8_t>(60 + 150 * inside + noise);
      }
    EXPECT_EQ(rvk_cns(gray.data(), w, w, h, nullptr, c.px.data(), 2 * w), RVK_OK);
    disc[0] = cx;
    disc[1] = cy;
    disc[2] = r;
  }
  return c;
}

class BallFitExact : public rvk_test::IsaTest {};

TEST(BallFitExactTable, CosineTableIsTheSpecsLiterals) {
  // SPEC §7 prints T[0..16]; the restatement's std::cos rounding must agree with them (so the
  // comparisons below test the kernel against the SPEC's integers).
  const long long lit[17] = {16384, 16305, 16069, 15679, 15137, 14449, 13623, 12665, 11585,
                             10394, 9102,  7723,  6270,  4756,  3196,  1606,  0};
  for (int j = 0; j <= 16; ++j) EXPECT_EQ(T_ref(j), lit[j]) << j;
  for (int j = 16; j <= 32; ++j) EXPECT_EQ(T_ref(j), -T_ref(32 - j)) << j;
  for (int j = 33; j < 64; ++j) EXPECT_EQ(T_ref(j), T_ref(64 - j)) << j;
  // The SPEC's D values and max |nx| + |ny| = 128.
  const long long Dk[3] = {32380, 64764, 129572};
  const int rs[3] = {5, 11, 12};
  for (int i = 0; i < 3; ++i) {
    long long D = 0;
    int mx = 0;
    for (const P4& p : circle_ref(rs[i])) {
      D += (p.nx * p.nx + p.ny * p.ny) / 4;
      mx = std::max(mx, std::abs(p.nx) + std::abs(p.ny));
    }
    EXPECT_EQ(D, Dk[i]);
    EXPECT_EQ(mx, 128);
  }
}

// The refinement step on its own (exact halves are rare in random content): every (q-, q0, q+)
// of a dense grid with many exact halves and clamps, against the restatement.
TEST(BallFitExactTable, RefinementRoundingAndClamp) {
  int halves = 0;
  for (int qm = 0; qm <= 64; ++qm)
    for (int q0 = 0; q0 <= 64; ++q0)
      for (int qp = 0; qp <= 64; ++qp) {
        ASSERT_EQ(rvk::fit_math::refine_delta(qm, q0, qp), delta_ref(qm, q0, qp))
            << qm << " " << q0 << " " << qp;
        const long long den = qm - 2 * q0 + qp;
        halves += den < 0 && (16 * (qm - qp)) % den == 0 && (8 * (qm - qp)) % den != 0;
      }
  for (int q : {0, 1, 30000, 65535})  // extremes
    for (int d : {-65535, -1, 0, 1, 65535}) {
      const int qm = std::clamp(q + d, 0, 65535), qp = std::clamp(q - d, 0, 65535);
      EXPECT_EQ(rvk::fit_math::refine_delta(qm, q, qp), delta_ref(qm, q, qp));
    }
  EXPECT_GT(halves, 100);
}

// The search's division-free Q against floor(65535 R / D) for the D of every circle contour
// and of small coded contours, every R of the exact multiples of D and their neighbours, and a
// dense sweep of R.
TEST(BallFitExactTable, ResponseWithoutDivision) {
  for (long long D : {1LL, 2LL, 3LL, 7LL, 32380LL, 64764LL, 129572LL, 4096LL * 8192LL}) {
    const double inv = 1.0 / static_cast<double>(D);
    auto want = [&](long long R) { return std::min(65535LL, 65535 * R / D); };
    for (long long R = 0; R <= 300000; R += (R < 70000 ? 1 : 7))
      ASSERT_EQ(rvk::fit_math::response_q_fast(static_cast<uint32_t>(R), D, inv), want(R))
          << D << " " << R;
    for (long long q = 0; q <= 65536; ++q)  // around every exact quotient 65535 R = q D
      for (long long R : {q * D / 65535 - 1, q * D / 65535, q * D / 65535 + 1})
        if (R >= 0 && R <= 4032LL * 4096) {
          ASSERT_EQ(rvk::fit_math::response_q_fast(static_cast<uint32_t>(R), D, inv), want(R))
              << D << " " << R;
        }
  }
}

TEST_P(BallFitExact, RandomContentWindowsAndRadii) {
  rvk_test::ScopedIsa scoped(isa());
  ASSERT_EQ(rvk_selected_isa(RVK_KERNEL_BALL_FIT), isa());
  std::mt19937 rng(1234);
  int cases = 0, refined = 0;
  for (int it = 0; it < 160; ++it) {
    const int w = 1 + static_cast<int>(rng() % 90), h = 1 + static_cast<int>(rng() % 70);
    const int kind = it % 3;
    double disc[3] = {0, 0, 0};
    const Cns c = make_cns(rng, w, h, kind, disc);
    rvk_ball_fit_candidate cand;
    // mostly small windows; some S >= 46 so that 2S+1 rows exceed one fit_rows call
    // (kMaxBlock / (2S+1) rows) and the search combines blocks
    const int S = it % 40 == 5 ? 46 + static_cast<int>(rng() % 10) : static_cast<int>(rng() % 12);
    int rmin = 2 + static_cast<int>(rng() % 28);
    int rmax = rmin + static_cast<int>(rng() % 5);
    int x0 = static_cast<int>(rng() % (w + 40)) - 20;
    int y0 = static_cast<int>(rng() % (h + 40)) - 20;
    if (kind == 2) {  // a rough start on the disc
      x0 = static_cast<int>(std::floor(disc[0] + 0.5)) + static_cast<int>(rng() % 7) - 3;
      y0 = static_cast<int>(std::floor(disc[1] + 0.5)) + static_cast<int>(rng() % 7) - 3;
      rmin = std::max(2, static_cast<int>(disc[2]) - 3);
      rmax = rmin + 6;
    }
    if (it == 7) rmin = rmax = 2;  // the smallest radius: r - 1 outside [2, 512]
    cand = {x0, y0, rmin, rmax, S};
    std::vector<uint16_t> want_grid;
    const Fit want = fit_ref(c, x0, y0, S, rmin, rmax, &want_grid);
    int64_t n = 0;
    ASSERT_EQ(rvk_ball_fit_grid_count(&cand, &n), RVK_OK);
    ASSERT_EQ(n, static_cast<int64_t>(want_grid.size()));
    std::vector<uint16_t> grid(static_cast<size_t>(n) + 1, 0xBEEF);
    rvk_ball_fit_result r;
    std::memset(&r, 0x55, sizeof r);
    r.struct_size = sizeof r;
    ASSERT_EQ(rvk_ball_fit(c.px.data(), 2 * w, w, h, &cand, &r, grid.data(), n), RVK_OK);
    SCOPED_TRACE(::testing::Message()
                 << "it " << it << " " << w << "x" << h << " kind " << kind << " cand " << x0 << ","
                 << y0 << " r " << rmin << "..." << rmax << " S " << S);
    EXPECT_EQ(r.x, want.x);
    EXPECT_EQ(r.y, want.y);
    EXPECT_EQ(r.radius, want.r);
    EXPECT_EQ(r.x16, want.x16);
    EXPECT_EQ(r.y16, want.y16);
    EXPECT_EQ(r.radius16, want.r16);
    EXPECT_EQ(r.response, want.q);
    // without the grid (the search then skips the per-centre Q): the same result
    rvk_ball_fit_result r2;
    r2.struct_size = sizeof r2;
    ASSERT_EQ(rvk_ball_fit(c.px.data(), 2 * w, w, h, &cand, &r2, nullptr, 0), RVK_OK);
    EXPECT_EQ(0, std::memcmp(&r, &r2, sizeof r));
    EXPECT_EQ(grid.back(), 0xBEEF);  // nothing past the documented size
    grid.pop_back();
    EXPECT_EQ(grid, want_grid);
    ++cases;
    refined += (want.x16 % 16 != 0) + (want.y16 % 16 != 0) + (want.r16 % 16 != 0);
  }
  EXPECT_EQ(cases, 160);
  EXPECT_GT(refined, 20);  // the refinement is exercised, not only delta = 0
}

// rvk_contour_fit with random coded contours (offsets anywhere in int16 range near the plane,
// normals on the |nx| + |ny| <= 128 bound and inside it).
TEST_P(BallFitExact, CodedContours) {
  rvk_test::ScopedIsa scoped(isa());
  std::mt19937 rng(99);
  for (int it = 0; it < 80; ++it) {
    const int w = 1 + static_cast<int>(rng() % 60), h = 1 + static_cast<int>(rng() % 60);
    double disc[3];
    const Cns c = make_cns(rng, w, h, it % 2, disc);
    const int K = 1 + static_cast<int>(rng() % 100);
    std::vector<int16_t> off(2 * K);
    std::vector<int8_t> nrm(2 * K);
    std::vector<P4> pts;
    for (int k = 0; k < K; ++k) {
      off[2 * k] = static_cast<int16_t>(static_cast<int>(rng() % 81) - 40);
      off[2 * k + 1] = static_cast<int16_t>(static_cast<int>(rng() % 81) - 40);
      int nx = static_cast<int>(rng() % 257) - 128;
      const int room = 128 - std::abs(nx);
      int ny = static_cast<int>(rng() % (2 * room + 1)) - room;
      if (nx == -128) ny = 0;
      if (k == 0) nx = 100, ny = -28;  // D >= 1 always, on the bound
      nrm[2 * k] = static_cast<int8_t>(nx);
      nrm[2 * k + 1] = static_cast<int8_t>(ny);
      pts.push_back({off[2 * k], off[2 * k + 1], nx, ny});
    }
    const int S = static_cast<int>(rng() % 6);
    const int x0 = static_cast<int>(rng() % (w + 20)) - 10,
              y0 = static_cast<int>(rng() % (h + 20)) - 10;
    Fit b{0, 0, 0, 0, 0, 0, -1};
    std::vector<uint16_t> want_grid;
    for (int dy = -S; dy <= S; ++dy)
      for (int dx = -S; dx <= S; ++dx) {
        const long long q = Q_ref(c, pts, x0 + dx, y0 + dy);
        want_grid.push_back(static_cast<uint16_t>(q));
        if (q > b.q) b = Fit{x0 + dx, y0 + dy, 0, 0, 0, 0, static_cast<int>(q)};
      }
    b.x16 = 16 * b.x + delta_ref(Q_ref(c, pts, b.x - 1, b.y), b.q, Q_ref(c, pts, b.x + 1, b.y));
    b.y16 = 16 * b.y + delta_ref(Q_ref(c, pts, b.x, b.y - 1), b.q, Q_ref(c, pts, b.x, b.y + 1));
    std::vector<uint16_t> grid(want_grid.size());
    rvk_ball_fit_result r;
    r.struct_size = sizeof r;
    ASSERT_EQ(rvk_contour_fit(c.px.data(), 2 * w, w, h, off.data(), nrm.data(), K, x0, y0, S, &r,
                              grid.data(), static_cast<int64_t>(grid.size())),
              RVK_OK);
    EXPECT_EQ(r.x, b.x);
    EXPECT_EQ(r.y, b.y);
    EXPECT_EQ(r.x16, b.x16);
    EXPECT_EQ(r.y16, b.y16);
    EXPECT_EQ(r.radius, 0);
    EXPECT_EQ(r.radius16, 0);
    EXPECT_EQ(r.response, b.q);
    EXPECT_EQ(grid, want_grid);
  }
}

// Found by fuzz/fuzz_ball_fit: 16 points in a row whose normals all have |nx| + |ny| = 128 on
// CNS bytes 0 (gx = gy = -128) give 16 terms of 4096, whose sum 2^16 wrapped the SIMD paths'
// 16-bit sums to 0 (tests/fuzz_regressions/fuzz_ball_fit/contour_16_full_terms).
TEST_P(BallFitExact, SixteenFullTermsInARow) {
  rvk_test::ScopedIsa scoped(isa());
  const int8_t kFull[4][2] = {{-128, 0}, {0, -128}, {64, 64}, {-64, -64}};  // each v = +-16384 here
  std::mt19937 rng(16);
  for (int K : {16, 17, 31, 32, 33, 48, 64, 100}) {
    const int w = 40, h = 30;
    Cns c{w, h, std::vector<uint8_t>(2 * static_cast<size_t>(w) * h, 0)};
    for (size_t i = 0; i < c.px.size(); i += 1 + rng() % 40) c.px[i] = static_cast<uint8_t>(rng());
    std::vector<int16_t> off(2 * K);
    std::vector<int8_t> nrm(2 * K);
    std::vector<P4> pts;
    for (int k = 0; k < K; ++k) {
      off[2 * k] = static_cast<int16_t>(static_cast<int>(rng() % 11) - 5);
      off[2 * k + 1] = static_cast<int16_t>(static_cast<int>(rng() % 11) - 5);
      const int8_t* n = kFull[(K == 100 ? k / 16 : k) % 4];
      nrm[2 * k] = n[0];
      nrm[2 * k + 1] = n[1];
      pts.push_back({off[2 * k], off[2 * k + 1], n[0], n[1]});
    }
    const int S = 4, x0 = 6 + static_cast<int>(rng() % 28), y0 = 6 + static_cast<int>(rng() % 18);
    std::vector<uint16_t> want, grid((2 * S + 1) * (2 * S + 1));
    for (int dy = -S; dy <= S; ++dy)
      for (int dx = -S; dx <= S; ++dx)
        want.push_back(static_cast<uint16_t>(Q_ref(c, pts, x0 + dx, y0 + dy)));
    rvk_ball_fit_result r;
    r.struct_size = sizeof r;
    ASSERT_EQ(rvk_contour_fit(c.px.data(), 2 * w, w, h, off.data(), nrm.data(), K, x0, y0, S, &r,
                              grid.data(), static_cast<int64_t>(grid.size())),
              RVK_OK);
    EXPECT_EQ(grid, want) << "K=" << K;
    EXPECT_EQ(r.response, *std::max_element(want.begin(), want.end())) << "K=" << K;
  }
}

// Found by fuzz/fuzz_ball_fit: a one-row plane may have any stride (only (height - 1) * stride
// counts), and the SIMD paths formed oy * stride in int64 (signed overflow, undefined) for
// points above or below the row (tests/fuzz_regressions/fuzz_ball_fit/one_row_huge_stride).
// Every fit on such a plane must equal the fit on the same row with a tight stride.
TEST_P(BallFitExact, OneRowPlaneHugeStride) {
  rvk_test::ScopedIsa scoped(isa());
  std::mt19937 rng(61);
  const int w = 70;
  std::vector<uint8_t> row(2 * w);
  for (auto& b : row) b = static_cast<uint8_t>(rng());
  for (int64_t stride : {int64_t{2} * w, int64_t{1} << 40, int64_t{1} << 61, INT64_MAX}) {
    for (int t = 0; t < 20; ++t) {
      const int rmin = 2 + static_cast<int>(rng() % 20);
      const rvk_ball_fit_candidate cand{
          static_cast<int>(rng() % (w + 40)) - 20, static_cast<int>(rng() % 41) - 20, rmin,
          rmin + static_cast<int>(rng() % 3), static_cast<int>(rng() % 25)};
      rvk_ball_fit_result a, b;
      a.struct_size = b.struct_size = sizeof a;
      ASSERT_EQ(rvk_ball_fit(row.data(), 2 * w, w, 1, &cand, &a, nullptr, 0), RVK_OK);
      ASSERT_EQ(rvk_ball_fit(row.data(), stride, w, 1, &cand, &b, nullptr, 0), RVK_OK);
      EXPECT_EQ(0, std::memcmp(&a, &b, sizeof a)) << "stride=" << stride << " t=" << t;
    }
    rvk_camera cam;
    std::memset(&cam, 0, sizeof cam);
    cam.struct_size = sizeof cam;
    cam.fx = cam.fy = 300;
    cam.cx = 35;
    cam.cy = 0;
    const double level[9] = {0, 0, 1, -1, 0, 0, 0, -1, 0};
    std::memcpy(cam.cam_to_upright, level, sizeof level);
    const rvk_ball_candidate_3d ball{0.01, 0.02, 1.0, 0.05};
    rvk_ball_fit_result a, b;
    a.struct_size = b.struct_size = sizeof a;
    ASSERT_EQ(rvk_ball_fit_camera(row.data(), 2 * w, w, 1, &cam, &ball, nullptr, &a, nullptr, 0),
              RVK_OK);
    ASSERT_EQ(rvk_ball_fit_camera(row.data(), stride, w, 1, &cam, &ball, nullptr, &b, nullptr, 0),
              RVK_OK);
    EXPECT_EQ(0, std::memcmp(&a, &b, sizeof a)) << "stride=" << stride;
  }
}

RVK_INSTANTIATE_FOR_ALL_ISAS(BallFitExact, RVK_KERNEL_BALL_FIT);

// ---- Parity on page-guarded planes ----------------------------------------------------------

class BallFitParity : public rvk_test::IsaTest {};

rvk_ball_fit_result fit_on(int32_t isa, const uint8_t* cns, int64_t stride, int w, int h,
                           const rvk_ball_fit_candidate& c, std::vector<uint16_t>* grid) {
  rvk_test::ScopedIsa scoped(isa);
  rvk_ball_fit_result r;
  r.struct_size = sizeof r;
  int64_t n = 0;
  EXPECT_EQ(rvk_ball_fit_grid_count(&c, &n), RVK_OK);
  grid->assign(static_cast<size_t>(n), 0);
  EXPECT_EQ(rvk_ball_fit(cns, stride, w, h, &c, &r, grid->data(), n), RVK_OK);
  return r;
}

TEST_P(BallFitParity, PageGuardedPlanesEveryWidth) {
  using rvk_test::GuardedPlane;
  std::mt19937 rng(5);
  for (auto mode : {GuardedPlane::kEndAtPage, GuardedPlane::kStartAtPage})
    for (int w = 1; w <= 3 * 32 + 2; ++w) {  // up to 3 AVX-512 vectors + 2 (AVX2: 6 + 2)
      const int h = 1 + static_cast<int>(rng() % 40);
      GuardedPlane plane(2 * static_cast<size_t>(w), h, mode);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < 2 * w; ++x) plane.row(y)[x] = static_cast<uint8_t>(rng());
      for (int t = 0; t < 6; ++t) {
        const int S = static_cast<int>(rng() % 20);
        const int rmin = 2 + static_cast<int>(rng() % 25);
        const rvk_ball_fit_candidate c{static_cast<int>(rng() % (w + 30)) - 15,
                                       static_cast<int>(rng() % (h + 30)) - 15, rmin,
                                       rmin + static_cast<int>(rng() % 3), S};
        std::vector<uint16_t> ga, gb;
        const rvk_ball_fit_result a =
            fit_on(RVK_ISA_PORTABLE, plane.data(), plane.stride(), w, h, c, &ga);
        const rvk_ball_fit_result b = fit_on(isa(), plane.data(), plane.stride(), w, h, c, &gb);
        ASSERT_EQ(0, std::memcmp(&a, &b, sizeof a)) << "w=" << w << " h=" << h << " S=" << S;
        ASSERT_EQ(ga, gb) << "w=" << w << " h=" << h;
      }
    }
}

// Every row width n = 2S + 1 from 1 to 133 (1 ... 4 vectors of 32 centres and more: every group
// shape of every ISA, the partial last vector included) on page-guarded planes, centres near
// and beyond every edge.
TEST_P(BallFitParity, EveryRowWidthGuarded) {
  using rvk_test::GuardedPlane;
  std::mt19937 rng(11);
  for (int S = 0; S <= 66; ++S) {
    const auto mode = S % 2 ? GuardedPlane::kEndAtPage : GuardedPlane::kStartAtPage;
    const int w = 1 + static_cast<int>(rng() % 160), h = 1 + static_cast<int>(rng() % 50);
    GuardedPlane plane(2 * static_cast<size_t>(w), h, mode);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < 2 * w; ++x) plane.row(y)[x] = static_cast<uint8_t>(rng());
    for (int t = 0; t < 3; ++t) {
      const int rmin = 2 + static_cast<int>(rng() % 14);
      const rvk_ball_fit_candidate c{static_cast<int>(rng() % (w + 40)) - 20,
                                     static_cast<int>(rng() % (h + 40)) - 20, rmin, rmin + 1, S};
      std::vector<uint16_t> ga, gb;
      const rvk_ball_fit_result a =
          fit_on(RVK_ISA_PORTABLE, plane.data(), plane.stride(), w, h, c, &ga);
      const rvk_ball_fit_result b = fit_on(isa(), plane.data(), plane.stride(), w, h, c, &gb);
      ASSERT_EQ(0, std::memcmp(&a, &b, sizeof a)) << "w=" << w << " h=" << h << " S=" << S;
      ASSERT_EQ(ga, gb) << "w=" << w << " h=" << h << " S=" << S;
    }
  }
}

// Larger windows and radii than the exact test (the restatement would be slow there): parity
// only, on a 200x150 random plane with centres everywhere, including beyond the edges.
TEST_P(BallFitParity, LargeWindowsAndRadii) {
  std::mt19937 rng(8);
  const int w = 200, h = 150;
  std::vector<uint8_t> cns(2 * w * h);
  for (auto& b : cns) b = static_cast<uint8_t>(rng() % 5 == 0 ? rng() : 128 + rng() % 7 - 3);
  for (int t = 0; t < 30; ++t) {
    const int rmin = 2 + static_cast<int>(rng() % 80);
    const rvk_ball_fit_candidate c{
        static_cast<int>(rng() % 300) - 50, static_cast<int>(rng() % 250) - 50, rmin,
        rmin + static_cast<int>(rng() % 4), static_cast<int>(rng() % 40)};
    std::vector<uint16_t> ga, gb;
    const rvk_ball_fit_result a = fit_on(RVK_ISA_PORTABLE, cns.data(), 2 * w, w, h, c, &ga);
    const rvk_ball_fit_result b = fit_on(isa(), cns.data(), 2 * w, w, h, c, &gb);
    ASSERT_EQ(0, std::memcmp(&a, &b, sizeof a)) << t;
    ASSERT_EQ(ga, gb) << t;
  }
}

RVK_INSTANTIATE_FOR_SIMD_ISAS(BallFitParity, RVK_KERNEL_BALL_FIT);

}  // namespace
