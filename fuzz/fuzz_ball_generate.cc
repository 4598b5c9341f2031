// Fuzzes rvk_ball_table_generate: grids (values valid and not, NaN, inf, huge; blur lists of
// every length; struct_size), textures (sizes, strides up to the impossible, reserved,
// struct_size), thread counts, cancellation by the progress callback, every ISA restriction;
// then rvk_ball_table_info_get and rvk_ball_grid_preset with every struct_size, and the saved
// table's round trip. Grids the library would accept are run only when their rotation count
// (with blur) is at most 3000, so each input stays fast; larger ones are still validated (by
// a cancelled run). A refused generation must leave the table unchanged.
#include <rvk/rvk.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "fuzz/fuzz_input.h"

namespace {

// An angle: mostly a few degrees to a few hundred, sometimes raw bits.
double angle(rvk_fuzz::Input& in, double scale) {
  const uint8_t m = in.take<uint8_t>();
  if (m < 220) return scale * (in.take<int16_t>() / 32768.0);
  return in.take<double>();
}

// The rotation count the library would compute, or a huge value (rvk.h: n = floor((max - min)
// / step + 1e-9) + 1 per axis); only to bound the work, so approximations are fine.
double rotations(const rvk_ball_grid& g) {
  const double* ax[3] = {&g.a_min_deg, &g.b_min_deg, &g.c_min_deg};
  double total = 1.0 + (g.blur_count > 0 ? g.blur_count : 0);
  for (const double* a : ax) {
    if (!(a[2] > 0) || !std::isfinite(a[0]) || !std::isfinite(a[1]) || !(a[0] <= a[1]))
      return 1e300;
    const double n = std::floor((a[1] - a[0]) / a[2] + 1e-9) + 1;
    if (!(n >= 1)) return 1e300;
    total *= n;
  }
  return total;
}

struct Cancel {
  int calls = 0;
  int cancel_at = -1;  // cancel on this call (-1: never)
};
int32_t progress(void* user, double f) {
  Cancel* c = static_cast<Cancel*>(user);
  if (!(f >= 0.0 && f <= 1.0)) __builtin_trap();
  return c->calls++ == c->cancel_at ? 1 : 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  rvk_fuzz::Input in(data, size);
  const uint8_t mode = in.take<uint8_t>();
  rvk_ball_grid g;
  std::memset(&g, 0, sizeof g);
  g.struct_size = sizeof g;
  if (rvk_ball_grid_preset((mode & 1) ? RVK_BALL_GRID_BHUMAN2016 : RVK_BALL_GRID_FULL_1DEG, &g) !=
      RVK_OK)
    __builtin_trap();
  double* axes = &g.a_min_deg;
  for (int k = 0; k < 9; ++k) {
    const double v = angle(in, k % 3 == 2 ? 90.0 : 400.0);
    if (in.take<uint8_t>() < 160) axes[k] = k % 3 == 2 ? std::fabs(v) + 0.5 : v;
  }
  g.blur_count = (mode & 2) ? in.take<int8_t>() : in.take<uint8_t>() % 5;
  for (int k = 0; k < RVK_BALL_MAX_BLUR; ++k) {
    g.blur_da_deg[k] = angle(in, 10.0);
    g.blur_db_deg[k] = angle(in, 10.0);
  }
  if (mode & 4) g.struct_size = in.take<uint16_t>();
  // Texture: a fuzzed size and stride, backed exactly, by a decoy when it cannot exist, or none.
  const int32_t tw = (mode & 8) ? in.take<int16_t>() : 1 + in.take<uint8_t>() % 40;
  const int32_t th = (mode & 8) ? in.take<int16_t>() : 1 + in.take<uint8_t>() % 20;
  const int64_t ts = in.stride(tw);
  rvk_fuzz::Plane texels(tw, th, ts, 1);
  in.fill(texels.ptr(), texels.bytes);
  rvk_ball_texture tex = {sizeof(rvk_ball_texture), tw, th, 0, texels.ptr(), ts};
  if (mode & 16) tex.struct_size = in.take<uint8_t>();
  if (mode & 32) tex.reserved = in.take<int8_t>();
  const bool use_texture = in.take<uint8_t>() & 1;
  // Mostly 0 ... 4 threads; sometimes negative, above the limit of 256, or up to 31.
  const uint8_t tmode = in.take<uint8_t>();
  const int32_t threads = !(mode & 64) ? tmode % 5
                          : tmode < 16 ? in.take<int16_t>()
                                       : tmode % 40 - 8;
  Cancel cancel;
  cancel.cancel_at = (mode & 128) ? in.take<uint8_t>() % 4 : -1;
  in.pick_isa();

  rvk_ball_table* t = rvk_fuzz::shared_table();
  rvk_ball_table_clear(t);
  rvk_ball_table_insert(t, 4242);  // a marker: a refused or cancelled generation keeps it
  // Too large to run: validate only, cancelled at the first progress report (the library
  // reports 0 before any rotation, after its set-up). A large blurred grid is skipped: its
  // set-up (the blur row cache, up to 256 MiB) alone would take seconds.
  const bool default_grid = (mode & 4) && g.struct_size % 5 == 0;  // NULL: the 1-degree preset
  const bool small = !default_grid && rotations(g) <= 3000;
  Cancel* user = &cancel;
  Cancel stop_at_once;
  stop_at_once.cancel_at = 0;
  if (!small) user = &stop_at_once;
  if (!small && !default_grid && g.blur_count > 0 && g.blur_count <= RVK_BALL_MAX_BLUR &&
      rotations(g) <= 1099511627776.0)
    return 0;
  const int32_t st = rvk_ball_table_generate(t, use_texture ? &tex : nullptr,
                                             default_grid ? nullptr : &g, threads, progress, user);
  uint32_t count = 0;
  int32_t marker = 0;
  if (rvk_ball_table_count(t, &count) != RVK_OK ||
      rvk_ball_table_contains(t, 4242, &marker) != RVK_OK)
    __builtin_trap();
  if (st != RVK_OK) {
    if (count != 1 || !marker) __builtin_trap();  // unchanged
  } else {
    if (use_texture && !texels.real()) __builtin_trap();  // accepted a texture without memory
    if (count == 0) __builtin_trap();                     // every grid has a rotation
  }
  // info_get with every struct_size: bytes beyond it untouched, struct_size never written.
  uint8_t raw[sizeof(rvk_ball_table_info) + 16];
  std::memset(raw, 0xA5, sizeof raw);
  const uint32_t isz = (in.take<uint8_t>() & 1)
                           ? in.take<uint16_t>() % (sizeof(rvk_ball_table_info) + 9)
                           : sizeof(rvk_ball_table_info);
  std::memcpy(raw, &isz, 4);
  const int32_t si = rvk_ball_table_info_get(t, reinterpret_cast<rvk_ball_table_info*>(raw));
  uint32_t back;
  std::memcpy(&back, raw, 4);
  if (back != isz) __builtin_trap();
  for (size_t i = (si == RVK_OK ? isz : 4); i < sizeof raw; ++i)
    if (raw[i] != 0xA5) __builtin_trap();
  if (si == RVK_OK && isz == sizeof(rvk_ball_table_info)) {
    rvk_ball_table_info info;
    std::memcpy(&info, raw, sizeof info);
    if (info.pattern_count != count) __builtin_trap();
  }
  // grid_preset with any preset and struct_size.
  uint8_t graw[sizeof(rvk_ball_grid) + 16];
  std::memset(graw, 0x5A, sizeof graw);
  const uint32_t gsz = (in.take<uint8_t>() & 1) ? in.take<uint16_t>() % (sizeof(rvk_ball_grid) + 9)
                                                : sizeof(rvk_ball_grid);
  std::memcpy(graw, &gsz, 4);
  const int32_t sp =
      rvk_ball_grid_preset(in.take<int8_t>(), reinterpret_cast<rvk_ball_grid*>(graw));
  for (size_t i = (sp == RVK_OK ? gsz : 4); i < sizeof graw; ++i)
    if (graw[i] != 0x5A) __builtin_trap();
  // Whatever the table holds now saves and loads back to the same bytes.
  std::vector<uint8_t> a(RVK_BALL_TABLE_BYTES), b(RVK_BALL_TABLE_BYTES);
  int64_t n = 0;
  if (rvk_ball_table_save(t, a.data(), RVK_BALL_TABLE_BYTES, &n) != RVK_OK) __builtin_trap();
  rvk_ball_table* u = nullptr;
  if (rvk_ball_table_create(&u) != RVK_OK) __builtin_trap();
  if (rvk_ball_table_load(u, a.data(), n) != RVK_OK) __builtin_trap();
  if (rvk_ball_table_save(u, b.data(), RVK_BALL_TABLE_BYTES, &n) != RVK_OK || a != b)
    __builtin_trap();
  rvk_ball_table_destroy(u);
  return 0;
}
