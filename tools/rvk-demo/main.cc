// rvk-demo: runs every registered demo on one frame (a .yuyv file, or rvk's built-in synthetic
// frame), writes PNGs and prints per-ISA timings; `rvk-demo <command> ...` runs a registered
// subcommand. Demos and commands register themselves (demo.h): this file lists none of them.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "tools/rvk-demo/demo.h"

namespace {

using namespace rvk_demo;

constexpr int kUsageError = 2;

void print_usage(FILE* f) {
  std::fprintf(f,
               "usage: rvk-demo [FRAME.yuyv [WIDTH HEIGHT]] [--out DIR] [--repeat N]\n"
               "       rvk-demo <command> [ARGS...]   (rvk-demo <command> --help)\n"
               "\n"
               "Runs every demo on FRAME (raw YUYV; the size comes from a name_WxH.yuyv file\n"
               "name unless WIDTH HEIGHT are given) or, without FRAME, on rvk's built-in\n"
               "synthetic 640x480 frame. Writes PNGs to DIR (default ./rvk-demo-out) and\n"
               "times each kernel N times per supported ISA (default 20).\n"
               "RVK_ISA=portable|ssse3|avx2|avx512|neon restricts the library as usual.\n\n");
  std::fprintf(f, "demos (in order):");
  for (const DemoEntry& d : demos()) std::fprintf(f, " %s", d.name.c_str());
  std::fprintf(f, "\ncommands:\n");
  for (const CommandEntry& c : commands())
    std::fprintf(f, "  %-20s %s\n", c.name.c_str(), c.summary.c_str());
}

std::string isa_list(uint32_t mask) {
  std::string s;
  for (int32_t isa : {RVK_ISA_PORTABLE, RVK_ISA_SSSE3, RVK_ISA_AVX2, RVK_ISA_AVX512, RVK_ISA_NEON})
    if (mask & static_cast<uint32_t>(isa))
      s += std::string(s.empty() ? "" : " ") + rvk_isa_name(isa);
  return s.empty() ? "none" : s;
}

bool parse_int(const char* s, long lo, long hi, long* out) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s, &end, 10);
  if (errno || end == s || *end || v < lo || v > hi) return false;
  *out = v;
  return true;
}

int fail(int32_t status, const std::string& what) {
  std::fprintf(stderr, "rvk-demo: %s: %s\n", what.c_str(), rvk_status_string(status));
  return 1;
}

std::string stem(const std::string& path) {
  const size_t slash = path.rfind('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.rfind('.');
  if (dot != std::string::npos && dot > 0) name.resize(dot);
  return name;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && argv[1][0] != '-') {
    if (const CommandEntry* c = find_command(argv[1])) return c->fn(argc - 1, argv + 1);
  }

  std::string frame_path;
  long width = 0, height = 0;
  DemoOptions opt;
  opt.out_dir = "rvk-demo-out";
  int positional = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    long v = 0;
    if (a == "--help" || a == "-h") {
      print_usage(stdout);
      return 0;
    } else if (a == "--out" && i + 1 < argc) {
      opt.out_dir = argv[++i];
    } else if (a == "--repeat" && i + 1 < argc && parse_int(argv[i + 1], 1, 1000000, &v)) {
      opt.repeat = static_cast<int>(v);
      ++i;
    } else if (!a.empty() && a[0] != '-' && positional == 0) {
      frame_path = a;
      ++positional;
    } else if (!a.empty() && a[0] != '-' && positional == 1 &&
               parse_int(a.c_str(), 1, 1 << 30, &width)) {
      ++positional;
    } else if (!a.empty() && a[0] != '-' && positional == 2 &&
               parse_int(a.c_str(), 1, 1 << 30, &height)) {
      ++positional;
    } else {
      std::fprintf(stderr, "rvk-demo: bad argument '%s'\n\n", a.c_str());
      print_usage(stderr);
      return kUsageError;
    }
  }
  if (positional == 2) {
    std::fprintf(stderr, "rvk-demo: give both WIDTH and HEIGHT\n");
    return kUsageError;
  }

  DemoInput in;
  if (frame_path.empty()) {
    in.width = 640;
    in.height = 480;
    in.name = "demo_640x480";
    in.yuyv.resize(2 * static_cast<size_t>(in.width) * in.height);
    const int32_t st = rvk_render_demo_frame(in.width, in.height, in.yuyv.data(), 2 * in.width);
    if (st != RVK_OK) return fail(st, "rvk_render_demo_frame");
  } else {
    if (!read_file(frame_path, &in.yuyv)) {
      if (frame_path.find_first_of("./") == std::string::npos)
        std::fprintf(stderr, "rvk-demo: '%s' is neither a command nor a file (see --help)\n",
                     frame_path.c_str());
      return fail(RVK_ERR_IO, "cannot read " + frame_path);
    }
    int32_t w = static_cast<int32_t>(width), h = static_cast<int32_t>(height);
    if (positional < 3 && !size_from_name(frame_path, &w, &h)) {
      std::fprintf(stderr, "rvk-demo: %s: no _WxH in the name; give WIDTH HEIGHT\n",
                   frame_path.c_str());
      return kUsageError;
    }
    in.width = w;
    in.height = h;
    in.name = stem(frame_path);
    if (in.yuyv.size() != 2 * static_cast<size_t>(w) * static_cast<size_t>(h)) {
      std::fprintf(stderr, "rvk-demo: %s has %zu bytes, %dx%d YUYV needs %zu\n", frame_path.c_str(),
                   in.yuyv.size(), w, h, 2 * static_cast<size_t>(w) * h);
      return fail(RVK_ERR_BAD_SIZE, frame_path);
    }
  }

  std::printf("rvk %s (ABI %d)\n", rvk_version_string(), rvk_abi_version());
  std::printf("ISAs compiled: %s; supported: %s; restriction: %s\n",
              isa_list(rvk_isas_compiled()).c_str(), isa_list(rvk_isas_supported()).c_str(),
              rvk_isa_name(rvk_get_isa()));
  std::printf("frame: %s (%dx%d)%s\n", in.name.c_str(), in.width, in.height,
              frame_path.empty() ? ", built-in synthetic frame" : "");
  if (const int32_t st = make_dirs(opt.out_dir); st != RVK_OK)
    return fail(st, "cannot create " + opt.out_dir);

  for (const DemoEntry& d : demos()) {
    std::printf("\n[%s]\n", d.name.c_str());
    const int st = d.fn(in, opt);
    if (st != RVK_OK) return fail(st, "demo " + d.name);
  }
  return 0;
}
