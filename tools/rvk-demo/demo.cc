// rvk-demo support: registries, PNG output, colour maps and per-ISA timing (see demo.h).
#include "tools/rvk-demo/demo.h"

#include <png.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>

namespace rvk_demo {
namespace {

// Function-local statics: registrars in other files may run before anything else here.
std::vector<DemoEntry>& demo_registry() {
  static std::vector<DemoEntry> r;
  return r;
}
std::vector<CommandEntry>& command_registry() {
  static std::vector<CommandEntry> r;
  return r;
}

int32_t write_png(const std::string& path, const uint8_t* data, int64_t stride, int32_t width,
                  int32_t height, int color_type) {
  if (!data || width <= 0 || height <= 0) return RVK_ERR_BAD_SIZE;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return RVK_ERR_IO;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    return RVK_ERR_OUT_OF_MEMORY;
  }
  if (setjmp(png_jmpbuf(png))) {  // libpng reports errors by longjmp
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    return RVK_ERR_IO;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int32_t y = 0; y < height; ++y)
    png_write_row(png, const_cast<png_bytep>(data + static_cast<int64_t>(y) * stride));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return std::fclose(f) == 0 ? RVK_OK : RVK_ERR_IO;
}

uint8_t clamp255(int v) { return static_cast<uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v)); }

// Floor division by 2^16 of a possibly negative number (no implementation-defined shift).
int floor_shift16(int64_t a) {
  return static_cast<int>(a >= 0 ? a / 65536 : -((-a + 65535) / 65536));
}

}  // namespace

DemoRegistrar::DemoRegistrar(const char* name, int order, DemoFn fn) {
  demo_registry().push_back({name, order, fn});
}

CommandRegistrar::CommandRegistrar(const char* name, const char* summary, CommandFn fn) {
  command_registry().push_back({name, summary, fn});
}

std::vector<DemoEntry> demos() {
  std::vector<DemoEntry> d = demo_registry();
  std::sort(d.begin(), d.end(), [](const DemoEntry& a, const DemoEntry& b) {
    return a.order != b.order ? a.order < b.order : a.name < b.name;
  });
  return d;
}

std::vector<CommandEntry> commands() {
  std::vector<CommandEntry> c = command_registry();
  std::sort(c.begin(), c.end(),
            [](const CommandEntry& a, const CommandEntry& b) { return a.name < b.name; });
  return c;
}

const CommandEntry* find_command(const std::string& name) {
  for (const CommandEntry& c : command_registry())
    if (c.name == name) return &c;
  return nullptr;
}

// ---- files -------------------------------------------------------------------------------

std::string out_png(const DemoOptions& opt, const DemoInput& in, const std::string& suffix) {
  return opt.out_dir + "/" + in.name + "_" + suffix + ".png";
}

int32_t make_dirs(const std::string& dir) {
  if (dir.empty()) return RVK_ERR_IO;
  for (size_t pos = 1; pos <= dir.size(); ++pos) {
    if (pos != dir.size() && dir[pos] != '/') continue;
    const std::string part = dir.substr(0, pos);
    if (mkdir(part.c_str(), 0777) != 0 && errno != EEXIST) return RVK_ERR_IO;
  }
  struct stat st;
  return stat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode) ? RVK_OK : RVK_ERR_IO;
}

int32_t write_png_gray(const std::string& path, const uint8_t* data, int64_t stride, int32_t width,
                       int32_t height) {
  return write_png(path, data, stride, width, height, PNG_COLOR_TYPE_GRAY);
}

int32_t write_png_rgb(const std::string& path, const uint8_t* rgb, int64_t stride, int32_t width,
                      int32_t height) {
  return write_png(path, rgb, stride, width, height, PNG_COLOR_TYPE_RGB);
}

int32_t save_gray(const DemoOptions& opt, const DemoInput& in, const std::string& suffix,
                  const std::vector<uint8_t>& plane, int32_t width, int32_t height) {
  const std::string path = out_png(opt, in, suffix);
  const int32_t st = write_png_gray(path, plane.data(), width, width, height);
  if (st == RVK_OK) std::printf("  wrote %s\n", path.c_str());
  else std::fprintf(stderr, "rvk-demo: cannot write %s\n", path.c_str());
  return st;
}

int32_t save_rgb(const DemoOptions& opt, const DemoInput& in, const std::string& suffix,
                 const std::vector<uint8_t>& rgb, int32_t width, int32_t height) {
  const std::string path = out_png(opt, in, suffix);
  const int32_t st =
      write_png_rgb(path, rgb.data(), 3 * static_cast<int64_t>(width), width, height);
  if (st == RVK_OK) std::printf("  wrote %s\n", path.c_str());
  else std::fprintf(stderr, "rvk-demo: cannot write %s\n", path.c_str());
  return st;
}

bool read_file(const std::string& path, std::vector<uint8_t>* out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  out->assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  return !f.bad();
}

bool size_from_name(const std::string& path, int32_t* width, int32_t* height) {
  const size_t slash = path.rfind('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.rfind('.');
  const size_t us = name.rfind('_', dot);
  if (dot == std::string::npos || us == std::string::npos) return false;
  int w = 0, h = 0;
  char tail = 0;
  if (std::sscanf(name.c_str() + us + 1, "%dx%d%c", &w, &h, &tail) != 3 || tail != '.')
    return false;
  if (w <= 0 || h <= 0) return false;
  *width = w;
  *height = h;
  return true;
}

// ---- colour ------------------------------------------------------------------------------

Rgb8 hsv_to_rgb(int hue, int saturation, int value) {
  const int h = ((hue % 256) + 256) % 256;
  const int s = std::clamp(saturation, 0, 255), v = std::clamp(value, 0, 255);
  const int sector = h * 6 / 256;  // 0 ... 5
  const int f = (h * 6) % 256;     // position inside the sector, 0 ... 255
  const int p = v * (255 - s) / 255;
  const int q = v * (255 * 255 - s * f) / (255 * 255);
  const int t = v * (255 * 255 - s * (255 - f)) / (255 * 255);
  switch (sector) {
    case 0: return {clamp255(v), clamp255(t), clamp255(p)};
    case 1: return {clamp255(q), clamp255(v), clamp255(p)};
    case 2: return {clamp255(p), clamp255(v), clamp255(t)};
    case 3: return {clamp255(p), clamp255(q), clamp255(v)};
    case 4: return {clamp255(t), clamp255(p), clamp255(v)};
    default: return {clamp255(v), clamp255(p), clamp255(q)};
  }
}

Rgb8 class_colour(uint8_t cls) {
  switch (cls) {
    case RVK_CLASS_FIELD: return {0, 160, 0};
    case RVK_CLASS_WHITE: return {255, 255, 255};
    case RVK_CLASS_BLACK: return {0, 0, 0};
    default: return {128, 128, 128};  // RVK_CLASS_NONE: the HCL picture's "no class" grey
  }
}

Rgb8 hue_colour(uint8_t hue) { return hsv_to_rgb(hue, 255, 255); }

std::vector<uint8_t> yuyv_to_rgb(const uint8_t* yuyv, int32_t width, int32_t height) {
  std::vector<uint8_t> rgb(3 * static_cast<size_t>(width) * height);
  for (int32_t y = 0; y < height; ++y) {
    const uint8_t* s = yuyv + 2 * static_cast<size_t>(width) * y;
    uint8_t* d = rgb.data() + 3 * static_cast<size_t>(width) * y;
    for (int32_t x = 0; x < width; ++x) {
      const int pair = x & ~1;
      const int Y = s[2 * x];
      const int u = s[2 * pair + 1] - 128, v = s[2 * pair + 3] - 128;
      d[3 * x + 0] = clamp255(Y + floor_shift16(91881LL * v + 32768));
      d[3 * x + 1] = clamp255(Y + floor_shift16(-22554LL * u - 46802LL * v + 32768));
      d[3 * x + 2] = clamp255(Y + floor_shift16(116130LL * u + 32768));
    }
  }
  return rgb;
}

std::vector<uint8_t> colourise(const std::vector<uint8_t>& plane, int32_t width, int32_t height,
                               const std::function<Rgb8(uint8_t)>& map) {
  const size_t n = static_cast<size_t>(width) * height;
  std::vector<uint8_t> rgb(3 * n);
  for (size_t i = 0; i < n; ++i) {
    const Rgb8 c = map(plane[i]);
    rgb[3 * i] = c.r;
    rgb[3 * i + 1] = c.g;
    rgb[3 * i + 2] = c.b;
  }
  return rgb;
}

// ---- legends ------------------------------------------------------------------------------

namespace {

// The 3x5 font: glyph bits row by row from the top, 3 per row, the leftmost in bit 14.
constexpr char kGlyphChars[] = " %'()+,-./0123456789:<=>?ABCDEFGHIJKLMNOPQRSTUVWXYZ;";
constexpr uint16_t kGlyphs[] = {
    0x0000, 0x52a5, 0x2400, 0x1491, 0x4494, 0x05d0, 0x0014, 0x01c0, 0x0002, 0x12a4, 0x7b6f,
    0x2c97, 0x62a7, 0x628e, 0x5bc9, 0x798e, 0x39ef, 0x7292, 0x7bef, 0x7bce, 0x0410, 0x1511,
    0x0e38, 0x4454, 0x6282, 0x2bed, 0x6bae, 0x3923, 0x6b6e, 0x79a7, 0x79a4, 0x396b, 0x5bed,
    0x7497, 0x126a, 0x5bad, 0x4927, 0x5fed, 0x6b6d, 0x2b6a, 0x6ba4, 0x2b73, 0x6bad, 0x388e,
    0x7492, 0x5b6f, 0x5b6a, 0x5bfd, 0x5aad, 0x5a92, 0x72a7, 0x0414};

uint16_t glyph(char ch) {
  if (ch >= 'a' && ch <= 'z') ch = static_cast<char>(ch - 'a' + 'A');
  for (size_t i = 0; i + 1 < sizeof kGlyphChars; ++i)
    if (kGlyphChars[i] == ch) return kGlyphs[i];
  return glyph('?');
}

constexpr int kLine = 14, kAdvance = 8, kSwatchW = 12, kSwatchH = 10, kGap = 10;

int entry_width(const LegendEntry& e) {
  return (e.swatch ? kSwatchW + 4 : 0) + kAdvance * static_cast<int>(e.text.size()) + kGap;
}

}  // namespace

std::vector<uint8_t> with_legend(const std::vector<uint8_t>& rgb, int32_t width, int32_t height,
                                 const std::vector<LegendEntry>& entries, int32_t* out_height) {
  int lines = 1, x = 2;
  for (const LegendEntry& e : entries) {
    if (x > 2 && x + entry_width(e) > width) {
      ++lines;
      x = 2;
    }
    x += entry_width(e);
  }
  const int32_t strip = 4 + kLine * lines;
  std::vector<uint8_t> out(rgb);
  out.resize(3 * static_cast<size_t>(width) * (height + strip), 64);
  auto put = [&](int px, int py, Rgb8 c) {
    if (px < 0 || px >= width || py < 0 || py >= strip) return;
    uint8_t* p = &out[3 * (static_cast<size_t>(height + py) * width + px)];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  };
  x = 2;
  int y = 2;
  for (const LegendEntry& e : entries) {
    if (x > 2 && x + entry_width(e) > width) {
      x = 2;
      y += kLine;
    }
    int tx = x;
    if (e.swatch) {
      for (int dy = 0; dy < kSwatchH; ++dy)
        for (int dx = 0; dx < kSwatchW; ++dx) put(x + dx, y + 2 + dy, e.colour);
      tx += kSwatchW + 4;
    }
    for (char ch : e.text) {
      const uint16_t g = glyph(ch);
      for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 3; ++c)
          if (g >> (14 - (3 * r + c)) & 1)
            for (int k = 0; k < 4; ++k)
              put(tx + 2 * c + (k & 1), y + 2 + 2 * r + (k >> 1), {255, 255, 255});
      tx += kAdvance;
    }
    x += entry_width(e);
  }
  *out_height = height + strip;
  return out;
}

int32_t save_rgb(const DemoOptions& opt, const DemoInput& in, const std::string& suffix,
                 const std::vector<uint8_t>& rgb, int32_t width, int32_t height,
                 const std::vector<LegendEntry>& legend) {
  int32_t full = 0;
  const std::vector<uint8_t> pic = with_legend(rgb, width, height, legend, &full);
  return save_rgb(opt, in, suffix, pic, width, full);
}

std::vector<LegendEntry> class_legend() {
  return {{true, class_colour(RVK_CLASS_FIELD), "field"},
          {true, class_colour(RVK_CLASS_WHITE), "white"},
          {true, class_colour(RVK_CLASS_BLACK), "black"},
          {true, class_colour(RVK_CLASS_NONE), "none"}};
}

std::vector<LegendEntry> hue_legend(const std::string& what) {
  std::vector<LegendEntry> l;
  const char* const names[8] = {"0 deg", "45", "90", "135", "180", "225", "270", "315"};
  for (int k = 0; k < 8; ++k) l.push_back({true, hsv_to_rgb(32 * k, 255, 255), names[k]});
  l.push_back({false, {0, 0, 0}, what});
  return l;
}

// ---- timing ------------------------------------------------------------------------------

namespace {
constexpr int32_t kIsaOrder[] = {RVK_ISA_PORTABLE, RVK_ISA_SSSE3, RVK_ISA_AVX2, RVK_ISA_AVX512,
                                 RVK_ISA_NEON};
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

void print_timing_header() { std::printf("  %-30s %-9s %10s\n", "kernel", "isa", "ms/frame"); }

int32_t time_per_isa(const std::string& label, int32_t kernel, int repeat,
                     const std::function<int32_t()>& fn) {
  using clock = std::chrono::steady_clock;
  const int32_t saved = rvk_get_isa();
  const int n = std::max(1, repeat);
  int32_t status = RVK_OK;
  for (int32_t isa : kIsaOrder) {
    if (!(rvk_isas_supported() & static_cast<uint32_t>(isa))) continue;
    if ((status = rvk_set_isa(isa)) != RVK_OK) break;
    if (rvk_selected_isa(kernel) != isa) {
      std::printf("  %-30s %-9s %10s\n", label.c_str(), rvk_isa_name(isa), "(no path)");
      continue;
    }
    if ((status = fn()) != RVK_OK) break;  // warm-up, and the error check
    const auto t0 = clock::now();
    for (int i = 0; i < n; ++i) fn();
    const double ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count() / n;
    std::printf("  %-30s %-9s %10.3f\n", label.c_str(), rvk_isa_name(isa), ms);
  }
  rvk_set_isa(saved);
  return status;
}

}  // namespace rvk_demo
