// Shared by every rvk benchmark binary: the real frames (from ../shared, never copied into
// the project), the run's banner (benchmark::AddCustomContext), per-ISA restriction and the
// benchmark naming scheme that bench/report.py reads:
//
//   <family>/<mode>/<isa>/<W>x<H>   an rvk kernel, e.g. split/gray/avx2/640x480
//   memcpy/<W>x<H>                  memcpy of the kernel's input bytes (the baseline)
//   <peer>_<function>/<W>x<H>       a peer doing the same job, e.g. libyuv_YUY2ToY/640x480
//
// Each iteration processes one frame; SetBytesProcessed counts the input bytes.
#ifndef RVK_BENCH_SUPPORT_BENCH_UTIL_H
#define RVK_BENCH_SUPPORT_BENCH_UTIL_H

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tests/support/scoped_isa.h"

namespace rvk_bench {

// A 64-byte aligned, zero-filled byte buffer (so no benchmark wins by an accident of alignment).
class Buffer {
 public:
  explicit Buffer(size_t bytes);
  uint8_t* data() { return data_.get(); }
  const uint8_t* data() const { return data_.get(); }
  size_t size() const { return size_; }

 private:
  struct Free {
    void operator()(uint8_t* p) const;
  };
  std::unique_ptr<uint8_t, Free> data_;
  size_t size_;
};

// Cold input: copies of one input in a ring of more than kColdRingBytes in all (larger than the
// last-level caches), each 64-byte aligned; an iteration that reads next() finds its input in
// memory, not in the caches, as the camera's DMA leaves a frame on the robot.
constexpr size_t kColdRingBytes = size_t(64) << 20;
class ColdRing {
 public:
  ColdRing(const uint8_t* data, size_t bytes);
  const uint8_t* next();  // the next copy, round the ring
  size_t copies() const { return copies_; }

 private:
  size_t stride_, copies_, at_ = 0;
  Buffer buf_;
};

struct Frame {
  int32_t width = 0, height = 0;
  std::string source;         // e.g. "real htwk_benchmark_image_640x480.yuyv"
  std::vector<uint8_t> yuyv;  // YUYV, stride 2 * width
  bool real = false;          // false: rvk's synthetic demo frame
};

// $RVK_SHARED_DIR, else RVK_DEFAULT_SHARED_DIR (../shared beside the checkout); empty when
// it has no data/real folder.
std::string shared_dir();

// A YUYV frame of exactly width x height, in order of preference:
//  1. the real frame data/real/<preferred> if it has that size,
//  2. data/real/htwk_benchmark_image_640x480.yuyv (a raw NAO camera buffer) tiled (integer
//     multiples) or resampled by nearest pixel pair to the size,
//  3. rvk_render_demo_frame (when ../shared is absent).
// `source` says which. width must be even.
Frame load_frame(int32_t width, int32_t height, const std::string& preferred);

// The Y plane of load_frame(width, height, preferred): the gray input of CNS, Otsu, ...
struct GrayFrame {
  int32_t width = 0, height = 0;
  std::string source;      // as Frame::source
  std::vector<uint8_t> y;  // width x height bytes, stride width
};
GrayFrame load_gray(int32_t width, int32_t height, const std::string& preferred);

// The standard sizes of every rvk benchmark (SPEC §6) and the real frame preferred for each.
struct SizeSpec {
  int32_t width, height;
  const char* preferred;
};
const std::vector<SizeSpec>& standard_sizes();

// "<W>x<H>".
std::string size_name(int32_t width, int32_t height);

// The ISAs of rvk_isas_supported() for which `kernel` (RVK_KERNEL_*) really has a path.
std::vector<int32_t> kernel_isas(int32_t kernel);
// "portable ssse3 avx2" of an ISA mask.
std::string isa_list(uint32_t mask);

// Restricts the library to one ISA for a scope (restores the previous restriction); ok() says
// whether the restriction was accepted. The class shared with the tests:
// tests/support/scoped_isa.h (no GoogleTest in it).
using ScopedIsa = ::rvk_support::ScopedIsa<>;

// Adds the banner to the benchmark context: CPU model, rvk version, ISAs compiled and
// supported, the paths `kernel` has, compiler and flags, the library's per-ISA flags, and the
// source of each frame. Call before benchmark::RunSpecifiedBenchmarks.
void add_banner(const std::string& family, int32_t kernel, const std::vector<Frame>& frames);
// The same without the frames (binaries that load their own inputs state them themselves).
void add_banner(const std::string& family, int32_t kernel);
void add_context(const std::string& key, const std::string& value);

// Inserts "--benchmark_min_time=<seconds>" before the caller's flags unless they give one, so
// a bare run of any rvk benchmark stays short. Returns the new argv (owned by `storage`).
std::vector<char*> default_min_time(int argc, char** argv, const char* seconds,
                                    std::vector<std::string>* storage);

}  // namespace rvk_bench

#endif  // RVK_BENCH_SUPPORT_BENCH_UTIL_H
