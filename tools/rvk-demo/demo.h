// rvk-demo: the pieces every demo file uses. A kernel family adds its demo (or a subcommand)
// in its own .cc file with a static registrar; main.cc never changes:
//
//   static int run_cns(const rvk_demo::DemoInput& in, const rvk_demo::DemoOptions& opt) {...}
//   static rvk_demo::DemoRegistrar cns_demo("cns", 20, run_cns);
//
//   static int make_ball_table(int argc, char** argv) {...}
//   static rvk_demo::CommandRegistrar cmd("make-ball-table", "build a ball-pattern table",
//                                         make_ball_table);
//
// Demos run in ascending `order` (ties by name) on every frame given to rvk-demo; they return
// 0 or an rvk status (main prints rvk_status_string and exits non-zero). Commands get
// argv[0] = the command name and return the process exit code.
#ifndef RVK_TOOLS_DEMO_DEMO_H
#define RVK_TOOLS_DEMO_DEMO_H

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "rvk/rvk.h"

namespace rvk_demo {

struct DemoInput {
  std::string name;  // output file stem, e.g. "naoth_tests_4602_640x480" or "demo_640x480"
  int32_t width = 0, height = 0;
  std::vector<uint8_t> yuyv;  // YUYV, stride 2 * width
};

struct DemoOptions {
  std::string out_dir;  // existing directory the PNGs go to
  int repeat = 20;      // timing repetitions per ISA
};

using DemoFn = int (*)(const DemoInput&, const DemoOptions&);  // returns 0 or an rvk status
using CommandFn = int (*)(int argc, char** argv);              // returns the exit code

// Static registration (construct one at namespace scope in the demo's own file).
struct DemoRegistrar {
  DemoRegistrar(const char* name, int order, DemoFn fn);
};
struct CommandRegistrar {
  CommandRegistrar(const char* name, const char* summary, CommandFn fn);
};

struct DemoEntry {
  std::string name;
  int order;
  DemoFn fn;
};
struct CommandEntry {
  std::string name;
  std::string summary;
  CommandFn fn;
};
// Registered demos sorted by (order, name); commands sorted by name.
std::vector<DemoEntry> demos();
std::vector<CommandEntry> commands();
const CommandEntry* find_command(const std::string& name);

// ---- files -------------------------------------------------------------------------------

// "<out_dir>/<input name>_<suffix>.png".
std::string out_png(const DemoOptions& opt, const DemoInput& in, const std::string& suffix);
// mkdir -p; RVK_OK or RVK_ERR_IO.
int32_t make_dirs(const std::string& dir);
// 8-bit PNG writers (libpng); RVK_OK or RVK_ERR_IO. `stride` in bytes.
int32_t write_png_gray(const std::string& path, const uint8_t* data, int64_t stride, int32_t width,
                       int32_t height);
int32_t write_png_rgb(const std::string& path, const uint8_t* rgb, int64_t stride, int32_t width,
                      int32_t height);
// Writes and prints "wrote <path>"; returns the writer's status.
int32_t save_gray(const DemoOptions& opt, const DemoInput& in, const std::string& suffix,
                  const std::vector<uint8_t>& plane, int32_t width, int32_t height);
int32_t save_rgb(const DemoOptions& opt, const DemoInput& in, const std::string& suffix,
                 const std::vector<uint8_t>& rgb, int32_t width, int32_t height);
// Reads a whole file; false if it cannot.
bool read_file(const std::string& path, std::vector<uint8_t>* out);
// Parses a "..._WxH.<ext>" file name; false without such a suffix.
bool size_from_name(const std::string& path, int32_t* width, int32_t* height);

// ---- colour ------------------------------------------------------------------------------

struct Rgb8 {
  uint8_t r, g, b;
};
// Integer HSV -> RGB: hue 0...255 (256 = 360 degrees, red at 0), saturation and value 0...255.
Rgb8 hsv_to_rgb(int hue, int saturation, int value);
// RVK_CLASS_FIELD green, WHITE white, BLACK black, NONE and anything else mid grey (HCL's 0).
Rgb8 class_colour(uint8_t cls);
// Hue as a rainbow (full saturation and value).
Rgb8 hue_colour(uint8_t hue);
// YUYV -> packed RGB (3 * width bytes per row) with SPEC §2's exact JFIF integer formulas.
std::vector<uint8_t> yuyv_to_rgb(const uint8_t* yuyv, int32_t width, int32_t height);
// Packed RGB of a plane mapped through `map` (value -> colour).
std::vector<uint8_t> colourise(const std::vector<uint8_t>& plane, int32_t width, int32_t height,
                               const std::function<Rgb8(uint8_t)>& map);

// ---- legends ------------------------------------------------------------------------------

// One legend item: a 12x10 colour swatch (if `swatch`) and a text label.
struct LegendEntry {
  bool swatch;
  Rgb8 colour;
  std::string text;
};
// The picture (packed RGB, width x height) with a legend strip added below it: on mid-dark grey
// (64, 64, 64), entries left to right from (2, 2), wrapped to a new 14-pixel line when the next
// would pass the right edge; each entry: its swatch (12x10 at (x, y + 2), text then at x + 16),
// its text in white in a 3x5 pixel font drawn at 2x (glyphs 6x10, 8 pixels apart; lower case
// drawn as upper case, characters without a glyph as '?'), then 10 pixels of gap. The strip is
// 4 + 14 * lines rows high; *out_height is height plus that.
std::vector<uint8_t> with_legend(const std::vector<uint8_t>& rgb, int32_t width, int32_t height,
                                 const std::vector<LegendEntry>& entries, int32_t* out_height);
// save_rgb of the picture with its legend strip.
int32_t save_rgb(const DemoOptions& opt, const DemoInput& in, const std::string& suffix,
                 const std::vector<uint8_t>& rgb, int32_t width, int32_t height,
                 const std::vector<LegendEntry>& legend);
// The legend of the class pictures: FIELD, WHITE, BLACK, NONE in class_colour.
std::vector<LegendEntry> class_legend();
// The legend of a hue picture (the split's and HCL's): the hue wheel in 8 swatches, and what
// the hue is.
std::vector<LegendEntry> hue_legend(const std::string& what);

// ---- timing ------------------------------------------------------------------------------

// The ISAs of rvk_isas_supported() for which `kernel` (RVK_KERNEL_*) really has a path, i.e.
// rvk_selected_isa(kernel) equals the ISA it was restricted to.
std::vector<int32_t> kernel_isas(int32_t kernel);
// Prints the column header of time_per_isa's lines.
void print_timing_header();
// For each ISA in rvk_isas_supported(): restricts the library to it (rvk_set_isa), runs `fn`
// once to warm up and then `repeat` times, and prints "label  isa  ms/frame". An ISA the kernel
// has no path for is reported and skipped. Restores the previous restriction (RVK_ISA_AUTO
// unless the environment set one). Returns the first non-zero status of `fn`, else RVK_OK.
int32_t time_per_isa(const std::string& label, int32_t kernel, int repeat,
                     const std::function<int32_t()>& fn);

// ---- ball candidates ---------------------------------------------------------------------
// The frame's known balls as rough candidates (ball_demo.cc): the built-in frame's ball, or the
// README position of a real frame that shows one; empty otherwise.
std::vector<rvk_ball_candidate> demo_ball_candidates(const DemoInput& in);

}  // namespace rvk_demo

#endif  // RVK_TOOLS_DEMO_DEMO_H
