// The HCL table entry points (SPEC §2): class sets, table size, build (threads), apply and the
// H, C, L planes. Validate, pick the ISA once, loop the row / slab kernel.
#include <cstddef>
#include <cstring>
#include <exception>
#include <new>
#include <thread>
#include <vector>

#include "kernels/api/hcl_api.h"
#include "kernels/api/error_detail.h"
#include "kernels/api/validate.h"

namespace rvk {

const IsaTable<HclBuildSlabFn>& hcl_build_table() {
  static const IsaTable<HclBuildSlabFn> table = RVK_ISA_TABLE(hcl_build_slab);
  return table;
}
const IsaTable<HclApplyRowFn>& hcl_apply_table() {
  static const IsaTable<HclApplyRowFn> table = RVK_ISA_TABLE(hcl_apply_row);
  return table;
}
const IsaTable<HclPlanesRowFn>& hcl_planes_table() {
  static const IsaTable<HclPlanesRowFn> table = {portable::hcl_planes_row, nullptr, nullptr,
                                                 nullptr, nullptr};
  return table;
}
uint32_t hcl_build_isa_paths() { return hcl_build_table().paths(); }
uint32_t hcl_apply_isa_paths() { return hcl_apply_table().paths(); }
uint32_t hcl_planes_isa_paths() { return hcl_planes_table().paths(); }

int32_t hcl_check_bits(int32_t by, int32_t bu, int32_t bv, int64_t* cells) {
  if (!in_range(by, 1, 8) || !in_range(bu, 1, 8) || !in_range(bv, 1, 8) || by + bu + bv > 24)
    return RVK_ERR_BAD_PARAM;
  *cells = int64_t{1} << (by + bu + bv);
  return RVK_OK;
}

int64_t hcl_classes_span(const rvk_hcl_classes* user) {
  if (!user) return 0;
  uint32_t size = 0;
  std::memcpy(&size, user, sizeof size);
  return size;
}

// hcl_check_bits and hcl_read_classes with a detail, for the entry points of this file (the
// table format's load maps their statuses to RVK_ERR_CORRUPT_DATA itself).
int32_t hcl_check_bits_named(int32_t by, int32_t bu, int32_t bv, int64_t* cells) {
  const int32_t st = hcl_check_bits(by, bu, bv, cells);
  return fail_if(st, "bits_y = %d, bits_u = %d, bits_v = %d, allowed 1 ... 8 each and a sum <= 24",
                 by, bu, bv);
}

int32_t hcl_read_classes(const rvk_hcl_classes* user, rvk_hcl_classes* out);

int32_t hcl_read_classes_named(const rvk_hcl_classes* user, rvk_hcl_classes* out) {
  const int32_t st = hcl_read_classes(user, out);
  if (st == RVK_OK) return st;
  uint32_t size = 0;
  int32_t count = 0;
  std::memcpy(&size, user, sizeof size);
  std::memcpy(&count, reinterpret_cast<const char*>(user) + offsetof(rvk_hcl_classes, count),
              sizeof count);
  if (st == RVK_ERR_BAD_STRUCT_SIZE)
    return fail(st,
                "classes->struct_size = %u for count = %d, allowed a multiple of 4 from 8 + count "
                "* %u up to %u",
                size, count, static_cast<unsigned>(sizeof(rvk_hcl_class)),
                static_cast<unsigned>(sizeof(rvk_hcl_classes)));
  if (!in_range(count, 0, RVK_HCL_MAX_CLASSES))
    return fail(st, "classes->count = %d, allowed 0 ... %d", count, RVK_HCL_MAX_CLASSES);
  for (int32_t k = 0; k < count; ++k) {
    rvk_hcl_class c;
    std::memcpy(
        &c, reinterpret_cast<const char*>(user) + offsetof(rvk_hcl_classes, classes) + k * sizeof c,
        sizeof c);
    rvk_hcl_classes one;
    std::memset(&one, 0, sizeof one);
    one.struct_size = sizeof one;
    one.count = 1;
    one.classes[0] = c;
    rvk_hcl_classes scratch;
    if (hcl_read_classes(&one, &scratch) != RVK_OK)
      return fail(st,
                  "classes->classes[%d] = {id %d, h %d ... %d, c %d ... %d, l %d ... %d}, allowed "
                  "id 1 ... 15, "
                  "h 0 ... 255 (wrapping), c and l 0 ... 255 with min <= max",
                  k, c.id, c.h_min, c.h_max, c.c_min, c.c_max, c.l_min, c.l_max);
  }
  return fail(st, "classes: refused");
}

void hcl_default_classes(rvk_hcl_classes* out) {
  std::memset(out, 0, sizeof *out);
  out->struct_size = sizeof(rvk_hcl_classes);
  const rvk_hcl_class defaults[kHclDefaultCount] = {
      {RVK_HCL_CLASS_WHITE, 0, 255, 0, 30, 140, 255},
      {RVK_HCL_CLASS_BLACK, 0, 255, 0, 30, 0, 60},
      {RVK_HCL_CLASS_FIELD, 50, 120, 16, 255, 16, 220},
      {RVK_HCL_CLASS_ORANGE, 5, 30, 60, 255, 40, 230},
      {RVK_HCL_CLASS_YELLOW, 31, 50, 60, 255, 60, 245},
  };
  out->count = kHclDefaultCount;
  std::memcpy(out->classes, defaults, sizeof defaults);
}

int32_t hcl_read_classes(const rvk_hcl_classes* user, rvk_hcl_classes* out) {
  std::memset(out, 0, sizeof *out);
  if (!user) {
    hcl_default_classes(out);
    return RVK_OK;
  }
  uint32_t size = 0;
  int32_t count = 0;
  std::memcpy(&size, user, sizeof size);
  const uint32_t head = offsetof(rvk_hcl_classes, classes);
  if (size % 4 != 0 || size < head || size > sizeof(rvk_hcl_classes))
    return RVK_ERR_BAD_STRUCT_SIZE;
  std::memcpy(&count, reinterpret_cast<const char*>(user) + offsetof(rvk_hcl_classes, count),
              sizeof count);
  if (!in_range(count, 0, RVK_HCL_MAX_CLASSES)) return RVK_ERR_BAD_PARAM;
  if (size < head + static_cast<uint32_t>(count) * sizeof(rvk_hcl_class))
    return RVK_ERR_BAD_STRUCT_SIZE;
  out->struct_size = sizeof(rvk_hcl_classes);
  out->count = count;
  std::memcpy(out->classes, reinterpret_cast<const char*>(user) + head,
              static_cast<size_t>(count) * sizeof(rvk_hcl_class));
  for (int32_t k = 0; k < count; ++k) {
    const rvk_hcl_class& c = out->classes[k];
    if (!in_range(c.id, 1, 15) || !in_range(c.h_min, 0, 255) || !in_range(c.h_max, 0, 255) ||
        !in_range(c.c_min, 0, 255) || !in_range(c.c_max, c.c_min, 255) ||
        !in_range(c.l_min, 0, 255) || !in_range(c.l_max, c.l_min, 255))
      return RVK_ERR_BAD_PARAM;
  }
  return RVK_OK;
}

HclClassSet hcl_class_set(const rvk_hcl_classes& cs) {
  HclClassSet s;
  std::memset(&s, 0, sizeof s);
  s.count = cs.count;
  for (int32_t k = 0; k < cs.count; ++k) {
    const rvk_hcl_class& c = cs.classes[k];
    s.id[k] = static_cast<uint8_t>(c.id);
    s.h_min[k] = static_cast<uint8_t>(c.h_min);
    s.h_width[k] = static_cast<uint8_t>(c.h_max - c.h_min);  // mod 256
    s.c_min[k] = static_cast<uint8_t>(c.c_min);
    s.c_max[k] = static_cast<uint8_t>(c.c_max);
    s.l_min[k] = static_cast<uint8_t>(c.l_min);
    s.l_max[k] = static_cast<uint8_t>(c.l_max);
  }
  return s;
}

bool hcl_ranges_overlap(const void* a, int64_t an, const void* b, int64_t bn) {
  if (!a || !b || an <= 0 || bn <= 0) return false;
  const uintptr_t a0 = reinterpret_cast<uintptr_t>(a), b0 = reinterpret_cast<uintptr_t>(b);
  return a0 < b0 + static_cast<uintptr_t>(bn) && b0 < a0 + static_cast<uintptr_t>(an);
}

namespace {

// Runs slabs [first, last) of a build on the calling thread (with its own float environment:
// MXCSR is per thread).
void build_slabs(HclBuildSlabFn fn, const HclBuildCtx* ctx, int32_t by, int32_t first, int32_t last,
                 uint8_t* table) {
  ScopedDefaultFloatEnv fenv;
  for (int32_t yi = first; yi < last; ++yi)
    fn(*ctx, hcl_math::cell_centre(yi, by), table + static_cast<int64_t>(yi) * ctx->uv_cells);
}

int32_t build(const rvk_hcl_classes& cs, int32_t by, int32_t bu, int32_t bv, int32_t threads,
              uint8_t* table) {
  const int32_t uv_cells = 1 << (bu + bv);
  const int32_t padded = uv_cells > kHclBuildBlock ? uv_cells : kHclBuildBlock;
  std::vector<int16_t> offsets(3 * static_cast<size_t>(padded), 0);
  int16_t* dr = offsets.data();
  int16_t* dg = dr + padded;
  int16_t* db = dg + padded;
  for (int32_t ui = 0; ui < (1 << bu); ++ui) {
    const int32_t u = hcl_math::cell_centre(ui, bu) - 128;
    for (int32_t vi = 0; vi < (1 << bv); ++vi) {
      const int32_t v = hcl_math::cell_centre(vi, bv) - 128, k = (ui << bv) | vi;
      dr[k] = static_cast<int16_t>(hcl_math::offset_r(u, v));
      dg[k] = static_cast<int16_t>(hcl_math::offset_g(u, v));
      db[k] = static_cast<int16_t>(hcl_math::offset_b(u, v));
    }
  }
  const HclBuildCtx ctx{hcl_class_set(cs), by, uv_cells, padded, dr, dg, db};
  const HclBuildSlabFn fn = hcl_build_table().select();

  const int32_t slabs = 1 << by;
  if (threads == 0) {
    const unsigned hw = std::thread::hardware_concurrency();
    threads = hw == 0 ? 1 : (hw > 64 ? 64 : static_cast<int32_t>(hw));
  }
  if (threads > slabs) threads = slabs;
  // Contiguous shares of slabs; share t is [t * slabs / threads, (t + 1) * slabs / threads).
  std::vector<std::thread> workers;
  std::vector<int32_t> orphaned;  // shares whose thread could not be started
  workers.reserve(static_cast<size_t>(threads));
  orphaned.reserve(static_cast<size_t>(threads));
  for (int32_t t = 1; t < threads; ++t) {
    const int32_t first = t * slabs / threads, last = (t + 1) * slabs / threads;
    try {
      workers.emplace_back(build_slabs, fn, &ctx, by, first, last, table);
    } catch (const std::exception&) {
      orphaned.push_back(t);
    }
  }
  build_slabs(fn, &ctx, by, 0, slabs / threads, table);
  for (int32_t t : orphaned)
    build_slabs(fn, &ctx, by, t * slabs / threads, (t + 1) * slabs / threads, table);
  for (std::thread& w : workers) w.join();
  return RVK_OK;
}

}  // namespace
}  // namespace rvk

extern "C" {

RVK_API int32_t rvk_hcl_classes_default(rvk_hcl_classes* classes) {
  using namespace rvk;
  detail_begin("rvk_hcl_classes_default");
  if (!classes) return fail(RVK_ERR_NULL_POINTER, "classes is NULL");
  uint32_t size = 0;
  std::memcpy(&size, classes, sizeof size);
  if (size % 4 != 0 || size < kHclDefaultsSize || size > sizeof(rvk_hcl_classes))
    return fail(RVK_ERR_BAD_STRUCT_SIZE,
                "classes->struct_size = %u, allowed a multiple of 4 from %u (the %d default "
                "classes) up to %u",
                size, kHclDefaultsSize, kHclDefaultCount,
                static_cast<unsigned>(sizeof(rvk_hcl_classes)));
  rvk_hcl_classes full;
  hcl_default_classes(&full);
  std::memcpy(reinterpret_cast<char*>(classes) + sizeof(uint32_t),
              reinterpret_cast<const char*>(&full) + sizeof(uint32_t), size - sizeof(uint32_t));
  return RVK_OK;
}

RVK_API int32_t rvk_hcl_table_size(int32_t bits_y, int32_t bits_u, int32_t bits_v, int64_t* bytes) {
  rvk::detail_begin("rvk_hcl_table_size");
  if (!bytes) return rvk::fail(RVK_ERR_NULL_POINTER, "bytes is NULL");
  int64_t cells = 0;
  const int32_t st = rvk::hcl_check_bits_named(bits_y, bits_u, bits_v, &cells);
  if (st != RVK_OK) return st;
  *bytes = cells;
  return RVK_OK;
}

RVK_API int32_t rvk_hcl_table_build(const rvk_hcl_classes* classes, int32_t bits_y, int32_t bits_u,
                                    int32_t bits_v, int32_t threads, uint8_t* table,
                                    int64_t table_bytes) {
  using namespace rvk;
  detail_begin("rvk_hcl_table_build");
  if (!table) return fail(RVK_ERR_NULL_POINTER, "table is NULL");
  int64_t cells = 0;
  int32_t st = hcl_check_bits_named(bits_y, bits_u, bits_v, &cells);
  if (st != RVK_OK) return st;
  if (table_bytes < cells)
    return fail(RVK_ERR_BUFFER_TOO_SMALL,
                "table_bytes = %lld, allowed >= 2^(bits_y + bits_u + bits_v) = %lld",
                static_cast<long long>(table_bytes), static_cast<long long>(cells));
  rvk_hcl_classes cs;
  if ((st = hcl_read_classes_named(classes, &cs)) != RVK_OK) return st;
  if (!in_range(threads, 0, 64))
    return fail(RVK_ERR_BAD_PARAM, "threads = %d, allowed 0 (all cores) ... 64", threads);
  if (hcl_ranges_overlap(classes, hcl_classes_span(classes), table, cells))
    return fail(RVK_ERR_OVERLAP, "table overlaps classes");
  try {
    return build(cs, bits_y, bits_u, bits_v, threads, table);
  } catch (const std::bad_alloc&) {
    return fail(RVK_ERR_OUT_OF_MEMORY, "cannot allocate the build's workers");
  } catch (...) {
    return fail(RVK_ERR_OUT_OF_MEMORY, "cannot start the build's workers");
  }
}

RVK_API int32_t rvk_hcl_apply(const uint8_t* src, int64_t src_stride, int32_t width, int32_t height,
                              int32_t format, const uint8_t* table, int64_t table_bytes,
                              int32_t bits_y, int32_t bits_u, int32_t bits_v, uint8_t* dst,
                              int64_t dst_stride) {
  using namespace rvk;
  static const char* const names[2] = {"src", "dst"};
  detail_begin("rvk_hcl_apply");
  if (!src || !table || !dst)
    return fail(RVK_ERR_NULL_POINTER, "%s is NULL", !src ? "src" : !table ? "table" : "dst");
  int32_t st = check_size_named(width, height);
  if (st != RVK_OK || (st = check_even_width(width)) != RVK_OK) return st;
  const PlaneRef planes[2] = {{src, src_stride, width, height, 2},
                              {dst, dst_stride, width, height, 1}};
  if ((st = check_planes_named(planes, names, 2)) != RVK_OK) return st;
  if ((st = check_format_named(format)) != RVK_OK) return st;
  int64_t cells = 0;
  if ((st = hcl_check_bits_named(bits_y, bits_u, bits_v, &cells)) != RVK_OK) return st;
  if (table_bytes < cells)
    return fail(RVK_ERR_BUFFER_TOO_SMALL,
                "table_bytes = %lld, allowed >= 2^(bits_y + bits_u + bits_v) = %lld",
                static_cast<long long>(table_bytes), static_cast<long long>(cells));
  if ((st = check_no_overlap_named(planes, names, 2)) != RVK_OK) return st;
  const PlaneRef tab{table, cells, static_cast<int32_t>(cells), 1, 1};
  if (plane_span(tab) < 0)
    return fail(RVK_ERR_SIZE_OVERFLOW, "table: %lld bytes do not fit the address space",
                static_cast<long long>(cells));
  if (planes_overlap(tab, planes[1])) return fail(RVK_ERR_OVERLAP, "dst overlaps table");

  const HclApplyParams p{format, bits_y, bits_u, bits_v, table};
  const HclApplyRowFn row = hcl_apply_table().select();
  for (int32_t y = 0; y < height; ++y) row(src + y * src_stride, width, p, dst + y * dst_stride);
  return RVK_OK;
}

RVK_API int32_t rvk_hcl_planes(const uint8_t* src, int64_t src_stride, int32_t width,
                               int32_t height, int32_t format, uint8_t* h, int64_t h_stride,
                               uint8_t* c, int64_t c_stride, uint8_t* l, int64_t l_stride) {
  using namespace rvk;
  const PlaneRef planes[4] = {{src, src_stride, width, height, 2},
                              {h, h_stride, width, height, 1},
                              {c, c_stride, width, height, 1},
                              {l, l_stride, width, height, 1}};
  static const char* const names[4] = {"src", "h", "c", "l"};
  detail_begin("rvk_hcl_planes");
  if (!src) return fail(RVK_ERR_NULL_POINTER, "src is NULL");
  if (!h && !c && !l)
    return fail(RVK_ERR_NO_OUTPUT, "every output (h, c, l) is NULL: give at least one");
  int32_t st = check_size_named(width, height);
  if (st != RVK_OK || (st = check_even_width(width)) != RVK_OK) return st;
  if ((st = check_planes_named(planes, names, 4)) != RVK_OK) return st;
  if ((st = check_format_named(format)) != RVK_OK) return st;
  if ((st = check_no_overlap_named(planes, names, 4)) != RVK_OK) return st;
  const HclPlanesRowFn row = hcl_planes_table().select();
  ScopedDefaultFloatEnv fenv;  // C = round(sqrt(...)) in double
  for (int32_t y = 0; y < height; ++y)
    row(src + y * src_stride, width, format, h ? h + y * h_stride : nullptr,
        c ? c + y * c_stride : nullptr, l ? l + y * l_stride : nullptr);
  return RVK_OK;
}

}  // extern "C"
