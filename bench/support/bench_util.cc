#include "bench/support/bench_util.h"

#include <benchmark/benchmark.h>
#include <sys/stat.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <new>

#include "rvk/rvk.h"

#ifndef RVK_DEFAULT_SHARED_DIR
#define RVK_DEFAULT_SHARED_DIR "../shared"
#endif
#ifndef RVK_CXX_FLAGS
#define RVK_CXX_FLAGS "unknown"
#endif
#ifndef RVK_COMPILER
#define RVK_COMPILER "unknown"
#endif

namespace rvk_bench {
namespace {

constexpr const char* kBaseFrame = "htwk_benchmark_image_640x480.yuyv";
constexpr int32_t kBaseWidth = 640, kBaseHeight = 480;
constexpr int32_t kIsaOrder[] = {RVK_ISA_PORTABLE, RVK_ISA_SSSE3, RVK_ISA_AVX2, RVK_ISA_AVX512,
                                 RVK_ISA_NEON};

bool read_whole(const std::string& path, std::vector<uint8_t>* out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  out->assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  return true;
}

// Whole-pair nearest-neighbour resampling (pixel pairs stay pairs, so U and V stay valid);
// an integer multiple of the source size is an exact tiling.
std::vector<uint8_t> resample(const std::vector<uint8_t>& src, int32_t sw, int32_t sh, int32_t dw,
                              int32_t dh) {
  std::vector<uint8_t> dst(2 * static_cast<size_t>(dw) * dh);
  const bool tile = dw % sw == 0 && dh % sh == 0;
  const int32_t spairs = sw / 2, dpairs = dw / 2;
  for (int32_t y = 0; y < dh; ++y) {
    const int32_t sy = tile ? y % sh : static_cast<int32_t>(static_cast<int64_t>(y) * sh / dh);
    for (int32_t p = 0; p < dpairs; ++p) {
      const int32_t sp =
          tile ? p % spairs : static_cast<int32_t>(static_cast<int64_t>(p) * spairs / dpairs);
      std::memcpy(&dst[(static_cast<size_t>(y) * dpairs + p) * 4],
                  &src[(static_cast<size_t>(sy) * spairs + sp) * 4], 4);
    }
  }
  return dst;
}

std::string cpu_model() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("model name", 0) == 0 || line.rfind("Model", 0) == 0) {
      const size_t colon = line.find(':');
      if (colon != std::string::npos) {
        size_t start = line.find_first_not_of(" \t", colon + 1);
        return start == std::string::npos ? "" : line.substr(start);
      }
    }
  }
  return "unknown";
}

}  // namespace

void Buffer::Free::operator()(uint8_t* p) const { std::free(p); }

Buffer::Buffer(size_t bytes) : size_(bytes) {
  const size_t rounded = (bytes + 63) / 64 * 64;
  void* p = std::aligned_alloc(64, rounded ? rounded : 64);
  if (!p) throw std::bad_alloc();
  std::memset(p, 0, rounded ? rounded : 64);
  data_.reset(static_cast<uint8_t*>(p));
}

ColdRing::ColdRing(const uint8_t* data, size_t bytes)
    : stride_((bytes + 63) / 64 * 64),
      copies_(kColdRingBytes / (stride_ ? stride_ : 64) + 1),
      buf_(stride_ * copies_) {
  for (size_t i = 0; i < copies_; ++i) std::memcpy(buf_.data() + i * stride_, data, bytes);
}

const uint8_t* ColdRing::next() {
  const uint8_t* p = buf_.data() + at_ * stride_;
  at_ = at_ + 1 == copies_ ? 0 : at_ + 1;
  return p;
}

std::string shared_dir() {
  const char* env = std::getenv("RVK_SHARED_DIR");
  const std::string dir = env && *env ? env : RVK_DEFAULT_SHARED_DIR;
  struct stat st;
  if (stat((dir + "/data/real").c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) return {};
  return dir;
}

Frame load_frame(int32_t width, int32_t height, const std::string& preferred) {
  Frame f;
  f.width = width;
  f.height = height;
  const size_t bytes = 2 * static_cast<size_t>(width) * height;
  const std::string dir = shared_dir();
  if (!dir.empty()) {
    if (!preferred.empty() && read_whole(dir + "/data/real/" + preferred, &f.yuyv) &&
        f.yuyv.size() == bytes) {
      f.source = "real " + preferred;
      f.real = true;
      return f;
    }
    std::vector<uint8_t> base;
    if (read_whole(dir + "/data/real/" + kBaseFrame, &base) &&
        base.size() == 2 * static_cast<size_t>(kBaseWidth) * kBaseHeight) {
      f.yuyv = resample(base, kBaseWidth, kBaseHeight, width, height);
      const bool same = width == kBaseWidth && height == kBaseHeight;
      f.source =
          std::string("real ") + kBaseFrame +
          (same ? ""
                : (width % kBaseWidth == 0 && height % kBaseHeight == 0 ? " tiled" : " resampled"));
      f.real = true;
      return f;
    }
  }
  f.yuyv.assign(bytes, 0);
  if (rvk_render_demo_frame(width, height, f.yuyv.data(), 2 * static_cast<int64_t>(width)) !=
      RVK_OK)
    std::abort();
  f.source = "SYNTHETIC rvk_render_demo_frame (../shared absent: set RVK_SHARED_DIR)";
  return f;
}

GrayFrame load_gray(int32_t width, int32_t height, const std::string& preferred) {
  const Frame f = load_frame(width, height, preferred);
  GrayFrame g{width, height, f.source, std::vector<uint8_t>(static_cast<size_t>(width) * height)};
  for (size_t i = 0; i < g.y.size(); ++i) g.y[i] = f.yuyv[2 * i];  // YUYV: Y at even bytes
  return g;
}

const std::vector<SizeSpec>& standard_sizes() {
  static const std::vector<SizeSpec> sizes = {
      {320, 240, "dnt_straightwalk_000005_320x240.yuyv"},
      {640, 480, kBaseFrame},
      {1280, 960, "dnt_4VGA_000001_1280x960.yuyv"},
  };
  return sizes;
}

std::string size_name(int32_t width, int32_t height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

std::vector<int32_t> kernel_isas(int32_t kernel) {
  std::vector<int32_t> out;
  const int32_t saved = rvk_get_isa();
  for (int32_t isa : kIsaOrder) {
    if (!(rvk_isas_supported() & static_cast<uint32_t>(isa))) continue;
    if (rvk_set_isa(isa) == RVK_OK && rvk_selected_isa(kernel) == isa) out.push_back(isa);
  }
  rvk_set_isa(saved);
  return out;
}

std::string isa_list(uint32_t mask) {
  std::string s;
  for (int32_t isa : kIsaOrder)
    if (mask & static_cast<uint32_t>(isa))
      s += std::string(s.empty() ? "" : " ") + rvk_isa_name(isa);
  return s.empty() ? "none" : s;
}

void add_context(const std::string& key, const std::string& value) {
  benchmark::AddCustomContext(key, value);
}

void add_banner(const std::string& family, int32_t kernel, const std::vector<Frame>& frames) {
  add_banner(family, kernel);
  std::string src;
  bool synthetic = false;
  for (const Frame& f : frames) {
    src += (src.empty() ? "" : "; ") + size_name(f.width, f.height) + ": " + f.source;
    synthetic |= !f.real;
  }
  add_context("frames", src);
  if (synthetic) add_context("WARNING", "synthetic frames: ../shared is absent");
}

void add_banner(const std::string& family, int32_t kernel) {
  add_context("cpu_model", cpu_model());
  add_context("rvk_version", rvk_version_string());
  add_context("rvk_isas_compiled", isa_list(rvk_isas_compiled()));
  add_context("rvk_isas_supported", isa_list(rvk_isas_supported()));
  uint32_t paths = 0;
  for (int32_t isa : kernel_isas(kernel)) paths |= static_cast<uint32_t>(isa);
  add_context("rvk_" + family + "_paths", isa_list(paths));
  const char* env = std::getenv("RVK_ISA");
  add_context("rvk_isa_env", env ? env : "(unset)");
  add_context("compiler", RVK_COMPILER);
  add_context("cxx_flags", RVK_CXX_FLAGS);
  std::string lib = "all: -ffp-contract=off -fno-math-errno";
#if defined(RVK_HAVE_SSSE3)
  lib += "; ssse3/: -mssse3";
#endif
#if defined(RVK_HAVE_AVX2)
  lib += "; avx2/: -mavx2 -mno-fma";
#endif
#if defined(RVK_HAVE_AVX512)
  lib += "; avx512/: -mavx512f -mavx512bw -mavx512vl -mno-fma";
#endif
#if defined(RVK_HAVE_NEON)
  lib += "; neon/: -ffp-contract=off";
#endif
  add_context("rvk_isa_flags", lib);
}

std::vector<char*> default_min_time(int argc, char** argv, const char* seconds,
                                    std::vector<std::string>* storage) {
  bool given = false;
  for (int i = 1; i < argc; ++i) given |= std::strncmp(argv[i], "--benchmark_min_time", 20) == 0;
  storage->clear();
  storage->reserve(static_cast<size_t>(argc) + 1);
  for (int i = 0; i < argc; ++i) {
    storage->push_back(argv[i]);
    if (i == 0 && !given) storage->push_back(std::string("--benchmark_min_time=") + seconds);
  }
  std::vector<char*> out;
  for (std::string& s : *storage) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

}  // namespace rvk_bench
