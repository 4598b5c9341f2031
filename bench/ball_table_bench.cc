// Ball-table generation (rvk beside the straightforward reference generator of
// tests/ball_table_reference.h) and lookups. Times are wall clock; the CPU column of the rvk
// rows is the whole process's (all threads), so on a busy machine compare CPU of 1t rows. Names: ball_table_generate/<grid>/<impl>/<n>t,
// ball_table_lookup/single, ball_table_lookup/batch/<n>. The texture is
// ../shared/data/real/texture/bhuman_textures-ball.png (RVK_SHARED_DIR overrides ../shared).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "kernels/dispatch/dispatch.h"
#include "bench/support/bench_util.h"
#include "rvk/rvk.h"
#include "tests/ball_table_reference.h"

namespace rvk {
uint32_t ball_table_isa_paths();  // kernels/api/ball_table_api.cc
}

namespace {

const ball_ref::Texture* texture() {
  static ball_ref::Texture t;
  static bool tried = false, ok = false;
  if (!tried) {
    tried = true;
#ifdef RVK_WITH_PNG
    const char* env = std::getenv("RVK_SHARED_DIR");
    const std::string dir = env ? env : RVK_DEFAULT_SHARED_DIR;
    ok = ball_ref::load_png_red(dir + "/data/real/texture/bhuman_textures-ball.png", &t);
#endif
  }
  return ok ? &t : nullptr;
}

rvk_ball_texture rvk_texture(const ball_ref::Texture& t) {
  rvk_ball_texture r{};
  r.struct_size = sizeof r;
  r.width = t.w;
  r.height = t.h;
  r.data = t.gray.data();
  r.stride = t.w;
  return r;
}

struct GridSpec {
  const char* name;
  int preset;  // or 0: a uniform grid below
  double min, max, step;
};
const GridSpec kGrids[] = {{"1deg", RVK_BALL_GRID_FULL_1DEG, 0, 0, 0},
                           {"bhuman2016", RVK_BALL_GRID_BHUMAN2016, 0, 0, 0},
                           {"6deg", 0, -180, 179, 6}};

rvk_ball_grid make_grid(const GridSpec& s) {
  rvk_ball_grid g;
  if (s.preset) {
    g.struct_size = sizeof g;
    rvk_ball_grid_preset(s.preset, &g);
  } else {
    g.struct_size = sizeof g;
    rvk_ball_grid_preset(RVK_BALL_GRID_FULL_1DEG, &g);
    g.a_min_deg = g.b_min_deg = g.c_min_deg = s.min;
    g.a_max_deg = g.b_max_deg = g.c_max_deg = s.max;
    g.a_step_deg = g.b_step_deg = g.c_step_deg = s.step;
  }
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

void BM_generate_rvk(benchmark::State& st, GridSpec spec, int threads) {
  const ball_ref::Texture* t = texture();
  if (!t) return st.SkipWithError("ball texture (../shared) not found");
  const rvk_ball_texture tex = rvk_texture(*t);
  const rvk_ball_grid g = make_grid(spec);
  rvk_ball_table* table = nullptr;
  rvk_ball_table_create(&table);
  uint32_t count = 0;
  for (auto _ : st) {
    if (rvk_ball_table_generate(table, &tex, &g, threads, nullptr, nullptr) != RVK_OK)
      return st.SkipWithError("generate failed");
  }
  rvk_ball_table_count(table, &count);
  st.counters["patterns"] = count;
  st.SetLabel(rvk_isa_name(rvk::pick_isa(rvk::ball_table_isa_paths())));
  rvk_ball_table_destroy(table);
}

void BM_generate_reference(benchmark::State& st, GridSpec spec) {
  const ball_ref::Texture* t = texture();
  if (!t) return st.SkipWithError("ball texture (../shared) not found");
  const ball_ref::Grid g = ref_grid(make_grid(spec));
  auto white = [t](double x, double y, double z) { return ball_ref::texture_white(*t, x, y, z); };
  uint32_t count = 0;
  for (auto _ : st) count = ball_ref::count(ball_ref::generate(g, white, 1));
  st.counters["patterns"] = count;
}

void BM_lookup_single(benchmark::State& st) {
  rvk_ball_table* table = nullptr;
  rvk_ball_table_create(&table);
  std::mt19937 rng(1);
  for (int i = 0; i < 9608; ++i) rvk_ball_table_insert(table, rng() & 0xFFFFF);
  std::vector<uint32_t> q(4096);
  for (auto& v : q) v = rng() & 0xFFFFF;
  size_t i = 0;
  int64_t hits = 0;
  for (auto _ : st) {
    int32_t found = 0;
    rvk_ball_table_contains(table, q[i++ & 4095], &found);
    hits += found;
  }
  benchmark::DoNotOptimize(hits);
  st.SetItemsProcessed(st.iterations());
  rvk_ball_table_destroy(table);
}

void BM_lookup_batch(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  rvk_ball_table* table = nullptr;
  rvk_ball_table_create(&table);
  std::mt19937 rng(1);
  for (int i = 0; i < 9608; ++i) rvk_ball_table_insert(table, rng() & 0xFFFFF);
  std::vector<uint32_t> q(n);
  for (auto& v : q) v = rng() & 0xFFFFF;
  std::vector<uint8_t> found(n);
  for (auto _ : st) {
    rvk_ball_table_contains_batch(table, q.data(), n, found.data());
    benchmark::DoNotOptimize(found.data());
  }
  st.SetItemsProcessed(st.iterations() * n);
  rvk_ball_table_destroy(table);
}

void register_all() {
  for (const GridSpec& s : kGrids) {
    const std::string base = std::string("ball_table_generate/") + s.name;
    benchmark::RegisterBenchmark((base + "/reference/1t").c_str(), BM_generate_reference, s)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1)
        ->UseRealTime();
    for (int t : {1, 2})
      benchmark::RegisterBenchmark((base + "/rvk/" + std::to_string(t) + "t").c_str(),
                                   BM_generate_rvk, s, t)
          ->Unit(benchmark::kMillisecond)
          ->MinTime(0.5)
          ->UseRealTime()
          ->MeasureProcessCPUTime();
  }
  benchmark::RegisterBenchmark("ball_table_lookup/single", BM_lookup_single);
  for (int n : {20, 1024, 65536})
    benchmark::RegisterBenchmark("ball_table_lookup/batch", BM_lookup_batch)->Arg(n);
}

}  // namespace

int main(int argc, char** argv) {
  rvk_bench::add_banner("ball_table", RVK_KERNEL_BALL_TABLE);
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
