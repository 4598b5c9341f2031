// The YUV 4:2:2 split (SPEC §1) per mode x ISA x size on real NAO frames, beside memcpy of the
// input bytes and the peers that produce the gray plane (libyuv YUY2ToY, OpenCV
// COLOR_YUV2GRAY_YUY2, single-threaded). Names follow bench/support/bench_util.h:
//
//   split/{gray,gray_class,all}/<isa>/<W>x<H>, memcpy/<W>x<H>, libyuv_YUY2ToY/<W>x<H>,
//   opencv_YUV2GRAY_YUY2/<W>x<H>
//
// Cold input (as the camera's DMA leaves a frame): split/all_cold/<isa>/<W>x<H> (every SIMD
// path, all four outputs) and memcpy_cold/<W>x<H> read the next frame of a ring of copies
// larger than 64 MiB (bench_util's ColdRing) in every iteration; outputs stay the same buffers.
//
// Run:  rvk_split_bench --benchmark_out=split.json --benchmark_out_format=json
//       /usr/bin/python3 bench/report.py split.json
#include <algorithm>
#include <benchmark/benchmark.h>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "bench/support/bench_util.h"
#include "rvk/rvk.h"

#if defined(RVK_WITH_ORACLES)
#include <libyuv.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#endif

namespace {

using rvk_bench::Buffer;
using rvk_bench::Frame;

struct Mode {
  const char* name;
  bool cls, sat_hue;
};
constexpr Mode kAllFour = {"all", true, true};
constexpr Mode kModes[] = {{"gray", false, false}, {"gray_class", true, false}, kAllFour};

// Frames live for the whole run; benchmarks refer to them by pointer.
std::vector<Frame>& frames() {
  static std::vector<Frame> f;
  return f;
}

// A private copy of the input in an aligned buffer (the frame vector's alignment is chance).
Buffer input_copy(const Frame& f) {
  Buffer b(f.yuyv.size());
  std::memcpy(b.data(), f.yuyv.data(), f.yuyv.size());
  return b;
}

void set_counters(benchmark::State& state, const Frame& f) {
  const int64_t px = static_cast<int64_t>(f.width) * f.height;
  state.SetBytesProcessed(state.iterations() * 2 * px);
  state.SetItemsProcessed(state.iterations() * px);
}

// cold: every iteration reads the next frame of a ColdRing instead of the same buffer.
void bm_split(benchmark::State& state, const Frame* f, Mode mode, int32_t isa, bool cold) {
  rvk_bench::ScopedIsa scoped(isa);
  if (!scoped.ok() || rvk_selected_isa(RVK_KERNEL_SPLIT) != isa) {
    state.SkipWithError("ISA path not available");
    return;
  }
  const int32_t w = f->width, h = f->height;
  const size_t n = static_cast<size_t>(w) * h;
  Buffer src = input_copy(*f), gray(n), cls(n), sat(n), hue(n);
  std::unique_ptr<rvk_bench::ColdRing> ring;
  if (cold) ring = std::make_unique<rvk_bench::ColdRing>(f->yuyv.data(), f->yuyv.size());
  for (auto _ : state) {
    const uint8_t* in = cold ? ring->next() : src.data();
    const int32_t st = rvk_yuv422_split(
        in, 2 * w, w, h, RVK_FORMAT_YUYV, nullptr, gray.data(), w, mode.cls ? cls.data() : nullptr,
        w, mode.sat_hue ? sat.data() : nullptr, w, mode.sat_hue ? hue.data() : nullptr, w);
    if (st != RVK_OK) {
      state.SkipWithError(rvk_status_string(st));
      break;
    }
    benchmark::DoNotOptimize(gray.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, *f);
}

void bm_memcpy(benchmark::State& state, const Frame* f, bool cold) {
  Buffer src = input_copy(*f), dst(f->yuyv.size());
  std::unique_ptr<rvk_bench::ColdRing> ring;
  if (cold) ring = std::make_unique<rvk_bench::ColdRing>(f->yuyv.data(), f->yuyv.size());
  for (auto _ : state) {
    std::memcpy(dst.data(), cold ? ring->next() : src.data(), src.size());
    benchmark::DoNotOptimize(dst.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, *f);
}

#if defined(RVK_WITH_ORACLES)
void bm_libyuv(benchmark::State& state, const Frame* f) {
  const int32_t w = f->width, h = f->height;
  Buffer src = input_copy(*f), gray(static_cast<size_t>(w) * h);
  for (auto _ : state) {
    libyuv::YUY2ToY(src.data(), 2 * w, gray.data(), w, w, h);
    benchmark::DoNotOptimize(gray.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, *f);
}

void bm_opencv(benchmark::State& state, const Frame* f) {
  const int32_t w = f->width, h = f->height;
  Buffer src = input_copy(*f), gray(static_cast<size_t>(w) * h);
  const cv::Mat in(h, w, CV_8UC2, src.data());
  cv::Mat out(h, w, CV_8UC1, gray.data());  // preallocated: cvtColor writes in place
  for (auto _ : state) {
    cv::cvtColor(in, out, cv::COLOR_YUV2GRAY_YUY2);
    benchmark::DoNotOptimize(out.data);
    benchmark::ClobberMemory();
  }
  if (out.data != gray.data()) state.SkipWithError("cvtColor reallocated its output");
  set_counters(state, *f);
}

// The peers must do the same job: their gray planes must equal rvk's.
std::string check_peers(const Frame& f) {
  const int32_t w = f.width, h = f.height;
  const size_t n = static_cast<size_t>(w) * h;
  std::vector<uint8_t> ours(n), yuv(n), ocv(n);
  if (rvk_yuv422_split(f.yuyv.data(), 2 * w, w, h, RVK_FORMAT_YUYV, nullptr, ours.data(), w,
                       nullptr, 0, nullptr, 0, nullptr, 0) != RVK_OK)
    return "rvk split failed";
  libyuv::YUY2ToY(f.yuyv.data(), 2 * w, yuv.data(), w, w, h);
  cv::Mat out(h, w, CV_8UC1, ocv.data());
  cv::cvtColor(cv::Mat(h, w, CV_8UC2, const_cast<uint8_t*>(f.yuyv.data())), out,
               cv::COLOR_YUV2GRAY_YUY2);
  if (ours != yuv) return "libyuv gray differs";
  if (ours != ocv) return "opencv gray differs";
  return "ok";
}
#endif

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> storage;
  std::vector<char*> args = rvk_bench::default_min_time(argc, argv, "0.2", &storage);
  int n_args = static_cast<int>(args.size()) - 1;
  benchmark::Initialize(&n_args, args.data());
  if (benchmark::ReportUnrecognizedArguments(n_args, args.data())) return 1;
#if defined(RVK_WITH_ORACLES)
  cv::setNumThreads(1);
#endif

  std::vector<Frame>& fr = frames();
  for (const rvk_bench::SizeSpec& s : rvk_bench::standard_sizes())
    fr.push_back(rvk_bench::load_frame(s.width, s.height, s.preferred));
  rvk_bench::add_banner("split", RVK_KERNEL_SPLIT, fr);
#if defined(RVK_WITH_ORACLES)
  std::string checks;
  for (const Frame& f : fr)
    checks += (checks.empty() ? "" : "; ") + rvk_bench::size_name(f.width, f.height) + ": " +
              check_peers(f);
  rvk_bench::add_context("peer_gray_equals_rvk", checks);
  rvk_bench::add_context("opencv", std::string(CV_VERSION) + ", cv::setNumThreads(1)");
#else
  rvk_bench::add_context("peers", "built without RVK_WITH_ORACLES: no libyuv/OpenCV");
#endif

  std::vector<int32_t> isas = rvk_bench::kernel_isas(RVK_KERNEL_SPLIT);
  // AVX-512 rows beside the AVX2 ones (rvk_bench::kernel_isas does not list AVX-512 yet).
  if (std::find(isas.begin(), isas.end(), RVK_ISA_AVX512) == isas.end() &&
      (rvk_isas_supported() & static_cast<uint32_t>(RVK_ISA_AVX512))) {
    rvk_bench::ScopedIsa scoped(RVK_ISA_AVX512);
    if (scoped.ok() && rvk_selected_isa(RVK_KERNEL_SPLIT) == RVK_ISA_AVX512)
      isas.push_back(RVK_ISA_AVX512);
  }
  for (const Frame& f : fr) {
    const std::string size = rvk_bench::size_name(f.width, f.height);
    const Frame* fp = &f;
    for (const Mode& m : kModes)
      for (int32_t isa : isas)
        benchmark::RegisterBenchmark(
            ("split/" + std::string(m.name) + "/" + rvk_isa_name(isa) + "/" + size).c_str(),
            bm_split, fp, m, isa, false);
    benchmark::RegisterBenchmark(("memcpy/" + size).c_str(), bm_memcpy, fp, false);
    for (int32_t isa : isas)
      if (isa != RVK_ISA_PORTABLE)
        benchmark::RegisterBenchmark(
            ("split/all_cold/" + std::string(rvk_isa_name(isa)) + "/" + size).c_str(), bm_split, fp,
            kAllFour, isa, true);
    benchmark::RegisterBenchmark(("memcpy_cold/" + size).c_str(), bm_memcpy, fp, true);
#if defined(RVK_WITH_ORACLES)
    benchmark::RegisterBenchmark(("libyuv_YUY2ToY/" + size).c_str(), bm_libyuv, fp);
    benchmark::RegisterBenchmark(("opencv_YUV2GRAY_YUY2/" + size).c_str(), bm_opencv, fp);
#endif
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
