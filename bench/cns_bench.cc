// CNS benchmarks (one frame per iteration, single thread):
//   cns/full/<isa>/<W>x<H>        rvk_cns on the Y plane of a real NAO frame
//   cns/rois20x64/<isa>/640x480   rvk_cns_rois, 20 candidate boxes of 64x64
//   memcpy_out/<W>x<H>            memcpy of the W*H*2 output bytes (the baseline)
//   cns/full_cold/<isa>/640x480   rvk_cns, each call on the next frame of a ring of gray frames
//                                 larger than any last-level cache here (256 MiB), as the camera's
//                                 DMA leaves a frame the CPU has not touched; outputs stay hot
//   memcpy_cold/640x480           memcpy of each ring frame (W*H bytes) into one hot buffer: the
//                                 cold rows' baseline
//   opencv_cns_chain/<W>x<H>      OpenCV composed: Sobel x, y, Gaussian 3x3 of I and I^2,
//                                 sqrt, divide, convert, merge (cv::setNumThreads(1))
// After the run a table of ratios to memcpy_out (same run) is printed, with B-Human's
// published figure for context (0.285 ms on the NAO's Atom for the candidates' CNS).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "bench/support/bench_util.h"
#include "rvk/rvk.h"

#ifdef RVK_WITH_ORACLES
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#endif

namespace {

using Gray = rvk_bench::GrayFrame;

// The Y plane of the standard frame of that width.
Gray load_gray(int w) {
  for (const rvk_bench::SizeSpec& sz : rvk_bench::standard_sizes())
    if (sz.width == w) return rvk_bench::load_gray(sz.width, sz.height, sz.preferred);
  std::abort();  // only the standard widths are registered
}

const Gray& frame(int w) {
  static std::map<int, Gray> cache;
  auto it = cache.find(w);
  if (it != cache.end()) return it->second;
  Gray g = load_gray(w);
  benchmark::AddCustomContext("frame_" + std::to_string(g.width) + "x" + std::to_string(g.height),
                              g.source);
  return cache.emplace(w, std::move(g)).first->second;
}

std::string size_name(const Gray& g) {
  return std::to_string(g.width) + "x" + std::to_string(g.height);
}

void set_bytes(benchmark::State& st, const Gray& g) {
  st.SetBytesProcessed(static_cast<int64_t>(st.iterations()) * g.width * g.height * 2);
}

void bm_full(benchmark::State& st, int32_t isa, int w) {
  const Gray& g = frame(w);
  std::vector<uint8_t> out(2 * g.y.size());
  if (rvk_set_isa(isa) != RVK_OK) {
    st.SkipWithError("ISA not supported");
    return;
  }
  for (auto _ : st) {
    rvk_cns(g.y.data(), g.width, g.width, g.height, nullptr, out.data(), 2 * g.width);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  rvk_set_isa(RVK_ISA_AUTO);
  set_bytes(st, g);
}

std::vector<rvk_rect> candidate_boxes(int w, int h) {
  std::vector<rvk_rect> r;  // 20 boxes spread over the frame (some touch its border)
  for (int i = 0; i < 20; ++i)
    r.push_back({(i * 131) % (w - 64), (i * 71 + (i / 5) * 13) % (h - 64), 64, 64});
  r[0].x = 0;
  r[1].y = h - 64;
  return r;
}

void bm_rois(benchmark::State& st, int32_t isa) {
  const Gray& g = frame(640);
  std::vector<uint8_t> out(2 * g.y.size());
  const std::vector<rvk_rect> rects = candidate_boxes(g.width, g.height);
  if (rvk_set_isa(isa) != RVK_OK) {
    st.SkipWithError("ISA not supported");
    return;
  }
  for (auto _ : st) {
    rvk_cns_rois(g.y.data(), g.width, g.width, g.height, nullptr, rects.data(), 20, out.data(),
                 2 * g.width);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  rvk_set_isa(RVK_ISA_AUTO);
  st.SetBytesProcessed(static_cast<int64_t>(st.iterations()) * 20 * 64 * 64 * 2);
}

void bm_memcpy(benchmark::State& st, int w) {
  const Gray& g = frame(w);
  std::vector<uint8_t> a(2 * g.y.size(), 1), b(2 * g.y.size());
  for (auto _ : st) {
    std::memcpy(b.data(), a.data(), a.size());
    benchmark::DoNotOptimize(b.data());
    benchmark::ClobberMemory();
  }
  set_bytes(st, g);
}

// The cold-input ring: copies of the frame's Y plane, kRingBytes in all, one per call in turn.
constexpr size_t kRingBytes = size_t{256} << 20;

struct Ring {
  std::vector<uint8_t> bytes;
  size_t frame = 0, count = 0;
  const uint8_t* at(size_t i) const { return bytes.data() + (i % count) * frame; }
};

const Ring& ring(int w) {
  static std::map<int, Ring> cache;
  auto it = cache.find(w);
  if (it != cache.end()) return it->second;
  const Gray& g = frame(w);
  Ring r;
  r.frame = g.y.size();
  r.count = kRingBytes / r.frame + 1;
  r.bytes.resize(r.frame * r.count);
  for (size_t i = 0; i < r.count; ++i)
    std::memcpy(r.bytes.data() + i * r.frame, g.y.data(), r.frame);
  return cache.emplace(w, std::move(r)).first->second;
}

void bm_full_cold(benchmark::State& st, int32_t isa, int w) {
  const Gray& g = frame(w);
  const Ring& r = ring(w);
  std::vector<uint8_t> out(2 * g.y.size());
  if (rvk_set_isa(isa) != RVK_OK) {
    st.SkipWithError("ISA not supported");
    return;
  }
  size_t i = 0;
  for (auto _ : st) {
    rvk_cns(r.at(i++), g.width, g.width, g.height, nullptr, out.data(), 2 * g.width);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  rvk_set_isa(RVK_ISA_AUTO);
  set_bytes(st, g);
}

void bm_memcpy_cold(benchmark::State& st, int w) {
  const Ring& r = ring(w);
  std::vector<uint8_t> out(r.frame);
  size_t i = 0;
  for (auto _ : st) {
    std::memcpy(out.data(), r.at(i++), r.frame);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetBytesProcessed(static_cast<int64_t>(st.iterations() * r.frame));
}

#ifdef RVK_WITH_ORACLES
// The same job composed from OpenCV calls, in float: (sqrt(2)/16) * 128 * Sobel / sqrt(Var +
// sigma^2), Var = G*(I^2) - (G*I)^2 with G the 3x3 Gaussian [1 2 1]^T [1 2 1] / 16.
void bm_opencv(benchmark::State& st, int w) {
  const Gray& g = frame(w);
  cv::setNumThreads(1);
  const cv::Mat img(g.height, g.width, CV_8U, const_cast<uint8_t*>(g.y.data()));
  cv::Mat f, sx, sy, m, f2, m2, mm, var, sd, gx, gy, ox, oy, out;
  const double scale = 128.0 * std::sqrt(2.0) / 16.0, sigma2 = 100.0;
  for (auto _ : st) {
    img.convertTo(f, CV_32F);
    cv::Sobel(f, sx, CV_32F, 1, 0, 3);
    cv::Sobel(f, sy, CV_32F, 0, 1, 3);
    cv::GaussianBlur(f, m, cv::Size(3, 3), 0);
    cv::multiply(f, f, f2);
    cv::GaussianBlur(f2, m2, cv::Size(3, 3), 0);
    cv::multiply(m, m, mm);
    cv::subtract(m2, mm, var);
    cv::add(var, cv::Scalar(sigma2), var);
    cv::sqrt(var, sd);
    cv::divide(sx, sd, gx, scale);
    cv::divide(sy, sd, gy, scale);
    gx.convertTo(ox, CV_8U, 1.0, 128.0);
    gy.convertTo(oy, CV_8U, 1.0, 128.0);
    const cv::Mat planes[2] = {ox, oy};
    cv::merge(planes, 2, out);
    benchmark::DoNotOptimize(out.data);
    benchmark::ClobberMemory();
  }
  set_bytes(st, g);
}
#endif

// Console output as usual, plus every run's real time kept for the ratio table.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> ns, cpu_ns;  // name -> real / CPU ns per iteration
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs)
      if (!r.error_occurred && r.run_type == Run::RT_Iteration) {
        const double unit = r.time_unit == benchmark::kMicrosecond   ? 1e3
                            : r.time_unit == benchmark::kMillisecond ? 1e6
                                                                     : 1.0;
        ns[r.benchmark_name()] = r.GetAdjustedRealTime() * unit;
        cpu_ns[r.benchmark_name()] = r.GetAdjustedCPUTime() * unit;
      }
  }
};

const int32_t kIsas[] = {RVK_ISA_PORTABLE, RVK_ISA_SSSE3, RVK_ISA_AVX2, RVK_ISA_AVX512};
const int kWidths[] = {320, 640, 1280};

}  // namespace

int main(int argc, char** argv) {
  rvk_bench::add_banner("cns", RVK_KERNEL_CNS);
  for (int w : kWidths) frame(w);  // loaded now, so their sources are in the context
  benchmark::AddCustomContext("b_human_reference",
                              "0.285 ms average for the ball candidates' CNS on the NAO Atom "
                              "(published; other machine, context only)");
  for (int w : kWidths) {
    const std::string s = w == 320 ? "320x240" : w == 640 ? "640x480" : "1280x960";
    for (int32_t isa : kIsas)
      if (rvk_isas_supported() & static_cast<uint32_t>(isa))
        benchmark::RegisterBenchmark(
            ("cns/full/" + std::string(rvk_isa_name(isa)) + "/" + s).c_str(), bm_full, isa, w)
            ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("memcpy_out/" + s).c_str(), bm_memcpy, w)
        ->Unit(benchmark::kMicrosecond);
#ifdef RVK_WITH_ORACLES
    benchmark::RegisterBenchmark(("opencv_cns_chain/" + s).c_str(), bm_opencv, w)
        ->Unit(benchmark::kMicrosecond);
#endif
  }
  for (int32_t isa : kIsas)
    if (rvk_isas_supported() & static_cast<uint32_t>(isa))
      benchmark::RegisterBenchmark(
          ("cns/rois20x64/" + std::string(rvk_isa_name(isa)) + "/640x480").c_str(), bm_rois, isa)
          ->Unit(benchmark::kMicrosecond);
  for (int32_t isa : kIsas)
    if (rvk_isas_supported() & static_cast<uint32_t>(isa))
      benchmark::RegisterBenchmark(
          ("cns/full_cold/" + std::string(rvk_isa_name(isa)) + "/640x480").c_str(), bm_full_cold,
          isa, 640)
          ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("memcpy_cold/640x480", bm_memcpy_cold, 640)
      ->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  for (const auto* table : {&rep.ns, &rep.cpu_ns}) {
    const auto& t = *table;
    std::printf("\nRatios of %s time to memcpy_out of the same size (this run):\n",
                table == &rep.ns ? "real" : "CPU");
    for (const auto& kv : t) {
      const std::string& name = kv.first;
      const std::string size = name.substr(name.rfind('/') + 1);
      const bool cold = name.find("_cold/") != std::string::npos;
      const auto base = t.find((cold ? "memcpy_cold/" : "memcpy_out/") + size);
      const auto cv = t.find("opencv_cns_chain/" + size);
      if (base == t.end()) continue;
      std::printf("  %-32s %10.1f us  %7.1fx %s", name.c_str(), kv.second / 1e3,
                  kv.second / base->second, cold ? "memcpy_cold" : "memcpy_out");
      if (cv != t.end() && name.rfind("cns/full/", 0) == 0)
        std::printf("  %6.1fx faster than opencv_cns_chain", cv->second / kv.second);
      std::printf("\n");
    }
  }
  const auto r = rep.ns.find("cns/rois20x64/ssse3/640x480");
  if (r != rep.ns.end())
    std::printf("  20 ROIs 64x64, ssse3: %.3f ms (B-Human published 0.285 ms on the NAO Atom)\n",
                r->second / 1e6);
  benchmark::Shutdown();
  return 0;
}
