// Ball check: microseconds per candidate (target <= 1 us), single calls and batches, image
// and camera model. Names: ball_check/image/<n> (n single calls per iteration),
// ball_check/image_batch/<n> (one batch of n), ball_check/camera/<n>, ball_check/camera_batch/<n>.
// The counter per_candidate is the CPU time per candidate in seconds. Content: a deterministic 640x480
// gray image of random dark/mid/bright blocks (so most candidates reach the contrast and
// pattern steps), a table of 10000 random patterns, random candidates (r 8...40 px).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "bench/support/bench_util.h"
#include "rvk/rvk.h"

namespace {

constexpr int kW = 640, kH = 480;

struct Fixture {
  std::vector<uint8_t> gray;
  rvk_ball_table* table = nullptr;
  std::vector<rvk_ball_candidate> cands;
  std::vector<rvk_ball_candidate_3d> cands3;
  rvk_camera cam{};

  Fixture() {
    std::mt19937 rng(42);
    gray.resize(kW * kH);
    const int levels[4] = {20, 70, 140, 230};
    for (int by = 0; by < kH; by += 6)
      for (int bx = 0; bx < kW; bx += 6) {
        const int v = levels[rng() % 4];
        for (int y = by; y < by + 6 && y < kH; ++y)
          for (int x = bx; x < bx + 6 && x < kW; ++x)
            gray[y * kW + x] = static_cast<uint8_t>(v + rng() % 8);
      }
    rvk_ball_table_create(&table);
    for (int i = 0; i < 10000; ++i) rvk_ball_table_insert(table, rng() & 0xFFFFFu);
    std::uniform_real_distribution<double> ux(45, kW - 45), uy(45, kH - 45), ur(8, 40);
    for (int i = 0; i < 4096; ++i) cands.push_back({ux(rng), uy(rng), ur(rng)});
    cam.struct_size = sizeof cam;
    cam.fx = cam.fy = 560;
    cam.cx = kW / 2.0;
    cam.cy = kH / 2.0;
    const double U[9] = {0, 0, 1, -1, 0, 0, 0, -1, 0};
    std::memcpy(cam.cam_to_upright, U, sizeof U);
    std::uniform_real_distribution<double> ua(-0.45, 0.45), ud(0.8, 4);
    for (int i = 0; i < 4096; ++i) {
      const double d = ud(rng), lon = ua(rng), lat = ua(rng) * 0.8;
      cands3.push_back(
          {d * std::sin(lon), d * std::sin(lat), d * std::cos(lon) * std::cos(lat), 0.05});
    }
  }
  ~Fixture() { rvk_ball_table_destroy(table); }
};

Fixture& fx() {
  static Fixture f;
  return f;
}

void set_counters(benchmark::State& state, int64_t n) {
  state.SetItemsProcessed(state.iterations() * n);
  // Seconds per candidate (printed with an SI prefix, e.g. 250n = 0.25 us).
  state.counters["per_candidate"] =
      benchmark::Counter(static_cast<double>(state.iterations() * n),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Image(benchmark::State& state) {
  Fixture& f = fx();
  const int n = static_cast<int>(state.range(0));
  rvk_ball_check_result r;
  r.struct_size = sizeof r;
  int accepted = 0;
  for (auto _ : state) {
    for (int k = 0; k < n; ++k) {
      rvk_ball_check(f.gray.data(), kW, kW, kH, f.table, &f.cands[k], nullptr, &r);
      accepted += r.verdict == RVK_BALL_ACCEPTED;
    }
    benchmark::DoNotOptimize(accepted);
  }
  set_counters(state, n);
}

void BM_ImageBatch(benchmark::State& state) {
  Fixture& f = fx();
  const int n = static_cast<int>(state.range(0));
  rvk_ball_check_result init;
  init.struct_size = sizeof init;
  std::vector<rvk_ball_check_result> r(n, init);
  for (auto _ : state) {
    rvk_ball_check_batch(f.gray.data(), kW, kW, kH, f.table, f.cands.data(), n, nullptr, r.data());
    benchmark::DoNotOptimize(r.data());
  }
  set_counters(state, n);
  int verdicts[5] = {};
  for (const auto& x : r) ++verdicts[x.verdict];
  state.counters["frac_reaching_pattern_step"] =
      static_cast<double>(verdicts[RVK_BALL_ACCEPTED] + verdicts[RVK_BALL_REJECT_PATTERN]) / n;
}

void BM_Camera(benchmark::State& state) {
  Fixture& f = fx();
  const int n = static_cast<int>(state.range(0));
  rvk_ball_check_result r;
  r.struct_size = sizeof r;
  int accepted = 0;
  for (auto _ : state) {
    for (int k = 0; k < n; ++k) {
      rvk_ball_check_camera(f.gray.data(), kW, kW, kH, f.table, &f.cam, &f.cands3[k], nullptr, &r);
      accepted += r.verdict == RVK_BALL_ACCEPTED;
    }
    benchmark::DoNotOptimize(accepted);
  }
  set_counters(state, n);
}

void BM_CameraBatch(benchmark::State& state) {
  Fixture& f = fx();
  const int n = static_cast<int>(state.range(0));
  rvk_ball_check_result init;
  init.struct_size = sizeof init;
  std::vector<rvk_ball_check_result> r(n, init);
  for (auto _ : state) {
    rvk_ball_check_camera_batch(f.gray.data(), kW, kW, kH, f.table, &f.cam, f.cands3.data(), n,
                                nullptr, r.data());
    benchmark::DoNotOptimize(r.data());
  }
  set_counters(state, n);
}

BENCHMARK(BM_Image)->Name("ball_check/image")->Arg(1)->Arg(64)->Arg(1024);
BENCHMARK(BM_ImageBatch)->Name("ball_check/image_batch")->Arg(1)->Arg(64)->Arg(1024);
BENCHMARK(BM_Camera)->Name("ball_check/camera")->Arg(1)->Arg(64)->Arg(1024);
BENCHMARK(BM_CameraBatch)->Name("ball_check/camera_batch")->Arg(1)->Arg(64)->Arg(1024);

}  // namespace

int main(int argc, char** argv) {
  rvk_bench::add_banner("ball_check", RVK_KERNEL_BALL_CHECK);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
