// The ball-pattern table ABI (SPEC §5): sample points, set operations, lookups, grid presets.
// Generation lives in kernels/ball/generate.*, the byte format in kernels/ball/format.*.
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <new>

#include <memory>
#include <thread>

#include "kernels/api/error_detail.h"
#include "kernels/api/file_io.h"
#include "kernels/api/validate.h"
#include "kernels/ball/format.h"
#include "kernels/ball/generate.h"
#include "kernels/ball/samples.h"
#include "kernels/ball/table.h"
#include "rvk/rvk.h"

namespace {

void reset_info(rvk_ball_table_info* info) {
  std::memset(info, 0, sizeof *info);
  info->struct_size = sizeof *info;
  info->surface = RVK_BALL_SURFACE_NONE;
  info->sample_hash = rvk::ball::sample_hash();
}

bool overlaps(const void* a, size_t na, const void* b, size_t nb) {
  const uintptr_t a0 = reinterpret_cast<uintptr_t>(a), b0 = reinterpret_cast<uintptr_t>(b);
  return a0 < b0 + nb && b0 < a0 + na;
}

// Validates a grid (already read with defaults) and fills the job's axes and blur lists.
int32_t grid_to_job(const rvk_ball_grid& g, rvk::ball::GenerateJob* job) {
  const double* axes[3] = {&g.a_min_deg, &g.b_min_deg, &g.c_min_deg};
  if (!rvk::ball::grid_valid(g)) return RVK_ERR_BAD_PARAM;
  std::vector<double>* out[3] = {&job->a, &job->b, &job->c};
  try {
    for (int k = 0; k < 3; ++k) *out[k] = rvk::ball::grid_axis(axes[k][0], axes[k][1], axes[k][2]);
    job->blur_da.assign(g.blur_da_deg, g.blur_da_deg + g.blur_count);
    job->blur_db.assign(g.blur_db_deg, g.blur_db_deg + g.blur_count);
  } catch (const std::bad_alloc&) {
    return RVK_ERR_OUT_OF_MEMORY;
  }
  return RVK_OK;
}

}  // namespace

namespace rvk {

// The presets of rvk.h, whole (struct_size = sizeof, unused blur entries zero).
static int32_t grid_preset(int32_t preset, rvk_ball_grid* out) {
  rvk_ball_grid& g = *out;
  std::memset(&g, 0, sizeof g);
  g.struct_size = sizeof g;
  if (preset == RVK_BALL_GRID_FULL_1DEG) {
    g.a_min_deg = g.b_min_deg = g.c_min_deg = -180;
    g.a_max_deg = g.b_max_deg = g.c_max_deg = 179;
    g.a_step_deg = g.b_step_deg = g.c_step_deg = 1;
  } else if (preset == RVK_BALL_GRID_BHUMAN2016) {
    g.a_min_deg = g.b_min_deg = g.c_min_deg = -60;
    g.a_max_deg = g.b_max_deg = g.c_max_deg = 60;
    g.a_step_deg = g.b_step_deg = g.c_step_deg = 2;
    static const double offs[5] = {-5, -3, -1, 1, 3};
    g.blur_count = 25;
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) {
        g.blur_da_deg[5 * i + j] = offs[i];
        g.blur_db_deg[5 * i + j] = offs[j];
      }
  } else {
    return RVK_ERR_BAD_PARAM;
  }
  return RVK_OK;
}

uint32_t ball_table_isa_paths() { return ball::ball_row_table().paths(); }
}  // namespace rvk

extern "C" {

RVK_API int32_t rvk_ball_sample_points(double* xyz) {
  rvk::detail_begin("rvk_ball_sample_points");
  if (!xyz) return rvk::fail(RVK_ERR_NULL_POINTER, "xyz is NULL");
  for (int i = 0; i < rvk::ball::kSampleCount; ++i) {
    xyz[3 * i] = rvk::ball::kSamples[i].x;
    xyz[3 * i + 1] = rvk::ball::kSamples[i].y;
    xyz[3 * i + 2] = rvk::ball::kSamples[i].z;
  }
  return RVK_OK;
}

RVK_API int32_t rvk_ball_table_create(rvk_ball_table** out) {
  rvk::detail_begin("rvk_ball_table_create");
  if (!out) return rvk::fail(RVK_ERR_NULL_POINTER, "out is NULL");
  rvk_ball_table* t = new (std::nothrow) rvk_ball_table;
  if (!t)
    return rvk::fail(RVK_ERR_OUT_OF_MEMORY, "cannot allocate a table (%u bytes)",
                     static_cast<unsigned>(sizeof *t));
  t->set.clear();
  reset_info(&t->info);
  *out = t;
  return RVK_OK;
}

RVK_API void rvk_ball_table_destroy(rvk_ball_table* table) { delete table; }

RVK_API int32_t rvk_ball_table_clear(rvk_ball_table* table) {
  rvk::detail_begin("rvk_ball_table_clear");
  if (!table) return rvk::fail(RVK_ERR_NULL_POINTER, "table is NULL");
  table->set.clear();
  reset_info(&table->info);
  return RVK_OK;
}

RVK_API int32_t rvk_ball_table_insert(rvk_ball_table* table, uint32_t pattern) {
  rvk::detail_begin("rvk_ball_table_insert");
  if (!table) return rvk::fail(RVK_ERR_NULL_POINTER, "table is NULL");
  if (pattern >= rvk::ball::kPatternCount)
    return rvk::fail(RVK_ERR_BAD_PARAM, "pattern = %u, allowed 0 ... %u", pattern,
                     static_cast<unsigned>(rvk::ball::kPatternCount - 1));
  table->set.insert(pattern);
  table->info.surface = RVK_BALL_SURFACE_EDITED;
  return RVK_OK;
}

RVK_API int32_t rvk_ball_table_count(const rvk_ball_table* table, uint32_t* count) {
  rvk::detail_begin("rvk_ball_table_count");
  if (!table || !count)
    return rvk::fail(RVK_ERR_NULL_POINTER, "%s is NULL", table ? "count" : "table");
  *count = table->set.count();
  return RVK_OK;
}

RVK_API int32_t rvk_ball_table_contains(const rvk_ball_table* table, uint32_t pattern,
                                        int32_t* found) {
  rvk::detail_begin("rvk_ball_table_contains");
  if (!table || !found)
    return rvk::fail(RVK_ERR_NULL_POINTER, "%s is NULL", table ? "found" : "table");
  if (pattern >= rvk::ball::kPatternCount)
    return rvk::fail(RVK_ERR_BAD_PARAM, "pattern = %u, allowed 0 ... %u", pattern,
                     static_cast<unsigned>(rvk::ball::kPatternCount - 1));
  *found = table->set.contains(pattern) ? 1 : 0;
  return RVK_OK;
}

RVK_API int32_t rvk_ball_table_contains_batch(const rvk_ball_table* table, const uint32_t* patterns,
                                              int32_t count, uint8_t* found) {
  rvk::detail_begin("rvk_ball_table_contains_batch");
  if (!table) return rvk::fail(RVK_ERR_NULL_POINTER, "table is NULL");
  if (count < 0) return rvk::fail(RVK_ERR_BAD_SIZE, "count = %d, allowed >= 0", count);
  if (count == 0) return RVK_OK;
  if (!patterns || !found)
    return rvk::fail(RVK_ERR_NULL_POINTER, "%s is NULL (count = %d)",
                     patterns ? "found" : "patterns", count);
  const size_t n = static_cast<size_t>(count);
  uint32_t any_high = 0;
  for (size_t i = 0; i < n; ++i) any_high |= patterns[i];
  if (any_high >= rvk::ball::kPatternCount) {
    size_t i = 0;
    while (patterns[i] < rvk::ball::kPatternCount) ++i;
    return rvk::fail(RVK_ERR_BAD_PARAM, "patterns[%zu] = %u, allowed 0 ... %u", i, patterns[i],
                     static_cast<unsigned>(rvk::ball::kPatternCount - 1));
  }
  if (overlaps(patterns, n * sizeof(uint32_t), found, n))
    return rvk::fail(RVK_ERR_OVERLAP, "patterns (%p, %zu bytes) and found (%p, %zu bytes) overlap",
                     static_cast<const void*>(patterns), n * sizeof(uint32_t),
                     static_cast<void*>(found), n);
  const uint64_t* w = table->set.words;
  for (size_t i = 0; i < n; ++i) {
    const uint32_t p = patterns[i];
    found[i] = static_cast<uint8_t>((w[p >> 6] >> (p & 63)) & 1u);
  }
  return RVK_OK;
}

RVK_API int32_t rvk_ball_table_bits(const rvk_ball_table* table, uint8_t* bits, int64_t bytes) {
  rvk::detail_begin("rvk_ball_table_bits");
  if (!table || !bits)
    return rvk::fail(RVK_ERR_NULL_POINTER, "%s is NULL", table ? "bits" : "table");
  if (bytes < static_cast<int64_t>(rvk::ball::kPatternCount / 8))
    return rvk::fail(
        RVK_ERR_BUFFER_TOO_SMALL, "bytes = %lld, allowed >= %lld (one bit per pattern)",
        static_cast<long long>(bytes), static_cast<long long>(rvk::ball::kPatternCount / 8));
  for (size_t i = 0; i < rvk::ball::kSetWords; ++i)
    for (int k = 0; k < 8; ++k)
      bits[8 * i + k] = static_cast<uint8_t>(table->set.words[i] >> (8 * k));
  return RVK_OK;
}

RVK_API int32_t rvk_ball_table_info_get(const rvk_ball_table* table, rvk_ball_table_info* info) {
  rvk::detail_begin("rvk_ball_table_info_get");
  if (!table || !info)
    return rvk::fail(RVK_ERR_NULL_POINTER, "%s is NULL", table ? "info" : "table");
  rvk_ball_table_info full = table->info;
  full.struct_size = sizeof full;
  full.pattern_count = table->set.count();
  const int32_t st = rvk::write_struct(full, info);
  return st == RVK_OK ? st
                      : rvk::fail_struct_size(st, "info", info->struct_size, sizeof full,
                                              alignof(rvk_ball_table_info));
}

RVK_API int32_t rvk_ball_grid_preset(int32_t preset, rvk_ball_grid* grid) {
  rvk::detail_begin("rvk_ball_grid_preset");
  if (!grid) return rvk::fail(RVK_ERR_NULL_POINTER, "grid is NULL");
  rvk_ball_grid g;
  int32_t st = rvk::grid_preset(preset, &g);
  if (st != RVK_OK)
    return rvk::fail(
        st, "preset = %d, allowed RVK_BALL_GRID_FULL_1DEG (%d) or RVK_BALL_GRID_BHUMAN2016 (%d)",
        preset, RVK_BALL_GRID_FULL_1DEG, RVK_BALL_GRID_BHUMAN2016);
  st = rvk::write_struct(g, grid);
  return st == RVK_OK ? st
                      : rvk::fail_struct_size(st, "grid", grid->struct_size, sizeof g,
                                              alignof(rvk_ball_grid));
}

RVK_API int32_t rvk_ball_table_generate(rvk_ball_table* table, const rvk_ball_texture* texture,
                                        const rvk_ball_grid* grid, int32_t threads,
                                        rvk_progress_fn progress, void* user) {
  using namespace rvk;
  detail_begin("rvk_ball_table_generate");
  if (!table) return fail(RVK_ERR_NULL_POINTER, "table is NULL");
  ScopedDefaultFloatEnv fenv;  // the grid checks and axis values too (the workers hold their own)
  rvk_ball_texture tex;
  std::memset(&tex, 0, sizeof tex);
  tex.struct_size = sizeof tex;
  if (texture) {
    // A texture has no meaningful defaults (its pointer and sizes), so only the full struct.
    uint32_t size = 0;
    std::memcpy(&size, texture, sizeof size);
    if (size != sizeof(rvk_ball_texture))
      return fail(RVK_ERR_BAD_STRUCT_SIZE,
                  "texture->struct_size = %u, allowed exactly sizeof(rvk_ball_texture) = %u", size,
                  static_cast<unsigned>(sizeof(rvk_ball_texture)));
    int32_t st = read_params_named(texture, &tex, "texture");
    if (st != RVK_OK) return st;
    if (!tex.data) return fail(RVK_ERR_NULL_POINTER, "texture->data is NULL");
    if (tex.width < 1 || tex.height < 1 || tex.width > (1 << 24) || tex.height > (1 << 24))
      return fail(RVK_ERR_BAD_SIZE,
                  "texture->width = %d, texture->height = %d, allowed 1 ... 2^24 each", tex.width,
                  tex.height);
    const PlaneRef plane = {tex.data, tex.stride, tex.width, tex.height, 1};
    if ((st = check_plane_named(plane, "texture->data")) != RVK_OK) return st;
    if (tex.reserved != 0)
      return fail(RVK_ERR_BAD_PARAM, "texture->reserved = %d, allowed 0", tex.reserved);
  }
  rvk_ball_grid g;
  grid_preset(RVK_BALL_GRID_FULL_1DEG, &g);
  int32_t st = read_params_named(grid, &g, "grid");
  if (st != RVK_OK) return st;
  if (threads < 0 || threads > 256)
    return fail(RVK_ERR_BAD_PARAM, "threads = %d, allowed 0 (all cores) ... 256", threads);
  ball::GenerateJob job;
  if ((st = grid_to_job(g, &job)) != RVK_OK)
    return fail(st, "grid: a range, step or blur offset is out of range (see rvk_ball_grid)");
  for (int k = g.blur_count; k < RVK_BALL_MAX_BLUR; ++k) g.blur_da_deg[k] = g.blur_db_deg[k] = 0;
  if (threads == 0) {
    const unsigned hc = std::thread::hardware_concurrency();
    threads = hc == 0 ? 1 : static_cast<int32_t>(hc > 256 ? 256 : hc);
  }
  job.threads = threads;
  job.progress = progress;
  job.user = user;
  std::unique_ptr<ball::TextureSurface> surface;
  std::unique_ptr<ball::PatternSet> set;
  try {
    set.reset(new ball::PatternSet);
    if (texture) {
      surface.reset(new ball::TextureSurface);
      surface->width = tex.width;
      surface->height = tex.height;
      surface->white.resize(static_cast<size_t>(tex.width) * static_cast<size_t>(tex.height));
      for (int32_t r = 0; r < tex.height; ++r)
        for (int32_t c = 0; c < tex.width; ++c)
          surface->white[static_cast<size_t>(r) * tex.width + c] =
              tex.data[r * tex.stride + c] >= 128 ? 1 : 0;
      surface->hash = ball::fnv1a(surface->white.data(), surface->white.size());
      job.texture = surface.get();
    }
  } catch (const std::bad_alloc&) {
    return fail(RVK_ERR_OUT_OF_MEMORY, "cannot allocate the pattern set or texture surface");
  }
  if ((st = ball::generate(job, set.get())) != RVK_OK)
    return st == RVK_ERR_CANCELLED
               ? fail(st, "progress returned nonzero: cancelled, table unchanged")
               : fail(st, "generation failed (%s)", rvk_status_string(st));
  table->set = *set;
  reset_info(&table->info);
  table->info.surface = texture ? RVK_BALL_SURFACE_TEXTURE : RVK_BALL_SURFACE_PROCEDURAL;
  if (texture) {
    table->info.texture_width = tex.width;
    table->info.texture_height = tex.height;
    table->info.texture_hash = surface->hash;
  }
  table->info.grid = g;
  table->info.grid.struct_size = sizeof g;
  return RVK_OK;
}

RVK_API int32_t rvk_ball_table_save(const rvk_ball_table* table, uint8_t* buf, int64_t buf_bytes,
                                    int64_t* written) {
  rvk::detail_begin("rvk_ball_table_save");
  if (!table || !written)
    return rvk::fail(RVK_ERR_NULL_POINTER, "%s is NULL", table ? "written" : "table");
  if (!buf) {
    *written = rvk::ball::kTableBytes;
    return RVK_OK;
  }
  if (buf_bytes < rvk::ball::kTableBytes) {
    *written = rvk::ball::kTableBytes;
    return rvk::fail(
        RVK_ERR_BUFFER_TOO_SMALL, "buf_bytes = %lld, allowed >= %lld (the table's size)",
        static_cast<long long>(buf_bytes), static_cast<long long>(rvk::ball::kTableBytes));
  }
  if (overlaps(buf, static_cast<size_t>(rvk::ball::kTableBytes), table, sizeof *table) ||
      overlaps(buf, static_cast<size_t>(rvk::ball::kTableBytes), written, sizeof *written))
    return rvk::fail(
        RVK_ERR_OVERLAP, "buf (%p, %lld bytes) overlaps %s", static_cast<void*>(buf),
        static_cast<long long>(rvk::ball::kTableBytes),
        overlaps(buf, static_cast<size_t>(rvk::ball::kTableBytes), table, sizeof *table)
            ? "table"
            : "written");
  rvk::ball::serialize(*table, buf);
  *written = rvk::ball::kTableBytes;
  return RVK_OK;
}

RVK_API int32_t rvk_ball_table_load(rvk_ball_table* table, const uint8_t* buf, int64_t bytes) {
  rvk::detail_begin("rvk_ball_table_load");
  if (!table || !buf) return rvk::fail(RVK_ERR_NULL_POINTER, "%s is NULL", table ? "buf" : "table");
  if (bytes < 0)
    return rvk::fail(RVK_ERR_BAD_SIZE, "bytes = %lld, allowed >= 0", static_cast<long long>(bytes));
  if (overlaps(buf, static_cast<size_t>(bytes), table, sizeof *table))
    return rvk::fail(RVK_ERR_OVERLAP, "buf (%p, %lld bytes) and table overlap",
                     static_cast<const void*>(buf), static_cast<long long>(bytes));
  return rvk::ball::deserialize(buf, bytes, table);
}

RVK_API int32_t rvk_ball_table_save_file(const rvk_ball_table* table, const char* path) {
  rvk::detail_begin("rvk_ball_table_save_file");
  if (!table || !path)
    return rvk::fail(RVK_ERR_NULL_POINTER, "%s is NULL", table ? "path" : "table");
  std::unique_ptr<uint8_t[]> buf(new (std::nothrow) uint8_t[rvk::ball::kTableBytes]);
  if (!buf)
    return rvk::fail(RVK_ERR_OUT_OF_MEMORY, "cannot allocate %lld bytes",
                     static_cast<long long>(rvk::ball::kTableBytes));
  rvk::ball::serialize(*table, buf.get());
  return rvk::write_file_atomic(path, buf.get(), static_cast<size_t>(rvk::ball::kTableBytes));
}

RVK_API int32_t rvk_ball_table_load_file(rvk_ball_table* table, const char* path) {
  rvk::detail_begin("rvk_ball_table_load_file");
  if (!table || !path)
    return rvk::fail(RVK_ERR_NULL_POINTER, "%s is NULL", table ? "path" : "table");
  const size_t cap = static_cast<size_t>(rvk::ball::kTableBytes) + 1;  // +1: detect longer files
  std::unique_ptr<uint8_t[]> buf(new (std::nothrow) uint8_t[cap]);
  if (!buf) return rvk::fail(RVK_ERR_OUT_OF_MEMORY, "cannot allocate %zu bytes", cap);
  size_t n = 0;
  const int32_t st = rvk::read_regular_file(path, buf.get(), cap, &n);
  if (st != RVK_OK) return st;
  return rvk::ball::deserialize(buf.get(), static_cast<int64_t>(n), table);
}

}  // extern "C"
