// `rvk-demo make-ball-table [--texture PNG] [--grid 2016|1deg] [--threads N] OUT.rvkball`:
// generates a ball-pattern table (SPEC §5) and saves it in rvk's table format, printing the
// progress, the pattern count and the time. Without --texture the procedural ball is used; a
// texture PNG (equirectangular, e.g. ../shared/data/real/texture/bhuman_textures-ball.png) is
// read through libpng as RGB and its red channel used, white iff >= 128 (a gray PNG is
// expanded to R = G = B; the B-Human texture is pure black and white).
#include <png.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "tools/rvk-demo/demo.h"

namespace {

bool read_png_red(const std::string& path, std::vector<uint8_t>* red, int32_t* w, int32_t* h) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) return false;
  img.format = PNG_FORMAT_RGB;
  if (img.width == 0 || img.height == 0 || img.width > (1u << 15) || img.height > (1u << 15)) {
    png_image_free(&img);
    return false;
  }
  std::vector<uint8_t> rgb(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, rgb.data(), 0, nullptr)) return false;
  *w = static_cast<int32_t>(img.width);
  *h = static_cast<int32_t>(img.height);
  red->resize(static_cast<size_t>(*w) * *h);
  for (size_t i = 0; i < red->size(); ++i) (*red)[i] = rgb[3 * i];
  return true;
}

struct Progress {
  int last = -1;  // last printed tenth
};

int32_t print_progress(void* user, double fraction) {
  Progress* p = static_cast<Progress*>(user);
  const int tenth = static_cast<int>(fraction * 10);
  if (tenth != p->last) {
    p->last = tenth;
    std::printf("  progress %3d%%\n", tenth * 10);
    std::fflush(stdout);
  }
  return 0;
}

int usage_error(const std::string& msg) {
  std::fprintf(stderr, "rvk-demo make-ball-table: %s (see --help)\n", msg.c_str());
  return 2;
}

int make_ball_table(int argc, char** argv) {
  std::string texture_path, grid_name = "2016", out;
  long threads = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::printf(
          "usage: rvk-demo make-ball-table [--texture PNG] [--grid 2016|1deg] [--threads N] "
          "OUT.rvkball\n"
          "Generates a ball-pattern table (SPEC 5) and saves it (%d bytes).\n"
          "  --texture PNG  equirectangular ball texture (red channel, white iff >= 128);\n"
          "                 default: rvk's procedural ball\n"
          "  --grid G       2016: B-Human's 2016 grid (-60...60 step 2, 25 blur pairs; default)\n"
          "                 1deg: every 1 degree on a, b, c (-180...179, no blur)\n"
          "  --threads N    worker threads, 0 = all cores (default), at most 256\n"
          "RVK_DEMO_BALL_TABLE=OUT.rvkball makes the ball demo use the table.\n",
          RVK_BALL_TABLE_BYTES);
      return 0;
    } else if (a == "--texture" && i + 1 < argc) {
      texture_path = argv[++i];
    } else if (a == "--grid" && i + 1 < argc) {
      grid_name = argv[++i];
      if (grid_name != "2016" && grid_name != "1deg")
        return usage_error("unknown grid '" + grid_name + "'");
    } else if (a == "--threads" && i + 1 < argc) {
      char* end = nullptr;
      errno = 0;
      threads = std::strtol(argv[++i], &end, 10);
      if (errno || end == argv[i] || *end || threads < 0 || threads > 256)
        return usage_error(std::string("bad thread count '") + argv[i] + "'");
    } else if (out.empty() && !a.empty() && a[0] != '-') {
      out = a;
    } else {
      return usage_error("bad argument '" + a + "'");
    }
  }
  if (out.empty()) return usage_error("no output file");

  std::vector<uint8_t> red;
  rvk_ball_texture tex{};
  if (!texture_path.empty()) {
    int32_t w = 0, h = 0;
    if (!read_png_red(texture_path, &red, &w, &h)) {
      std::fprintf(stderr, "rvk-demo make-ball-table: cannot read the PNG %s\n",
                   texture_path.c_str());
      return 1;
    }
    tex = rvk_ball_texture{sizeof(rvk_ball_texture), w, h, 0, red.data(), w};
  }
  rvk_ball_grid grid;
  grid.struct_size = sizeof grid;
  rvk_ball_table* table = nullptr;
  int32_t st = rvk_ball_grid_preset(
      grid_name == "1deg" ? RVK_BALL_GRID_FULL_1DEG : RVK_BALL_GRID_BHUMAN2016, &grid);
  if (st == RVK_OK) st = rvk_ball_table_create(&table);
  std::printf("generating: %s, grid %s, %ld thread(s)%s\n",
              texture_path.empty() ? "procedural ball" : texture_path.c_str(), grid_name.c_str(),
              threads, threads == 0 ? " (all cores)" : "");
  Progress progress;
  const auto t0 = std::chrono::steady_clock::now();
  if (st == RVK_OK)
    st = rvk_ball_table_generate(table, texture_path.empty() ? nullptr : &tex, &grid,
                                 static_cast<int32_t>(threads), print_progress, &progress);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  uint32_t count = 0;
  if (st == RVK_OK) st = rvk_ball_table_count(table, &count);
  if (st == RVK_OK) st = rvk_ball_table_save_file(table, out.c_str());
  rvk_ball_table_destroy(table);
  if (st != RVK_OK) {
    std::fprintf(stderr, "rvk-demo make-ball-table: %s\n", rvk_status_string(st));
    return 1;
  }
  std::printf("%u patterns in %.3f s (%s path); wrote %s (%d bytes)\n", count, s,
              rvk_isa_name(rvk_selected_isa(RVK_KERNEL_BALL_TABLE)), out.c_str(),
              RVK_BALL_TABLE_BYTES);
  return 0;
}

rvk_demo::CommandRegistrar ball_table_cmd("make-ball-table",
                                          "generate and save a ball-pattern table",
                                          make_ball_table);

}  // namespace
