// The ball demo (SPEC §5): the ball check of the frame's known balls, drawn over the gray frame.
//
// Table: built once per run on B-Human's 2016 grid from the procedural ball model (about 0.1 s
// on all cores), or loaded from the file named by the environment variable RVK_DEMO_BALL_TABLE
// (e.g. a texture table written by `rvk-demo make-ball-table --texture ...`).
// Candidates: the balls this demo knows by frame name (kKnownBalls: the approximate centres and
// radii of ../shared/data/real/README.md), or for the built-in frame the ball
// rvk_render_demo_frame draws. Each is checked as given ("nominal"); if that is rejected, a
// small local search (centre +-3 px in 1 px steps, radius x 0.85 ... 1.15 in 0.05 steps, 343
// candidates, as tests/ball_check_real_test.cc) is tried and its first accepted candidate, if
// any, is the one drawn. Frames without a known ball write no picture.
//
// Picture <name>_ball.png: the gray frame as RGB; per candidate its circle (pixels whose centre
// lies within 0.5 px of the circle) in green if accepted, red if rejected; each of its 20
// samples as a 3x3 dot, white or black by its pattern bit (b_i > t), mid grey when no
// threshold exists, inside a 5x5 ring: blue for a sample inside the image, red for one outside
// (drawn clamped to the border); draw_inset's enlarged copy of the first ball's surroundings in
// the top right corner; below, the legend strip (demo.h, with_legend) naming every mark.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "tools/rvk-demo/demo.h"

namespace {

using namespace rvk_demo;

struct KnownBall {
  const char* frame;  // file stem
  double cx, cy, r;   // README: "approx." by eye, or the centre of the COCO box
};

// ../shared/data/real/README.md, the five frames with a ball.
const KnownBall kKnownBalls[] = {
    {"htwk_ChinaTest2015GAB03B_AnyBallTest3_00049806_U_640x480", 22, 217, 22},
    {"htwk_ChinaTest2015GAB03B_AnyBallTest3_00070111_U_640x480", 543, 295, 17},
    {"htwk_GO2018G5C_MrBurns_00312222_U_640x480", 285, 85, 16},
    {"naoth_OUTDOOR5-bottom_18795_640x480", 194.15, 117.9, 40.4},  // box [152.9, 78.4, 82.5, 79.0]
    {"runswift2019_Image1_640x480", 348, 230, 58},
};

const char* verdict_name(int32_t v) {
  static const char* const n[5] = {"accepted", "outside", "no_threshold", "low_contrast",
                                   "not_in_table"};
  return v >= 0 && v < 5 ? n[v] : "?";
}

std::vector<rvk_ball_candidate> known_candidates(const DemoInput& in) {
  std::vector<rvk_ball_candidate> c;
  if (in.name.rfind("demo_", 0) == 0) {
    // rvk_render_demo_frame draws the ball on a 640 x 480 canvas at centre (130, 420), radius
    // 40, and pixel (x, y) samples the canvas at ((x + 0.5) * 640 / W, (y + 0.5) * 480 / H):
    // the centre is at pixel (130 * W / 640 - 0.5, 420 * H / 480 - 0.5).
    const double sx = in.width / 640.0, sy = in.height / 480.0;
    c.push_back({130 * sx - 0.5, 420 * sy - 0.5, 40 * std::min(sx, sy)});
    return c;
  }
  for (const KnownBall& b : kKnownBalls)
    if (in.name == b.frame) c.push_back({b.cx, b.cy, b.r});
  return c;
}

// The table, once per run.
const rvk_ball_table* demo_table(int32_t* status) {
  static rvk_ball_table* table = nullptr;
  static int32_t st = RVK_OK;
  static bool done = false;
  if (done) {
    *status = st;
    return table;
  }
  done = true;
  if ((st = rvk_ball_table_create(&table)) != RVK_OK) {
    *status = st;
    return table = nullptr;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const char* file = std::getenv("RVK_DEMO_BALL_TABLE");
  if (file && *file) {
    st = rvk_ball_table_load_file(table, file);
  } else {
    rvk_ball_grid grid;
    grid.struct_size = sizeof grid;
    st = rvk_ball_grid_preset(RVK_BALL_GRID_BHUMAN2016, &grid);
    if (st == RVK_OK) st = rvk_ball_table_generate(table, nullptr, &grid, 0, nullptr, nullptr);
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  uint32_t count = 0;
  if (st == RVK_OK) st = rvk_ball_table_count(table, &count);
  if (st == RVK_OK)
    std::printf("  table: %s, %u patterns (%.1f ms)\n",
                file && *file
                    ? file
                    : "procedural ball, B-Human 2016 grid (-60...60 step 2, 25 blur pairs)",
                count, ms);
  *status = st;
  return table;
}

void put(std::vector<uint8_t>* rgb, int32_t w, int32_t h, int32_t x, int32_t y, Rgb8 c) {
  if (x < 0 || y < 0 || x >= w || y >= h) return;
  uint8_t* p = rgb->data() + 3 * (static_cast<size_t>(y) * w + x);
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
}

void draw_circle(std::vector<uint8_t>* rgb, int32_t w, int32_t h, const rvk_ball_candidate& c,
                 Rgb8 col) {
  const double lo = std::max(0.0, c.radius - 0.5), hi = c.radius + 0.5;
  const int32_t x0 = static_cast<int32_t>(std::floor(c.cx - hi)),
                x1 = static_cast<int32_t>(std::ceil(c.cx + hi));
  const int32_t y0 = static_cast<int32_t>(std::floor(c.cy - hi)),
                y1 = static_cast<int32_t>(std::ceil(c.cy + hi));
  for (int32_t y = std::max(0, y0); y <= std::min(h - 1, y1); ++y)
    for (int32_t x = std::max(0, x0); x <= std::min(w - 1, x1); ++x) {
      const double dx = x - c.cx, dy = y - c.cy, d2 = dx * dx + dy * dy;
      if (d2 >= lo * lo && d2 < hi * hi) put(rgb, w, h, x, y, col);
    }
}

void draw_samples(std::vector<uint8_t>* rgb, int32_t w, int32_t h, const rvk_ball_check_result& r) {
  for (int i = 0; i < RVK_BALL_SAMPLE_COUNT; ++i) {
    const bool inside = r.px[i] >= 0 && r.px[i] < w && r.py[i] >= 0 && r.py[i] < h;
    const int32_t x = std::clamp(r.px[i], 0, w - 1), y = std::clamp(r.py[i], 0, h - 1);
    Rgb8 dot{128, 128, 128};
    if (r.threshold >= 0) {
      const bool white = (r.pattern >> (RVK_BALL_SAMPLE_COUNT - 1 - i)) & 1u;
      dot = white ? Rgb8{255, 255, 255} : Rgb8{0, 0, 0};
    }
    const Rgb8 ring = inside ? Rgb8{0, 128, 255} : Rgb8{255, 0, 0};
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx)
        put(rgb, w, h, x + dx, y + dy, (std::abs(dx) == 2 || std::abs(dy) == 2) ? ring : dot);
  }
}

// The inset: the surroundings of candidate c (its bounding box + 3 px, clipped) scaled up k
// times (k = 4, or the largest k >= 2 for which it fits in the right half, k * size + 2 <= W / 2
// and <= H; none if k < 2), nearest neighbour, in the top right corner at (W - k * cw - 1, 1)
// with a 1-pixel yellow frame around it, so that the marks can be read at 1:1.
void draw_inset(std::vector<uint8_t>* rgb, int32_t w, int32_t h, const rvk_ball_candidate& c) {
  const int x0 = std::max(0, static_cast<int>(std::floor(c.cx - c.radius)) - 3);
  const int x1 = std::min(w - 1, static_cast<int>(std::ceil(c.cx + c.radius)) + 3);
  const int y0 = std::max(0, static_cast<int>(std::floor(c.cy - c.radius)) - 3);
  const int y1 = std::min(h - 1, static_cast<int>(std::ceil(c.cy + c.radius)) + 3);
  const int cw = x1 - x0 + 1, ch = y1 - y0 + 1;
  if (cw <= 0 || ch <= 0) return;
  int k = 4;
  while (k >= 2 && (k * cw + 2 > w / 2 || k * ch + 2 > h)) --k;
  if (k < 2) return;
  const std::vector<uint8_t> src = *rgb;
  const int ox = w - k * cw - 1, oy = 1;
  for (int y = oy - 1; y <= oy + k * ch; ++y)
    for (int x = ox - 1; x <= ox + k * cw; ++x) {
      uint8_t* d = &(*rgb)[3 * (static_cast<size_t>(y) * w + x)];
      if (y == oy - 1 || y == oy + k * ch || x == ox - 1 || x == ox + k * cw) {
        d[0] = 255, d[1] = 255, d[2] = 0;
        continue;
      }
      const uint8_t* p = &src[3 * (static_cast<size_t>(y0 + (y - oy) / k) * w + x0 + (x - ox) / k)];
      d[0] = p[0], d[1] = p[1], d[2] = p[2];
    }
}

void print_result(const char* label, const rvk_ball_candidate& c, const rvk_ball_check_result& r) {
  std::printf("  %s (%.2f, %.2f, r %.2f): %s", label, c.cx, c.cy, c.radius,
              verdict_name(r.verdict));
  if (r.threshold >= 0)
    std::printf(" (t %d, mean dark %d, bright %d, pattern 0x%05x)", r.threshold, r.mean_dark,
                r.mean_bright, r.pattern);
  std::printf("\n");
}

int run_ball(const DemoInput& in, const DemoOptions& opt) {
  const int32_t w = in.width, h = in.height;
  const size_t n = static_cast<size_t>(w) * h;
  std::vector<uint8_t> gray(n);
  int32_t st = rvk_yuv422_split(in.yuyv.data(), 2 * static_cast<int64_t>(w), w, h, RVK_FORMAT_YUYV,
                                nullptr, gray.data(), w, nullptr, 0, nullptr, 0, nullptr, 0);
  if (st != RVK_OK) return st;
  const std::vector<rvk_ball_candidate> nominal = known_candidates(in);
  if (nominal.empty()) {
    std::printf("  no known ball in this frame: no picture\n");
    return RVK_OK;
  }
  const rvk_ball_table* table = demo_table(&st);
  if (st != RVK_OK) return st;

  rvk_ball_check_result init{};
  init.struct_size = sizeof init;
  std::vector<rvk_ball_candidate> shown;
  std::vector<rvk_ball_check_result> shown_r;
  for (const rvk_ball_candidate& c : nominal) {
    rvk_ball_check_result r = init;
    if ((st = rvk_ball_check(gray.data(), w, w, h, table, &c, nullptr, &r)) != RVK_OK) return st;
    print_result("ball", c, r);
    rvk_ball_candidate best = c;
    rvk_ball_check_result best_r = r;
    if (r.verdict != RVK_BALL_ACCEPTED) {
      std::vector<rvk_ball_candidate> s;
      for (int dy = -3; dy <= 3; ++dy)
        for (int dx = -3; dx <= 3; ++dx)
          for (int k = -3; k <= 3; ++k)
            s.push_back({c.cx + dx, c.cy + dy, c.radius * (1.0 + 0.05 * k)});
      std::vector<rvk_ball_check_result> rs(s.size(), init);
      if ((st = rvk_ball_check_batch(gray.data(), w, w, h, table, s.data(),
                                     static_cast<int32_t>(s.size()), nullptr, rs.data())) != RVK_OK)
        return st;
      int accepted = 0;
      for (size_t k = 0; k < s.size(); ++k)
        if (rs[k].verdict == RVK_BALL_ACCEPTED && accepted++ == 0) {
          best = s[k];
          best_r = rs[k];
        }
      std::printf("    local search: %d / %zu candidates accepted%s\n", accepted, s.size(),
                  accepted ? "; drawn: the first" : "; drawn: the nominal one");
      if (accepted) print_result("drawn", best, best_r);
    }
    shown.push_back(best);
    shown_r.push_back(best_r);
  }
  std::printf(
      "  legend: circle green = accepted, red = rejected; sample dots white/black = pattern bit "
      "(b_i > t), grey = no threshold; dot ring blue = inside the image, red = outside\n");

  std::vector<uint8_t> rgb(3 * n);
  for (size_t i = 0; i < n; ++i) rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = gray[i];
  for (size_t k = 0; k < shown.size(); ++k) {
    const bool ok = shown_r[k].verdict == RVK_BALL_ACCEPTED;
    draw_circle(&rgb, w, h, shown[k], ok ? Rgb8{0, 255, 0} : Rgb8{255, 0, 0});
    draw_samples(&rgb, w, h, shown_r[k]);
  }
  draw_inset(&rgb, w, h, shown[0]);
  const std::vector<LegendEntry> legend = {{true, {0, 255, 0}, "accepted"},
                                           {true, {255, 0, 0}, "rejected"},
                                           {true, {255, 255, 255}, "sample bit 1 (b > t)"},
                                           {true, {0, 0, 0}, "bit 0"},
                                           {true, {128, 128, 128}, "no threshold"},
                                           {true, {0, 128, 255}, "ring: sample inside"},
                                           {true, {255, 0, 0}, "outside the image"},
                                           {true, {255, 255, 0}, "inset: enlarged"}};
  if ((st = save_rgb(opt, in, "ball", rgb, w, h, legend)) != RVK_OK) return st;

  // Timed: the local search around the first ball, 343 candidates in one batch call.
  std::vector<rvk_ball_candidate> s;
  for (int k = 0; k < 343; ++k)
    s.push_back({nominal[0].cx + k % 7 - 3, nominal[0].cy + (k / 7) % 7 - 3,
                 nominal[0].radius * (1.0 + 0.05 * (k / 49 - 3))});
  std::vector<rvk_ball_check_result> rs(s.size(), init);
  print_timing_header();
  return time_per_isa("ball check, 343 candidates", RVK_KERNEL_BALL_CHECK, opt.repeat, [&]() {
    return rvk_ball_check_batch(gray.data(), w, w, h, table, s.data(),
                                static_cast<int32_t>(s.size()), nullptr, rs.data());
  });
}

DemoRegistrar ball_demo("ball", 40, run_ball);

// ---- rvk-demo ball FRAME --candidate x,y,r: one-call detection of any candidate -------------

// The response as a bar 3 px high above the fit, Q / 65535 of the fitted diameter long.
void draw_bar(std::vector<uint8_t>* rgb, int32_t w, int32_t h, double cx, double top, double len,
              Rgb8 col) {
  for (int32_t dy = 0; dy < 3; ++dy)
    for (int32_t dx = 0; dx < static_cast<int32_t>(len); ++dx)
      put(rgb, w, h, static_cast<int32_t>(cx - len / 2) + dx, static_cast<int32_t>(top) - 6 + dy,
          col);
}

bool parse_candidate(const char* s, rvk_ball_candidate* c) {
  char* end = nullptr;
  double v[3];
  const char* p = s;
  for (int i = 0; i < 3; ++i) {
    v[i] = std::strtod(p, &end);
    if (end == p || (i < 2 && *end != ',') || (i == 2 && *end != '\0')) return false;
    p = end + 1;
  }
  *c = {v[0], v[1], v[2]};
  return true;
}

int ball_command(int argc, char** argv) {
  std::string frame, out_dir = "rvk-demo-out";
  std::vector<rvk_ball_candidate> cands;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    rvk_ball_candidate c;
    if (a == "--help" || a == "-h") {
      std::printf(
          "usage: rvk-demo ball FRAME_WxH.yuyv|demo --candidate X,Y,R [--candidate ...] [--out "
          "DIR]\n"
          "Runs rvk_ball_detect (defaults; procedural 2016 table, or $RVK_DEMO_BALL_TABLE) on "
          "each\n"
          "rough candidate of any frame and writes <DIR>/<frame>_ball_fit.png: the candidate\n"
          "(yellow), the fitted outline (green accepted / red rejected) with its response as a "
          "bar\n"
          "above it (full width = Q 65535), and the 20 samples of the checked circle.\n");
      return 0;
    } else if (a == "--candidate" && i + 1 < argc && parse_candidate(argv[i + 1], &c)) {
      cands.push_back(c);
      ++i;
    } else if (a == "--out" && i + 1 < argc) {
      out_dir = argv[++i];
    } else if (frame.empty() && !a.empty() && a[0] != '-') {
      frame = a;
    } else {
      std::fprintf(stderr, "rvk-demo ball: bad argument '%s' (see --help)\n", a.c_str());
      return 2;
    }
  }
  if (frame.empty() || cands.empty()) {
    std::fprintf(stderr,
                 "rvk-demo ball: give FRAME and at least one --candidate X,Y,R (see --help)\n");
    return 2;
  }
  DemoInput in;
  if (frame == "demo") {
    in.width = 640;
    in.height = 480;
    in.name = "demo_640x480";
    in.yuyv.resize(2 * 640 * 480);
    rvk_render_demo_frame(640, 480, in.yuyv.data(), 2 * 640);
  } else {
    if (!read_file(frame, &in.yuyv) || !size_from_name(frame, &in.width, &in.height) ||
        in.yuyv.size() != 2 * static_cast<size_t>(in.width) * in.height) {
      std::fprintf(stderr, "rvk-demo ball: cannot read %s as name_WxH.yuyv\n", frame.c_str());
      return 1;
    }
    const size_t slash = frame.rfind('/'), dot = frame.rfind('.');
    in.name = frame.substr(slash == std::string::npos ? 0 : slash + 1);
    if (dot != std::string::npos && dot > (slash == std::string::npos ? 0 : slash + 1))
      in.name = frame.substr(slash == std::string::npos ? 0 : slash + 1,
                             dot - (slash == std::string::npos ? 0 : slash + 1));
  }
  const int32_t w = in.width, h = in.height;
  std::vector<uint8_t> gray(static_cast<size_t>(w) * h);
  int32_t st = rvk_yuv422_split(in.yuyv.data(), 2 * static_cast<int64_t>(w), w, h, RVK_FORMAT_YUYV,
                                nullptr, gray.data(), w, nullptr, 0, nullptr, 0, nullptr, 0);
  const rvk_ball_table* table = st == RVK_OK ? demo_table(&st) : nullptr;
  int64_t bytes = 0;
  if (st == RVK_OK) st = rvk_ball_detect_scratch_bytes(w, h, &bytes);
  if (st != RVK_OK) {
    std::fprintf(stderr, "rvk-demo ball: %s\n", rvk_status_string(st));
    return 1;
  }
  std::vector<uint8_t> scratch(static_cast<size_t>(bytes));
  std::vector<uint8_t> rgb(3 * gray.size());
  for (size_t i = 0; i < gray.size(); ++i) rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = gray[i];
  for (const rvk_ball_candidate& c : cands) {
    rvk_ball_detect_result r{};
    r.struct_size = sizeof r;
    if ((st = rvk_ball_detect(gray.data(), w, w, h, table, &c, nullptr, scratch.data(), bytes,
                              &r)) != RVK_OK) {
      std::fprintf(stderr, "rvk-demo ball: candidate (%g, %g, %g): %s\n", c.cx, c.cy, c.radius,
                   rvk_status_string(st));
      return 1;
    }
    const bool ok = r.verdict == RVK_BALL_ACCEPTED;
    const rvk_ball_candidate fit{r.x16 / 16.0, r.y16 / 16.0, r.radius16 / 16.0};
    std::printf(
        "  candidate (%.2f, %.2f, r %.2f): fit (%.2f, %.2f, r %.2f), response %d (%.3f); %s", c.cx,
        c.cy, c.radius, fit.cx, fit.cy, fit.radius, r.response, r.response / 65535.0,
        r.verdict == RVK_BALL_REJECT_WEAK_FIT ? "weak fit" : verdict_name(r.verdict));
    if (r.check_index > 0)
      std::printf(" at recheck %d (%.2f, %.2f, r %.2f)", r.check_index, r.cx, r.cy,
                  r.checked_radius);
    if (r.threshold >= 0)
      std::printf(" (t %d, mean dark %d, bright %d, pattern 0x%05x)", r.threshold, r.mean_dark,
                  r.mean_bright, r.pattern);
    std::printf("\n");
    draw_circle(&rgb, w, h, c, Rgb8{255, 220, 0});
    draw_circle(&rgb, w, h, fit, ok ? Rgb8{0, 255, 0} : Rgb8{255, 0, 0});
    draw_bar(&rgb, w, h, fit.cx, fit.cy - fit.radius, 2 * fit.radius * r.response / 65535.0,
             ok ? Rgb8{0, 255, 0} : Rgb8{255, 0, 0});
    if (r.check_index >= 0) {  // the 20 samples of the checked circle
      const rvk_ball_candidate at{r.cx, r.cy, r.checked_radius};
      rvk_ball_check_result cr{};
      cr.struct_size = sizeof cr;
      if (rvk_ball_check(gray.data(), w, w, h, table, &at, nullptr, &cr) == RVK_OK)
        draw_samples(&rgb, w, h, cr);
    }
  }
  draw_inset(&rgb, w, h, cands[0]);
  const std::vector<LegendEntry> legend = {{true, {255, 220, 0}, "candidate"},
                                           {true, {0, 255, 0}, "fit, accepted"},
                                           {true, {255, 0, 0}, "fit, rejected"},
                                           {false, {0, 0, 0}, "bar: response q (full = 65535)"},
                                           {true, {0, 128, 255}, "ring: a sample"},
                                           {true, {255, 255, 255}, "its bit 1"},
                                           {true, {0, 0, 0}, "bit 0"},
                                           {true, {255, 255, 0}, "inset: enlarged"}};
  DemoOptions opt;
  opt.out_dir = out_dir;
  if ((st = make_dirs(out_dir)) != RVK_OK ||
      (st = save_rgb(opt, in, "ball_fit", rgb, w, h, legend)) != RVK_OK) {
    std::fprintf(stderr, "rvk-demo ball: %s\n", rvk_status_string(st));
    return 1;
  }
  return 0;
}

CommandRegistrar ball_cmd("ball",
                          "rvk_ball_detect of --candidate X,Y,R on any frame, with a picture",
                          ball_command);

}  // namespace

std::vector<rvk_ball_candidate> rvk_demo::demo_ball_candidates(const DemoInput& in) {
  return known_candidates(in);
}
