// Ball-table generation (SPEC §5): rvk's generator equals the straightforward double-precision
// generator of tests/ball_table_reference.h (written independently) set for set, on every ISA
// and thread count; the SPEC's reference counts; the procedural model; progress and errors.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <random>
#include <thread>
#include <vector>

#include "kernels/ball/generate.h"
#include "kernels/ball/row_kernel.h"
#include "kernels/ball/surface.h"
#include "rvk/rvk.h"
#include "tests/ball_table_reference.h"
#include "tests/support/frames.h"
#include "tests/support/isa.h"

namespace {

// The atan2 approximation of the row kernel, compiled here (baseline flags, 4 lanes) to check
// its error bound.
namespace approx {
#pragma GCC diagnostic ignored "-Wpsabi"
struct TestSimd {
  static constexpr int kBallLanes = 4;
  typedef double BallVD __attribute__((vector_size(32)));
  typedef int64_t BallVL __attribute__((vector_size(32)));
  static BallVD ball_sqrt(BallVD v) {
    for (int l = 0; l < 4; ++l) v[l] = std::sqrt(v[l]);
    return v;
  }
};
using Kernel = rvk::ball::RowKernel<TestSimd>;
using VD = Kernel::VD;
using VL = Kernel::VL;
void ball_pattern_row(const rvk::ball::RowContext& ctx, const double RxRy[9], uint32_t* out) {
  Kernel::run(ctx, RxRy, out);
}
}  // namespace approx

const ball_ref::Texture* texture() {
  static ball_ref::Texture t;
  static int state = 0;  // 0 untried, 1 ok, 2 absent
  if (state == 0) {
    state = 2;
#ifdef RVK_WITH_PNG
    const std::string dir = rvk_test::shared_dir();
    if (!dir.empty() &&
        ball_ref::load_png_red(dir + "/data/real/texture/bhuman_textures-ball.png", &t))
      state = 1;
#endif
  }
  return state == 1 ? &t : nullptr;
}

#define REQUIRE_TEXTURE()                   \
  const ball_ref::Texture* tex = texture(); \
  if (!tex) GTEST_SKIP() << "ball texture (../shared/data/real/texture) or libpng absent"

rvk_ball_texture to_rvk(const ball_ref::Texture& t) {
  rvk_ball_texture r{};
  r.struct_size = sizeof r;
  r.width = t.w;
  r.height = t.h;
  r.data = t.gray.data();
  r.stride = t.w;
  return r;
}

rvk_ball_grid uniform_grid(double mn, double mx, double step) {
  rvk_ball_grid g;
  g.struct_size = sizeof g;
  rvk_ball_grid_preset(RVK_BALL_GRID_FULL_1DEG, &g);
  g.a_min_deg = g.b_min_deg = g.c_min_deg = mn;
  g.a_max_deg = g.b_max_deg = g.c_max_deg = mx;
  g.a_step_deg = g.b_step_deg = g.c_step_deg = step;
  return g;
}

ball_ref::Grid ref_grid(const rvk_ball_grid& g) {
  ball_ref::Grid r;
  r.a = ball_ref::axis(g.a_min_deg, g.a_max_deg, g.a_step_deg);
  r.b = ball_ref::axis(g.b_min_deg, g.b_max_deg, g.b_step_deg);
  r.c = ball_ref::axis(g.c_min_deg, g.c_max_deg, g.c_step_deg);
  for (int k = 0; k < g.blur_count; ++k) r.blur.push_back({g.blur_da_deg[k], g.blur_db_deg[k]});
  return r;
}

// rvk's set as 2^20 flags.
std::vector<uint8_t> rvk_set(const rvk_ball_texture* t, const rvk_ball_grid& g, int threads) {
  rvk_ball_table* table = nullptr;
  EXPECT_EQ(rvk_ball_table_create(&table), RVK_OK);
  EXPECT_EQ(rvk_ball_table_generate(table, t, &g, threads, nullptr, nullptr), RVK_OK);
  std::vector<uint8_t> bits(1u << 17), set(1u << 20);
  EXPECT_EQ(rvk_ball_table_bits(table, bits.data(), static_cast<int64_t>(bits.size())), RVK_OK);
  for (uint32_t p = 0; p < set.size(); ++p) set[p] = (bits[p >> 3] >> (p & 7)) & 1;
  rvk_ball_table_destroy(table);
  return set;
}

void expect_same_set(const std::vector<uint8_t>& want, const std::vector<uint8_t>& got) {
  ASSERT_EQ(want.size(), got.size());
  int shown = 0;
  for (uint32_t p = 0; p < want.size(); ++p)
    if (want[p] != got[p] && shown++ < 5)
      ADD_FAILURE() << "pattern " << p << " reference " << int(want[p]);
  EXPECT_EQ(shown, 0);
}

// ---------------------------------------------------------------------------------------------

TEST(BallTableGrid, AxisValues) {
  // -60 ... +60 in 2° steps: 61 values, the last exactly 60 (B-Human's float loop overshoot).
  const std::vector<double> v = rvk::ball::grid_axis(-60, 60, 2);
  ASSERT_EQ(v.size(), 61u);
  EXPECT_EQ(v.front(), -60.0);
  EXPECT_EQ(v.back(), 60.0);
  EXPECT_EQ(rvk::ball::grid_axis(-180, 179, 1).size(), 360u);
  EXPECT_EQ(rvk::ball::grid_axis(0, 1, 0.1).size(), 11u);   // 10.000000000000002 steps
  EXPECT_EQ(rvk::ball::grid_axis(0, 0.3, 0.1).size(), 4u);  // 0.3/0.1 = 2.9999999999999996
  EXPECT_EQ(rvk::ball::grid_axis(5, 5, 1).size(), 1u);
  for (size_t i = 0; i < v.size(); ++i) EXPECT_EQ(v[i], -60.0 + 2.0 * static_cast<double>(i));
}

TEST(BallTableGrid, Presets) {
  rvk_ball_grid g;
  g.struct_size = sizeof g;
  ASSERT_EQ(rvk_ball_grid_preset(RVK_BALL_GRID_BHUMAN2016, &g), RVK_OK);
  EXPECT_EQ(g.struct_size, sizeof g);
  EXPECT_EQ(g.blur_count, 25);
  const double offs[5] = {-5, -3, -1, 1, 3};
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      EXPECT_EQ(g.blur_da_deg[5 * i + j], offs[i]);
      EXPECT_EQ(g.blur_db_deg[5 * i + j], offs[j]);
    }
  g.struct_size = sizeof g;
  EXPECT_EQ(rvk_ball_grid_preset(0, &g), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(rvk_ball_grid_preset(RVK_BALL_GRID_FULL_1DEG, nullptr), RVK_ERR_NULL_POINTER);
}

TEST(BallTableApprox, Atan2ErrorBound) {
  // The fast path's margins assume |atan2_approx - atan2| <= kAtanApproxError / 10 at least.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  double worst = 0;
  auto check = [&](const approx::VD& y, const approx::VD& x) {
    const approx::VD r = approx::Kernel::atan2_approx(y, x);
    for (int l = 0; l < 4; ++l) worst = std::max(worst, std::fabs(r[l] - std::atan2(y[l], x[l])));
  };
  for (int i = 0; i < 500000; ++i) {
    approx::VD y, x;
    for (int l = 0; l < 4; ++l) {
      const double mantissa = U(rng), exponent = U(rng);  // in this order on every target
      y[l] = mantissa * std::pow(10.0, -6 * std::fabs(exponent));
      x[l] = U(rng);
    }
    check(y, x);
    check(x, y);
  }
  // Octant edges and axes.
  const double t8 = std::tan(M_PI / 8);
  for (double s : {1.0, -1.0})
    for (double d : {0.0, 1e-17, -1e-17, 1e-9})
      check(approx::VD{s * (t8 + d), s * (1 + d), s * d, s}, approx::VD{1, -1, s, s * (1 - d)});
  EXPECT_LE(worst, rvk::ball::kAtanApproxError / 10) << worst;
}

TEST(BallTableApprox, CellFloorAndMargin) {
  // cell() = floor(t) where t is farther than the margin from an integer, else "unsure";
  // negative, huge and NaN t are unsure. Around 0, 1, 2^k and 2^30.
  const double m = 1e-6;
  std::vector<double> ts = {0.0,           -0.0,
                            1e-300,        5e-7,
                            2e-6,          0.25,
                            0.5,           0.75,
                            1 - 2e-6,      1 - 5e-7,
                            1.0,           1.5,
                            299.5,         300.0,
                            300 - 1e-9,    1048575.5,
                            1073741823.25, 1073741824.0,
                            -1e-12,        -1.0,
                            std::nan(""),  static_cast<double>(INFINITY),
                            1e300};
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> U(0, 1100);
  for (int i = 0; i < 100000; ++i) ts.push_back(U(rng));
  for (size_t i = 0; i + 4 <= ts.size(); i += 4) {
    const approx::VD t = {ts[i], ts[i + 1], ts[i + 2], ts[i + 3]};
    approx::VL unsure = {0, 0, 0, 0};
    const approx::VD fl = approx::Kernel::cell(t, m, &unsure);
    for (int l = 0; l < 4; ++l) {
      const double v = t[l];
      const bool want_unsure =
          !(v >= 0 && v < 1073741824.0) || v - std::floor(v) < m || std::floor(v) + 1 - v < m;
      ASSERT_EQ(unsure[l] != 0, want_unsure) << v;
      if (!want_unsure) {
        ASSERT_EQ(fl[l], std::floor(v)) << v;
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------

class BallTableTexture : public rvk_test::IsaTest {};

TEST_P(BallTableTexture, CoarseGridsEqualReference) {
  REQUIRE_TEXTURE();
  rvk_test::ScopedIsa scoped(isa());
  const rvk_ball_texture t = to_rvk(*tex);
  auto white = [tex](double x, double y, double z) {
    return ball_ref::texture_white(*tex, x, y, z);
  };
  struct G {
    double mn, mx, step;
  };
  // Quarter and eighth turns put samples exactly on cell edges (1e-17 coordinates); the
  // others are generic.
  for (const G& spec : {G{-180, 90, 90}, G{-180, 179, 45}, G{-180, 179, 15}, G{-180, 179, 10},
                        G{-177.5, 179, 7.3}, G{-60, 60, 5}}) {
    const rvk_ball_grid g = uniform_grid(spec.mn, spec.mx, spec.step);
    const std::vector<uint8_t> want = ball_ref::generate(ref_grid(g), white, 2);
    for (int threads : {1, rvk_test::test_threads(3)}) {
      SCOPED_TRACE(testing::Message() << "grid " << spec.mn << ".." << spec.mx << " step "
                                      << spec.step << ", " << threads << " threads");
      expect_same_set(want, rvk_set(&t, g, threads));
    }
  }
}

TEST_P(BallTableTexture, SixDegreeGridExactCount) {
  REQUIRE_TEXTURE();
  rvk_test::ScopedIsa scoped(isa());
  const rvk_ball_texture t = to_rvk(*tex);
  const rvk_ball_grid g = uniform_grid(-180, 179, 6);
  auto white = [tex](double x, double y, double z) {
    return ball_ref::texture_white(*tex, x, y, z);
  };
  const std::vector<uint8_t> want = ball_ref::generate(ref_grid(g), white, 2);
  // 2664: counted by the reference generator (tests/ball_table_reference.h) on this texture.
  EXPECT_EQ(ball_ref::count(want), 2664u);
  const std::vector<uint8_t> got = rvk_set(&t, g, 2);
  expect_same_set(want, got);
  EXPECT_EQ(ball_ref::count(got), 2664u);
}

TEST_P(BallTableTexture, BlurGridEqualsReference) {
  REQUIRE_TEXTURE();
  rvk_test::ScopedIsa scoped(isa());
  const rvk_ball_texture t = to_rvk(*tex);
  rvk_ball_grid g;
  g.struct_size = sizeof g;
  rvk_ball_grid_preset(RVK_BALL_GRID_BHUMAN2016, &g);
  g.a_step_deg = g.b_step_deg = g.c_step_deg = 10;  // 13^3 rotations x 25 offsets
  auto white = [tex](double x, double y, double z) {
    return ball_ref::texture_white(*tex, x, y, z);
  };
  expect_same_set(ball_ref::generate(ref_grid(g), white, 2), rvk_set(&t, g, 2));
}

TEST_P(BallTableTexture, Bhuman2016Grid9608) {
  REQUIRE_TEXTURE();
  rvk_test::ScopedIsa scoped(isa());
  const rvk_ball_texture t = to_rvk(*tex);
  rvk_ball_grid g;
  g.struct_size = sizeof g;
  rvk_ball_grid_preset(RVK_BALL_GRID_BHUMAN2016, &g);
  // SPEC §5; the reference generator gives the same set (bench prints its count; the full
  // reference run takes ~8 s, so it is compared in the slow test below).
  EXPECT_EQ(ball_ref::count(rvk_set(&t, g, 0)), 9608u);
}

RVK_INSTANTIATE_FOR_ALL_ISAS(BallTableTexture, RVK_KERNEL_BALL_TABLE);

// The full grids against the reference: ~2 CPU-minutes, run by the ctest "slow" label
// (tests/ball_table.cmake runs them with --gtest_also_run_disabled_tests).
TEST(BallTableSlow, DISABLED_FullGridsEqualReference) {
  REQUIRE_TEXTURE();
  const rvk_ball_texture t = to_rvk(*tex);
  auto white = [tex](double x, double y, double z) {
    return ball_ref::texture_white(*tex, x, y, z);
  };
  for (int preset : {RVK_BALL_GRID_FULL_1DEG, RVK_BALL_GRID_BHUMAN2016}) {
    rvk_ball_grid g;
    g.struct_size = sizeof g;
    rvk_ball_grid_preset(preset, &g);
    const std::vector<uint8_t> want = ball_ref::generate(ref_grid(g), white, 2);
    EXPECT_EQ(ball_ref::count(want), preset == RVK_BALL_GRID_FULL_1DEG ? 4604u : 9608u);
    expect_same_set(want, rvk_set(&t, g, 0));
  }
}

TEST(BallTableSlow, DISABLED_FullGrid4604) {
  REQUIRE_TEXTURE();
  const rvk_ball_texture t = to_rvk(*tex);
  rvk_ball_grid g;
  g.struct_size = sizeof g;
  rvk_ball_grid_preset(RVK_BALL_GRID_FULL_1DEG, &g);
  EXPECT_EQ(ball_ref::count(rvk_set(&t, g, 0)), 4604u);
}

// ---------------------------------------------------------------------------------------------

TEST(BallTableProcedural, ModelMatchesIndependentConstruction) {
  // The library's pentagons against the test's own construction, on random directions not
  // within 1e-9 of an edge; plus landmarks.
  const rvk::ball::ProceduralSurface& s = rvk::ball::procedural_surface();
  const ball_ref::Procedural ref;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> N;
  int black = 0, n = 0;
  for (int i = 0; i < 300000; ++i) {
    double x = N(rng), y = N(rng), z = N(rng);
    const double l = std::sqrt(x * x + y * y + z * z);
    x /= l, y /= l, z /= l;
    const int r = ref.black(x, y, z, 1e-9);
    if (r < 0) continue;
    ++n;
    black += r;
    ASSERT_EQ(rvk::ball::procedural_white_exact(s, x, y, z), r == 0) << x << " " << y << " " << z;
    ASSERT_EQ(rvk::ball::procedural_white_fast(s, x, y, z), r == 0);
  }
  // 12 spherical pentagons of a truncated icosahedron cover about 0.226... of the sphere? The
  // fraction is whatever the geometry gives; it must be clearly between 10% and 40%.
  EXPECT_GT(black, n / 10);
  EXPECT_LT(black, 2 * n / 5);
  const double phi = (1 + std::sqrt(5.0)) / 2, l = std::sqrt(1 + phi * phi);
  EXPECT_FALSE(rvk::ball::procedural_white_exact(s, 0, 1 / l, phi / l));  // a vertex: black
  EXPECT_FALSE(rvk::ball::procedural_white_exact(s, -phi / l, 0, 1 / l));
  EXPECT_TRUE(rvk::ball::procedural_white_exact(s, 0, 0, -1));  // an edge midpoint
  EXPECT_FALSE(rvk::ball::procedural_white_exact(s, 0, -0.38268343236508984,
                                                 -0.9238795325112867));  // sample 11
  const double f = 1 / std::sqrt(3.0);
  EXPECT_TRUE(rvk::ball::procedural_white_exact(s, f, f, f));  // a face centre
}

TEST(BallTableProcedural, FastEqualsStraightforward) {
  // The dispatched row kernels (nearest-pentagon test) against the straightforward rule over
  // all 12 pentagons, through the same driver.
  for (double step : {30.0, 9.0}) {
    rvk::ball::GenerateJob job;
    job.a = job.b = job.c = rvk::ball::grid_axis(-180, 179, step);
    job.blur_da = {-5, 3};
    job.blur_db = {1, -3};
    job.threads = rvk_test::test_threads(2);
    rvk::ball::PatternSet want, got;
    job.exact_only = true;
    ASSERT_EQ(rvk::ball::generate(job, &want), RVK_OK);
    job.exact_only = false;
    std::vector<rvk::ball::BallRowFn> rows = {approx::ball_pattern_row};  // per-lane sqrt
    for (int32_t isa : rvk_test::supported_isas())
      if (rvk::ball::ball_row_table().get(isa))
        rows.push_back(rvk::ball::ball_row_table().get(isa));
    for (rvk::ball::BallRowFn row : rows)
      for (bool reuse : {true, false}) {  // blur rows stored and reused, or recomputed
        job.row = row;
        job.reuse_rows = reuse;
        ASSERT_EQ(rvk::ball::generate(job, &got), RVK_OK);
        EXPECT_EQ(std::memcmp(want.words, got.words, sizeof want.words), 0);
      }
  }
}

TEST(BallTableProcedural, AgreesWithIndependentGenerator) {
  // The test's own pentagons and generator on a coarse grid: equal unless a sample lies within
  // 1e-9 of an edge (none does on this grid; the test asserts that too).
  const ball_ref::Procedural ref;
  bool near_edge = false;
  auto white = [&](double x, double y, double z) {
    const int r = ref.black(x, y, z, 1e-9);
    near_edge |= r < 0;
    return r == 0;
  };
  const rvk_ball_grid g = uniform_grid(-177, 179, 11);
  const std::vector<uint8_t> want = ball_ref::generate(ref_grid(g), white, 1);
  ASSERT_FALSE(near_edge);
  expect_same_set(want, rvk_set(nullptr, g, 2));
}

TEST(BallTableProcedural, BlurredTableContainsOffGridRotations) {
  // The documented tolerance of the procedural table of B-Human's 2016 grid (-60 ... 60 step
  // 2, 25 blur pairs) for rotations whose three angles lie within half a step (1°) of the
  // grid, i.e. anywhere in [-61°, 61°]^3 (c is not blurred): at most 1 in 20 000 of them has a
  // pattern outside the table (measured: 2 in 200 000), and each such pattern is one sample
  // away (Hamming distance 1) from a pattern in the table. Checked on 200 000 random rotations
  // with the test's own procedural model and rotation code.
  rvk_ball_table* table = nullptr;
  ASSERT_EQ(rvk_ball_table_create(&table), RVK_OK);
  rvk_ball_grid g;
  g.struct_size = sizeof g;
  rvk_ball_grid_preset(RVK_BALL_GRID_BHUMAN2016, &g);
  ASSERT_EQ(
      rvk_ball_table_generate(table, nullptr, &g, rvk_test::test_threads(0), nullptr, nullptr),
      RVK_OK);
  const ball_ref::Procedural ref;
  auto white = [&](double x, double y, double z) { return ref.black(x, y, z) == 0; };
  auto in_table = [&](uint32_t p) {
    int32_t found = 0;
    EXPECT_EQ(rvk_ball_table_contains(table, p, &found), RVK_OK);
    return found == 1;
  };
  std::mt19937_64 rng(2016);
  std::uniform_real_distribution<double> U(-61, 61);
  const int n = 200000;
  int missing = 0;
  for (int i = 0; i < n; ++i) {
    const double a = U(rng), b = U(rng), c = U(rng);
    const uint32_t p = ball_ref::pattern(a, b, c, white);
    if (in_table(p)) continue;
    ++missing;
    bool near = false;
    for (int bit = 0; bit < 20; ++bit) near |= in_table(p ^ (1u << bit));
    EXPECT_TRUE(near) << "rotation " << a << " " << b << " " << c;
  }
  EXPECT_LE(missing, n / 20000);
  // And the table is not trivially permissive: most patterns are absent.
  uint32_t count = 0;
  rvk_ball_table_count(table, &count);
  EXPECT_LT(count, 20000u);
  rvk_ball_table_destroy(table);
}

// ---------------------------------------------------------------------------------------------

struct ProgressLog {
  std::thread::id caller;
  std::vector<double> fractions;
  bool wrong_thread = false;
  double cancel_at = 2;  // cancel once fraction >= this
};

int32_t progress_cb(void* user, double f) {
  ProgressLog* log = static_cast<ProgressLog*>(user);
  log->wrong_thread |= std::this_thread::get_id() != log->caller;
  log->fractions.push_back(f);
  return f >= log->cancel_at ? 1 : 0;
}

TEST(BallTableGenerate, ProgressAndCancel) {
  rvk_ball_table* table = nullptr;
  ASSERT_EQ(rvk_ball_table_create(&table), RVK_OK);
  const rvk_ball_grid g = uniform_grid(-180, 179, 5);
  ProgressLog log;
  log.caller = std::this_thread::get_id();
  ASSERT_EQ(
      rvk_ball_table_generate(table, nullptr, &g, rvk_test::test_threads(2), progress_cb, &log),
      RVK_OK);
  ASSERT_GE(log.fractions.size(), 20u);
  EXPECT_EQ(log.fractions.front(), 0.0);
  EXPECT_EQ(log.fractions.back(), 1.0);
  for (size_t i = 1; i < log.fractions.size(); ++i)
    EXPECT_GE(log.fractions[i], log.fractions[i - 1]);
  EXPECT_FALSE(log.wrong_thread);
  uint32_t before = 0, after = 0;
  rvk_ball_table_count(table, &before);
  EXPECT_GT(before, 0u);
  // Cancel part-way: RVK_ERR_CANCELLED, the previous content stays.
  ProgressLog cancel;
  cancel.caller = std::this_thread::get_id();
  cancel.cancel_at = 0.3;
  const rvk_ball_grid g2 = uniform_grid(-180, 179, 7);
  EXPECT_EQ(
      rvk_ball_table_generate(table, nullptr, &g2, rvk_test::test_threads(2), progress_cb, &cancel),
      RVK_ERR_CANCELLED);
  EXPECT_LT(cancel.fractions.back(), 0.5);
  rvk_ball_table_count(table, &after);
  EXPECT_EQ(after, before);
  rvk_ball_table_info info;
  info.struct_size = sizeof info;
  ASSERT_EQ(rvk_ball_table_info_get(table, &info), RVK_OK);
  EXPECT_EQ(info.grid.a_step_deg, 5.0);
  EXPECT_EQ(info.surface, RVK_BALL_SURFACE_PROCEDURAL);
  rvk_ball_table_destroy(table);
}

TEST(BallTableGenerate, ThreadCountsGiveTheSameSet) {
  if (rvk_test::kEmulated)
    GTEST_SKIP() << "no threads under emulation (qemu-aarch64 hangs in pthread_create)";
  const rvk_ball_grid g = uniform_grid(-180, 179, 8);
  const std::vector<uint8_t> one = rvk_set(nullptr, g, 1);
  for (int t : {0, 2, 5, 16}) expect_same_set(one, rvk_set(nullptr, g, t));
}

TEST(BallTableGenerate, RejectsBadArguments) {
  rvk_ball_table* table = nullptr;
  ASSERT_EQ(rvk_ball_table_create(&table), RVK_OK);
  ASSERT_EQ(rvk_ball_table_insert(table, 12345), RVK_OK);
  std::vector<uint8_t> pix(64 * 32, 200);
  rvk_ball_texture t{};
  t.struct_size = sizeof t;
  t.width = 64;
  t.height = 32;
  t.data = pix.data();
  t.stride = 64;
  rvk_ball_grid g = uniform_grid(-180, 179, 30);
  EXPECT_EQ(rvk_ball_table_generate(nullptr, &t, &g, 1, nullptr, nullptr), RVK_ERR_NULL_POINTER);
  auto expect = [&](int32_t want, const rvk_ball_texture* tt, const rvk_ball_grid* gg, int th) {
    EXPECT_EQ(rvk_ball_table_generate(table, tt, gg, th, nullptr, nullptr), want);
    int32_t found = 0;
    rvk_ball_table_contains(table, 12345, &found);
    uint32_t n = 0;
    rvk_ball_table_count(table, &n);
    EXPECT_TRUE(found == 1 && n == 1) << "table changed on error " << want;
  };
  rvk_ball_texture bad = t;
  bad.data = nullptr;
  expect(RVK_ERR_NULL_POINTER, &bad, &g, 1);
  bad = t, bad.width = 0;
  expect(RVK_ERR_BAD_SIZE, &bad, &g, 1);
  bad = t, bad.height = -1;
  expect(RVK_ERR_BAD_SIZE, &bad, &g, 1);
  bad = t, bad.stride = 63;
  expect(RVK_ERR_STRIDE_TOO_SMALL, &bad, &g, 1);
  bad = t, bad.stride = INT64_MAX / 2;
  expect(RVK_ERR_SIZE_OVERFLOW, &bad, &g, 1);
  bad = t, bad.reserved = 1;
  expect(RVK_ERR_BAD_PARAM, &bad, &g, 1);
  bad = t, bad.struct_size = sizeof t + 4;
  expect(RVK_ERR_BAD_STRUCT_SIZE, &bad, &g, 1);
  bad = t, bad.struct_size = 6;
  expect(RVK_ERR_BAD_STRUCT_SIZE, &bad, &g, 1);
  rvk_ball_grid bg = g;
  bg.struct_size = sizeof g + 8;
  expect(RVK_ERR_BAD_STRUCT_SIZE, &t, &bg, 1);
  const double nan = std::nan("");
  for (int k = 0; k < 9; ++k) {
    for (double v : {nan, static_cast<double>(INFINITY), 1e9}) {
      bg = g;
      (&bg.a_min_deg)[k] = v;
      expect(RVK_ERR_BAD_PARAM, &t, &bg, 1);
    }
  }
  bg = g, bg.b_step_deg = 0;
  expect(RVK_ERR_BAD_PARAM, &t, &bg, 1);
  bg = g, bg.c_step_deg = -1;
  expect(RVK_ERR_BAD_PARAM, &t, &bg, 1);
  bg = g, bg.a_min_deg = 10, bg.a_max_deg = 9;
  expect(RVK_ERR_BAD_PARAM, &t, &bg, 1);
  bg = g, bg.a_step_deg = 1e-3;  // 359001 values > 100000
  expect(RVK_ERR_BAD_PARAM, &t, &bg, 1);
  bg = uniform_grid(-3600, 3600, 0.1);  // 72001^3 rotations > 2^40
  expect(RVK_ERR_BAD_PARAM, &t, &bg, 1);
  bg = g, bg.blur_count = 33;
  expect(RVK_ERR_BAD_PARAM, &t, &bg, 1);
  bg = g, bg.blur_count = -1;
  expect(RVK_ERR_BAD_PARAM, &t, &bg, 1);
  bg = g, bg.blur_count = 2, bg.blur_db_deg[1] = nan;
  expect(RVK_ERR_BAD_PARAM, &t, &bg, 1);
  expect(RVK_ERR_BAD_PARAM, &t, &g, -1);
  expect(RVK_ERR_BAD_PARAM, &t, &g, 257);
  // A struct of an older, smaller size gets defaults for the rest (here: a 1° grid would be
  // long, so check only that the size is accepted with a cancelling callback).
  rvk_ball_grid small = g;
  small.struct_size = 8;  // struct_size + blur_count only
  ProgressLog log;
  log.caller = std::this_thread::get_id();
  log.cancel_at = 0;
  EXPECT_EQ(rvk_ball_table_generate(table, &t, &small, 1, progress_cb, &log), RVK_ERR_CANCELLED);
  // A uniform white texture: only the all-white pattern.
  ASSERT_EQ(rvk_ball_table_generate(table, &t, &g, 1, nullptr, nullptr), RVK_OK);
  uint32_t n = 0;
  rvk_ball_table_count(table, &n);
  EXPECT_EQ(n, 1u);
  int32_t found = 0;
  rvk_ball_table_contains(table, 0xFFFFF, &found);
  EXPECT_EQ(found, 1);
  rvk_ball_table_info info;
  info.struct_size = sizeof info;
  rvk_ball_table_info_get(table, &info);
  EXPECT_EQ(info.surface, RVK_BALL_SURFACE_TEXTURE);
  EXPECT_EQ(info.texture_width, 64);
  EXPECT_EQ(info.texture_height, 32);
  rvk_ball_table_destroy(table);
}

}  // namespace
