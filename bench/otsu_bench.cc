// Histogram and Otsu (SPEC §4) per ISA x size on the Y plane of real NAO frames (a synthetic
// plane when ../shared is absent), beside memcpy of the plane and OpenCV (single-threaded):
//
//   histogram/<isa>/<W>x<H>            rvk_histogram
//   otsu_plane/<isa>/<W>x<H>           rvk_otsu_plane (histogram + exact threshold search)
//   otsu_plane_binarize/<isa>/<W>x<H>  rvk_otsu_plane + cv::threshold(THRESH_BINARY, t): the
//                                      same work as OpenCV's Otsu call, which also writes the
//                                      binary image
//   histogram_scratch/<W>x<H>          rvk_histogram_with_scratch (pair table, one kernel for
//                                      every ISA)
//   otsu_plane_scratch/<W>x<H>         rvk_otsu_plane_with_scratch
//   otsu_histogram                     rvk_otsu_histogram alone (256-bin search)
//   otsu_samples/20                    rvk_otsu_samples on 20 values (the ball check)
//   opencv_calcHist/<W>x<H>, opencv_threshold_otsu/<W>x<H>, memcpy/<W>x<H>
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "bench/support/bench_util.h"
#include "rvk/rvk.h"

#if defined(RVK_WITH_ORACLES)
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#endif

namespace {

using Plane = rvk_bench::GrayFrame;

// Y of the standard frame of this size, but at 640x480 the berlinunited frame, as in every Otsu
// run so far, so the README's figures stay comparable.
Plane load_plane(int32_t w, int32_t h) {
  std::string preferred = w == 640 && h == 480 ? "berlinunited_green-src_640x480.yuyv" : "";
  for (const rvk_bench::SizeSpec& sz : rvk_bench::standard_sizes())
    if (preferred.empty() && sz.width == w && sz.height == h) preferred = sz.preferred;
  return rvk_bench::load_gray(w, h, preferred);
}

std::vector<Plane>& planes() {
  static std::vector<Plane> v;
  return v;
}

void counters(benchmark::State& s, const Plane& p) {
  s.SetBytesProcessed(s.iterations() * static_cast<int64_t>(p.y.size()));
  s.SetItemsProcessed(s.iterations() * static_cast<int64_t>(p.y.size()));
  s.SetLabel(p.source);
}

struct IsaScope {
  int32_t saved;
  bool ok;
  explicit IsaScope(int32_t isa) : saved(rvk_get_isa()), ok(rvk_set_isa(isa) == RVK_OK) {}
  ~IsaScope() { rvk_set_isa(saved); }
};

void bm_histogram(benchmark::State& s, const Plane* p, int32_t isa) {
  IsaScope scope(isa);
  if (!scope.ok || rvk_selected_isa(RVK_KERNEL_HISTOGRAM) != isa) return s.SkipWithError("no ISA");
  uint32_t hist[256];
  for (auto _ : s) {
    rvk_histogram(p->y.data(), p->width, p->width, p->height, nullptr, hist);
    benchmark::DoNotOptimize(hist);
    benchmark::ClobberMemory();
  }
  counters(s, *p);
}

void bm_otsu_plane(benchmark::State& s, const Plane* p, int32_t isa) {
  IsaScope scope(isa);
  if (!scope.ok || rvk_selected_isa(RVK_KERNEL_HISTOGRAM) != isa) return s.SkipWithError("no ISA");
  rvk_otsu_result r;
  r.struct_size = sizeof r;
  for (auto _ : s) {
    rvk_otsu_plane(p->y.data(), p->width, p->width, p->height, nullptr, &r);
    benchmark::DoNotOptimize(r);
  }
  counters(s, *p);
}

void bm_histogram_scratch(benchmark::State& s, const Plane* p) {
  std::vector<uint8_t> scratch(static_cast<size_t>(rvk_histogram_scratch_bytes()));
  uint32_t hist[256];
  for (auto _ : s) {
    rvk_histogram_with_scratch(p->y.data(), p->width, p->width, p->height, nullptr, hist,
                               scratch.data(), static_cast<int64_t>(scratch.size()));
    benchmark::DoNotOptimize(hist);
    benchmark::ClobberMemory();
  }
  counters(s, *p);
}

void bm_otsu_plane_scratch(benchmark::State& s, const Plane* p) {
  std::vector<uint8_t> scratch(static_cast<size_t>(rvk_histogram_scratch_bytes()));
  rvk_otsu_result r;
  r.struct_size = sizeof r;
  for (auto _ : s) {
    rvk_otsu_plane_with_scratch(p->y.data(), p->width, p->width, p->height, nullptr, &r,
                                scratch.data(), static_cast<int64_t>(scratch.size()));
    benchmark::DoNotOptimize(r);
  }
  counters(s, *p);
}

void bm_otsu_histogram(benchmark::State& s, const Plane* p) {
  uint32_t hist[256];
  rvk_histogram(p->y.data(), p->width, p->width, p->height, nullptr, hist);
  rvk_otsu_result r;
  r.struct_size = sizeof r;
  for (auto _ : s) {
    rvk_otsu_histogram(hist, &r);
    benchmark::DoNotOptimize(r);
  }
}

void bm_otsu_samples(benchmark::State& s) {
  std::mt19937 rng(9);
  uint8_t v[20];
  for (auto& x : v) x = static_cast<uint8_t>(rng() % 2 ? 30 + rng() % 40 : 180 + rng() % 60);
  rvk_otsu_result r;
  r.struct_size = sizeof r;
  for (auto _ : s) {
    benchmark::DoNotOptimize(v);
    rvk_otsu_samples(v, 20, &r);
    benchmark::DoNotOptimize(r);
  }
}

void bm_memcpy(benchmark::State& s, const Plane* p) {
  std::vector<uint8_t> dst(p->y.size());
  for (auto _ : s) {
    std::memcpy(dst.data(), p->y.data(), p->y.size());
    benchmark::DoNotOptimize(dst.data());
    benchmark::ClobberMemory();
  }
  counters(s, *p);
}

#if defined(RVK_WITH_ORACLES)
void bm_otsu_plane_binarize(benchmark::State& s, const Plane* p, int32_t isa) {
  IsaScope scope(isa);
  if (!scope.ok || rvk_selected_isa(RVK_KERNEL_HISTOGRAM) != isa) return s.SkipWithError("no ISA");
  cv::setNumThreads(1);
  const cv::Mat src(p->height, p->width, CV_8UC1, const_cast<uint8_t*>(p->y.data()));
  cv::Mat dst(p->height, p->width, CV_8UC1);
  rvk_otsu_result r;
  r.struct_size = sizeof r;
  for (auto _ : s) {
    rvk_otsu_plane(p->y.data(), p->width, p->width, p->height, nullptr, &r);
    cv::threshold(src, dst, r.threshold, 255, cv::THRESH_BINARY);
    benchmark::DoNotOptimize(dst.data);
    benchmark::ClobberMemory();
  }
  counters(s, *p);
}

void bm_cv_threshold_otsu(benchmark::State& s, const Plane* p) {
  cv::setNumThreads(1);
  const cv::Mat src(p->height, p->width, CV_8UC1, const_cast<uint8_t*>(p->y.data()));
  cv::Mat dst(p->height, p->width, CV_8UC1);
  for (auto _ : s) {
    const double t = cv::threshold(src, dst, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    benchmark::DoNotOptimize(t);
    benchmark::DoNotOptimize(dst.data);
    benchmark::ClobberMemory();
  }
  counters(s, *p);
}

void bm_cv_calc_hist(benchmark::State& s, const Plane* p) {
  cv::setNumThreads(1);
  const cv::Mat src(p->height, p->width, CV_8UC1, const_cast<uint8_t*>(p->y.data()));
  const int channels[] = {0}, size[] = {256};
  const float range[] = {0, 256};
  const float* ranges[] = {range};
  cv::Mat hist;
  for (auto _ : s) {
    cv::calcHist(&src, 1, channels, cv::Mat(), hist, 1, size, ranges);
    benchmark::DoNotOptimize(hist.data);
    benchmark::ClobberMemory();
  }
  counters(s, *p);
}
#endif

void register_all() {
  const int sizes[][2] = {{320, 240}, {640, 480}, {1280, 960}};
  for (const auto& sz : sizes) planes().push_back(load_plane(sz[0], sz[1]));
  const std::pair<int32_t, const char*> isas[] = {
      {RVK_ISA_PORTABLE, "portable"}, {RVK_ISA_SSSE3, "ssse3"}, {RVK_ISA_AVX2, "avx2"}};
  for (const Plane& p : planes()) {
    const std::string dims = std::to_string(p.width) + "x" + std::to_string(p.height);
    for (const auto& isa : isas) {
      if (!(rvk_isas_supported() & static_cast<uint32_t>(isa.first))) continue;
      benchmark::RegisterBenchmark(("histogram/" + std::string(isa.second) + "/" + dims).c_str(),
                                   bm_histogram, &p, isa.first);
      benchmark::RegisterBenchmark(("otsu_plane/" + std::string(isa.second) + "/" + dims).c_str(),
                                   bm_otsu_plane, &p, isa.first);
#if defined(RVK_WITH_ORACLES)
      benchmark::RegisterBenchmark(
          ("otsu_plane_binarize/" + std::string(isa.second) + "/" + dims).c_str(),
          bm_otsu_plane_binarize, &p, isa.first);
#endif
    }
    benchmark::RegisterBenchmark(("histogram_scratch/" + dims).c_str(), bm_histogram_scratch, &p);
    benchmark::RegisterBenchmark(("otsu_plane_scratch/" + dims).c_str(), bm_otsu_plane_scratch, &p);
#if defined(RVK_WITH_ORACLES)
    benchmark::RegisterBenchmark(("opencv_calcHist/" + dims).c_str(), bm_cv_calc_hist, &p);
    benchmark::RegisterBenchmark(("opencv_threshold_otsu/" + dims).c_str(), bm_cv_threshold_otsu,
                                 &p);
#endif
    benchmark::RegisterBenchmark(("memcpy/" + dims).c_str(), bm_memcpy, &p);
  }
  benchmark::RegisterBenchmark("otsu_histogram", bm_otsu_histogram, &planes()[1]);
  benchmark::RegisterBenchmark("otsu_samples/20", bm_otsu_samples);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  register_all();
  rvk_bench::add_banner("histogram", RVK_KERNEL_HISTOGRAM);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
