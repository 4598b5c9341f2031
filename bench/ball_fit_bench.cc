// Ball contour fit (SPEC §7) and one-call ball detection. Names:
//   ball_fit/circle/<isa>        (every path of the kernel, avx512 included) rvk_ball_fit of one candidate, r = 20, S = 14, radii 18 ... 22
//                                (5 x 29 x 29 centres x 64 points = 269 120 point-centre
//                                evaluations); counter evals_per_ns
//   ball_fit/scalar_loop         the same count of evaluations by a plain scalar loop (the
//                                textbook formula, bounds checks per point; the reference rate)
//   ball_detect/<isa>            rvk_ball_detect per candidate with the same search (params
//                                window 70 %, radius 10 %): CNS of the rectangle + fit + check;
//                                counter us_per_candidate (targets: <= 20 us AVX2, <= 40 us SSSE3)
// Content: the Y plane of a real 640x480 frame (htwk 70111, a ball at (543, 295)) with 64
// candidates around the ball and elsewhere (r 20).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "bench/support/bench_util.h"
#include "rvk/rvk.h"

namespace {

constexpr int kW = 640, kH = 480, kR = 20, kS = 14, kRmin = 18, kRmax = 22;
constexpr int64_t kEvals = 5LL * (2 * kS + 1) * (2 * kS + 1) * 64;

struct Fixture {
  rvk_bench::GrayFrame g;
  std::vector<uint8_t> cns;
  std::vector<rvk_ball_candidate> cands;
  rvk_ball_table* table = nullptr;
  Fixture() {
    g = rvk_bench::load_gray(kW, kH,
                             "htwk_ChinaTest2015GAB03B_AnyBallTest3_00070111_U_640x480.yuyv");
    cns.resize(2 * kW * kH);
    rvk_cns(g.y.data(), kW, kW, kH, nullptr, cns.data(), 2 * kW);
    std::mt19937 rng(7);
    for (int i = 0; i < 64; ++i) {
      const bool near = i % 4 == 0;
      const double x =
          near ? 543 + static_cast<int>(rng() % 21) - 10 : 40 + static_cast<int>(rng() % (kW - 80));
      const double y =
          near ? 295 + static_cast<int>(rng() % 21) - 10 : 40 + static_cast<int>(rng() % (kH - 80));
      cands.push_back({x, y, static_cast<double>(kR)});
    }
    rvk_ball_table_create(&table);
    for (int i = 0; i < 10000; ++i) rvk_ball_table_insert(table, rng() & 0xFFFFFu);
  }
};

Fixture& fx() {
  static Fixture f;
  return f;
}

rvk_ball_fit_candidate fit_cand(const rvk_ball_candidate& c) {
  return {static_cast<int>(c.cx), static_cast<int>(c.cy), kRmin, kRmax, kS};
}

void bm_fit(benchmark::State& state, int32_t isa) {
  rvk_bench::ScopedIsa scoped(isa);
  Fixture& f = fx();
  rvk_ball_fit_result r;
  r.struct_size = sizeof r;
  size_t k = 0;
  for (auto _ : state) {
    const rvk_ball_fit_candidate c = fit_cand(f.cands[k++ % f.cands.size()]);
    rvk_ball_fit(f.cns.data(), 2 * kW, kW, kH, &c, &r, nullptr, 0);
    benchmark::DoNotOptimize(r.response);
  }
  state.counters["evals_per_ns"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kEvals * 1e-9, benchmark::Counter::kIsRate);
}

// The textbook loop: per radius, centre and point, bounds check, v, floor(v^2 / 65536).
void bm_scalar(benchmark::State& state) {
  Fixture& f = fx();
  const double pi = 3.14159265358979323846;
  size_t k = 0;
  for (auto _ : state) {
    const rvk_ball_fit_candidate c = fit_cand(f.cands[k++ % f.cands.size()]);
    uint32_t best = 0;
    for (int r = c.radius_min; r <= c.radius_max; ++r) {
      int ox[64], oy[64], nx[64], ny[64];
      for (int p = 0; p < 64; ++p) {
        const double a = 2 * pi * p / 64;
        ox[p] = static_cast<int>(std::lround(r * std::cos(a)));
        oy[p] = static_cast<int>(std::lround(r * std::sin(a)));
        nx[p] = static_cast<int>(std::lround(90 * std::cos(a)));
        ny[p] = static_cast<int>(std::lround(90 * std::sin(a)));
      }
      for (int dy = -c.half_window; dy <= c.half_window; ++dy)
        for (int dx = -c.half_window; dx <= c.half_window; ++dx) {
          uint32_t R = 0;
          for (int p = 0; p < 64; ++p) {
            const int x = c.x + dx + ox[p], y = c.y + dy + oy[p];
            if (x < 0 || y < 0 || x >= kW || y >= kH) continue;
            const uint8_t* px = f.cns.data() + 2 * (static_cast<size_t>(y) * kW + x);
            const int v = (px[0] - 128) * nx[p] + (px[1] - 128) * ny[p];
            R += static_cast<uint32_t>(v * v) >> 16;
          }
          best = R > best ? R : best;
        }
    }
    benchmark::DoNotOptimize(best);
  }
  state.counters["evals_per_ns"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kEvals * 1e-9, benchmark::Counter::kIsRate);
}

void bm_detect(benchmark::State& state, int32_t isa) {
  rvk_bench::ScopedIsa scoped(isa);
  Fixture& f = fx();
  int64_t bytes = 0;
  rvk_ball_detect_scratch_bytes(kW, kH, &bytes);
  std::vector<uint8_t> scratch(static_cast<size_t>(bytes));
  rvk_ball_detect_params p;
  p.struct_size = sizeof p;
  rvk_ball_detect_params_default(&p);
  p.window_percent = 70;  // S = 14
  p.radius_percent = 10;  // radii 18 ... 22
  rvk_ball_detect_result r;
  r.struct_size = sizeof r;
  size_t k = 0;
  for (auto _ : state) {
    rvk_ball_detect(f.g.y.data(), kW, kW, kH, f.table, &f.cands[k++ % f.cands.size()], &p,
                    scratch.data(), bytes, &r);
    benchmark::DoNotOptimize(r.verdict);
  }
  state.counters["us_per_candidate"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The kernel's paths on this CPU: bench_util's list, plus AVX-512 where bench_util's ISA list
// does not have it yet (the integrator adds it there).
std::vector<int32_t> fit_isas() {
  std::vector<int32_t> isas = rvk_bench::kernel_isas(RVK_KERNEL_BALL_FIT);
  bool have = false;
  for (int32_t isa : isas) have |= isa == RVK_ISA_AVX512;
  const int32_t saved = rvk_get_isa();
  if (!have && (rvk_isas_supported() & static_cast<uint32_t>(RVK_ISA_AVX512)) &&
      rvk_set_isa(RVK_ISA_AVX512) == RVK_OK &&
      rvk_selected_isa(RVK_KERNEL_BALL_FIT) == RVK_ISA_AVX512)
    isas.push_back(RVK_ISA_AVX512);
  rvk_set_isa(saved);
  return isas;
}

}  // namespace

int main(int argc, char** argv) {
  rvk_bench::add_banner("ball_fit", RVK_KERNEL_BALL_FIT);
  rvk_bench::add_context("ball_fit_content", fx().g.source + ", 64 candidates, r 20");
  for (int32_t isa : fit_isas())
    benchmark::RegisterBenchmark(("ball_fit/circle/" + std::string(rvk_isa_name(isa))).c_str(),
                                 bm_fit, isa)
        ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("ball_fit/scalar_loop", bm_scalar)->Unit(benchmark::kMicrosecond);
  for (int32_t isa : fit_isas())
    benchmark::RegisterBenchmark(("ball_detect/" + std::string(rvk_isa_name(isa))).c_str(),
                                 bm_detect, isa)
        ->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
