// HCL table (SPEC §2): build of 2^24 (8/8/8) and 2^18 (6/6/6) tables per ISA and thread count,
// beside a straightforward scalar build (the definition, one cell at a time, in this file);
// apply per ISA and frame size beside the split kernel with all four outputs and memcpy of the
// input bytes. Wall-clock times (UseRealTime) since the build may run threads.
//
//   hcl_build/<isa>/<bits>/<threads>t, hcl_build_scalar_reference/<bits>,
//   hcl_apply/<isa>/<W>x<H>, hcl_planes/portable/<W>x<H>, split_all/<isa>/<W>x<H>, memcpy/<W>x<H>
//
// Frames: bench_util's load_frame (the real 320x240, 640x480, 1280x960 NAO frames of ../shared,
// or rvk's demo frame when it is absent; the label says which). The scalar reference is compiled
// with this file's flags (RVK_CXX_FLAGS, printed in the context), not separately at -O2.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "bench/support/bench_util.h"
#include "rvk/rvk.h"

namespace {

using rvk_bench::Frame;

// The standard frames (bench_util's load_frame), loaded once.
std::vector<Frame>& frames() {
  static std::vector<Frame> f = [] {
    std::vector<Frame> v;
    for (const rvk_bench::SizeSpec& sz : rvk_bench::standard_sizes())
      v.push_back(rvk_bench::load_frame(sz.width, sz.height, sz.preferred));
    return v;
  }();
  return f;
}

// SPEC §2 written out for one cell, the way one would without thinking about speed.
uint8_t scalar_cell(const rvk_hcl_classes& cs, int Y, int U, int V) {
  const int u = U - 128, v = V - 128;
  auto clamp = [](int x) { return x < 0 ? 0 : (x > 255 ? 255 : x); };
  const int R = clamp(Y + ((91881 * v + 32768) >> 16));
  const int G = clamp(Y + ((-22554 * u - 46802 * v + 32768) >> 16));
  const int B = clamp(Y + ((116130 * u + 32768) >> 16));
  const int mx = std::max({R, G, B}), mn = std::min({R, G, B}), d = mx - mn;
  const int L = (mx + mn + 1) >> 1;
  const int C = static_cast<int>(std::floor(
      std::sqrt(static_cast<double>(R * R + G * G + B * B - R * G - G * B - B * R)) + 0.5));
  int H = 0;
  if (d > 0) {
    int t = mx == R ? G - B : (mx == G ? 2 * d + B - R : 4 * d + R - G);
    if (t < 0) t += 6 * d;
    H = ((256 * t + 3 * d) / (6 * d)) % 256;
  }
  for (int k = 0; k < cs.count; ++k) {
    const rvk_hcl_class& c = cs.classes[k];
    const bool h_in =
        c.h_min <= c.h_max ? (H >= c.h_min && H <= c.h_max) : (H >= c.h_min || H <= c.h_max);
    if (h_in && C >= c.c_min && C <= c.c_max && L >= c.l_min && L <= c.l_max)
      return static_cast<uint8_t>(c.id);
  }
  return 0;
}

void scalar_build(const rvk_hcl_classes& cs, int by, int bu, int bv, uint8_t* t) {
  const size_t n = size_t{1} << (by + bu + bv);
  for (size_t i = 0; i < n; ++i) {
    const int yi = static_cast<int>(i >> (bu + bv)),
              ui = static_cast<int>((i >> bv) & ((1u << bu) - 1)),
              vi = static_cast<int>(i & ((1u << bv) - 1));
    auto centre = [](int c, int b) { return (c << (8 - b)) + ((1 << (8 - b)) >> 1); };
    t[i] = scalar_cell(cs, centre(yi, by), centre(ui, bu), centre(vi, bv));
  }
}

struct IsaScope {
  int32_t saved = rvk_get_isa();
  bool ok;
  explicit IsaScope(int32_t isa) : ok(rvk_set_isa(isa) == RVK_OK) {}
  ~IsaScope() { rvk_set_isa(saved); }
};

void bm_build(benchmark::State& st, int32_t isa, int bits, int threads) {
  IsaScope scope(isa);
  if (!scope.ok || rvk_selected_isa(RVK_KERNEL_HCL_BUILD) != isa) {
    st.SkipWithError("ISA not available");
    return;
  }
  rvk_hcl_classes cs;
  cs.struct_size = sizeof cs;
  rvk_hcl_classes_default(&cs);
  std::vector<uint8_t> t(size_t{1} << (3 * bits));
  for (auto _ : st) {
    if (rvk_hcl_table_build(&cs, bits, bits, bits, threads, t.data(), t.size()) != RVK_OK)
      st.SkipWithError("build failed");
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(st.iterations() * static_cast<int64_t>(t.size()));
}

void bm_build_scalar(benchmark::State& st, int bits) {
  rvk_hcl_classes cs;
  cs.struct_size = sizeof cs;
  rvk_hcl_classes_default(&cs);
  std::vector<uint8_t> t(size_t{1} << (3 * bits));
  for (auto _ : st) {
    scalar_build(cs, bits, bits, bits, t.data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(st.iterations() * static_cast<int64_t>(t.size()));
}

void set_counters(benchmark::State& st, const Frame& f) {
  st.SetBytesProcessed(st.iterations() * 2 * f.width * f.height);
  st.SetItemsProcessed(st.iterations() * f.width * f.height);
  st.SetLabel(f.source);
}

void bm_apply(benchmark::State& st, int32_t isa, const Frame* f) {
  IsaScope scope(isa);
  if (!scope.ok || rvk_selected_isa(RVK_KERNEL_HCL_APPLY) != isa) {
    st.SkipWithError("ISA not available");
    return;
  }
  static std::vector<uint8_t> table = [] {
    std::vector<uint8_t> t(1 << 18);
    rvk_hcl_table_build(nullptr, 6, 6, 6, 0, t.data(), t.size());
    return t;
  }();
  std::vector<uint8_t> src = f->yuyv, dst(static_cast<size_t>(f->width) * f->height);
  for (auto _ : st) {
    rvk_hcl_apply(src.data(), 2 * f->width, f->width, f->height, RVK_FORMAT_YUYV, table.data(),
                  table.size(), 6, 6, 6, dst.data(), f->width);
    benchmark::ClobberMemory();
  }
  set_counters(st, *f);
}

void bm_planes(benchmark::State& st, const Frame* f) {
  const size_t n = static_cast<size_t>(f->width) * f->height;
  std::vector<uint8_t> src = f->yuyv, h(n), c(n), l(n);
  for (auto _ : st) {
    rvk_hcl_planes(src.data(), 2 * f->width, f->width, f->height, RVK_FORMAT_YUYV, h.data(),
                   f->width, c.data(), f->width, l.data(), f->width);
    benchmark::ClobberMemory();
  }
  set_counters(st, *f);
}

void bm_split_all(benchmark::State& st, int32_t isa, const Frame* f) {
  IsaScope scope(isa);
  if (!scope.ok || rvk_selected_isa(RVK_KERNEL_SPLIT) != isa) {
    st.SkipWithError("ISA not available");
    return;
  }
  const size_t n = static_cast<size_t>(f->width) * f->height;
  std::vector<uint8_t> src = f->yuyv, g(n), c(n), s(n), h(n);
  for (auto _ : st) {
    rvk_yuv422_split(src.data(), 2 * f->width, f->width, f->height, RVK_FORMAT_YUYV, nullptr,
                     g.data(), f->width, c.data(), f->width, s.data(), f->width, h.data(),
                     f->width);
    benchmark::ClobberMemory();
  }
  set_counters(st, *f);
}

void bm_memcpy(benchmark::State& st, const Frame* f) {
  std::vector<uint8_t> src = f->yuyv, dst(src.size());
  for (auto _ : st) {
    std::memcpy(dst.data(), src.data(), src.size());
    benchmark::ClobberMemory();
  }
  set_counters(st, *f);
}

}  // namespace

int main(int argc, char** argv) {
  const std::pair<int32_t, const char*> isas[] = {{RVK_ISA_PORTABLE, "portable"},
                                                  {RVK_ISA_SSSE3, "ssse3"},
                                                  {RVK_ISA_AVX2, "avx2"},
                                                  {RVK_ISA_AVX512, "avx512"}};
  for (int bits : {8, 6}) {
    const std::string b =
        std::to_string(bits) + "-" + std::to_string(bits) + "-" + std::to_string(bits);
    for (const auto& isa : isas)
      for (int threads : {1, 2})
        benchmark::RegisterBenchmark(
            ("hcl_build/" + std::string(isa.second) + "/" + b + "/" + std::to_string(threads) + "t")
                .c_str(),
            bm_build, isa.first, bits, threads)
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("hcl_build_scalar_reference/" + b).c_str(), bm_build_scalar, bits)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  }
  for (const Frame& f : frames()) {
    const std::string size = std::to_string(f.width) + "x" + std::to_string(f.height);
    for (const auto& isa : isas)
      benchmark::RegisterBenchmark(("hcl_apply/" + std::string(isa.second) + "/" + size).c_str(),
                                   bm_apply, isa.first, &f)
          ->UseRealTime()
          ->Unit(benchmark::kMicrosecond);
    for (const auto& isa : isas)
      benchmark::RegisterBenchmark(("split_all/" + std::string(isa.second) + "/" + size).c_str(),
                                   bm_split_all, isa.first, &f)
          ->UseRealTime()
          ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("hcl_planes/portable/" + size).c_str(), bm_planes, &f)
        ->UseRealTime()
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("memcpy/" + size).c_str(), bm_memcpy, &f)
        ->UseRealTime()
        ->Unit(benchmark::kMicrosecond);
  }
  rvk_bench::add_banner("hcl_apply", RVK_KERNEL_HCL_APPLY);
  uint32_t build_paths = 0;
  for (int32_t isa : rvk_bench::kernel_isas(RVK_KERNEL_HCL_BUILD))
    build_paths |= static_cast<uint32_t>(isa);
  benchmark::AddCustomContext("rvk_hcl_build_paths", rvk_bench::isa_list(build_paths));
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
