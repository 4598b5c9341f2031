// Save / load of HCL tables: a versioned little-endian format with a CRC-32 over everything
// before it (layout in rvk.h). Loading checks the whole buffer before it writes anything.
#include <cstring>

#include "kernels/api/error_detail.h"
#include "kernels/api/hcl_api.h"
#include "kernels/api/validate.h"

namespace rvk {
namespace {

constexpr char kMagic[6] = {'R', 'V', 'K', 'H', 'C', 'L'};
constexpr int64_t kHeaderBytes = 124;  // up to the cells
constexpr int64_t kClassOffset = 12;
constexpr int64_t kCountOffset = 120;
constexpr int64_t kOverheadBytes = kHeaderBytes + 4;

// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320), one table look-up per byte.
struct Crc32Table {
  uint32_t t[256];
  constexpr Crc32Table() : t() {
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
      t[i] = c;
    }
  }
};
constexpr Crc32Table kCrc;

uint32_t crc32(const uint8_t* p, int64_t n) {
  uint32_t c = 0xFFFFFFFFu;
  for (int64_t i = 0; i < n; ++i) c = kCrc.t[(c ^ p[i]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

void put_u32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
uint32_t get_u32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 |
         static_cast<uint32_t>(p[2]) << 16 | static_cast<uint32_t>(p[3]) << 24;
}

}  // namespace
}  // namespace rvk

extern "C" {

RVK_API int32_t rvk_hcl_table_save(const rvk_hcl_classes* classes, int32_t bits_y, int32_t bits_u,
                                   int32_t bits_v, const uint8_t* table, int64_t table_bytes,
                                   uint8_t* buf, int64_t buf_bytes, int64_t* written) {
  using namespace rvk;
  detail_begin("rvk_hcl_table_save");
  if (!table || !written)
    return fail(RVK_ERR_NULL_POINTER, "%s is NULL", table ? "written" : "table");
  int64_t cells = 0;
  int32_t st = hcl_check_bits_named(bits_y, bits_u, bits_v, &cells);
  if (st != RVK_OK) return st;
  if (table_bytes < cells)
    return fail(RVK_ERR_BUFFER_TOO_SMALL,
                "table_bytes = %lld, allowed >= 2^(bits_y + bits_u + bits_v) = %lld",
                static_cast<long long>(table_bytes), static_cast<long long>(cells));
  rvk_hcl_classes cs;
  if ((st = hcl_read_classes_named(classes, &cs)) != RVK_OK) return st;
  for (int64_t i = 0; i < cells; ++i)
    if (table[i] > 15)
      return fail(RVK_ERR_BAD_PARAM, "table[%lld] = %d, allowed 0 ... 15 (class ids)",
                  static_cast<long long>(i), table[i]);
  const int64_t need = kOverheadBytes + cells;
  if (buf && buf_bytes < need) {
    *written = need;
    return fail(RVK_ERR_BUFFER_TOO_SMALL,
                "buf_bytes = %lld, allowed >= %lld (128 + the table's cells)",
                static_cast<long long>(buf_bytes), static_cast<long long>(need));
  }
  if (!buf) {
    *written = need;
    return RVK_OK;
  }
  if (hcl_ranges_overlap(buf, need, table, cells) ||
      hcl_ranges_overlap(buf, need, classes, hcl_classes_span(classes)) ||
      hcl_ranges_overlap(buf, need, written, sizeof *written))
    return fail(RVK_ERR_OVERLAP, "buf (%p, %lld bytes) overlaps %s", static_cast<void*>(buf),
                static_cast<long long>(need),
                hcl_ranges_overlap(buf, need, table, cells)                         ? "table"
                : hcl_ranges_overlap(buf, need, classes, hcl_classes_span(classes)) ? "classes"
                                                                                    : "written");

  std::memset(buf, 0, static_cast<size_t>(kHeaderBytes));
  std::memcpy(buf, kMagic, sizeof kMagic);
  buf[6] = static_cast<uint8_t>(RVK_HCL_FORMAT_VERSION & 0xFF);
  buf[7] = static_cast<uint8_t>(RVK_HCL_FORMAT_VERSION >> 8);
  buf[8] = static_cast<uint8_t>(bits_y);
  buf[9] = static_cast<uint8_t>(bits_u);
  buf[10] = static_cast<uint8_t>(bits_v);
  buf[11] = static_cast<uint8_t>(cs.count);
  for (int32_t k = 0; k < cs.count; ++k) {
    const rvk_hcl_class& c = cs.classes[k];
    uint8_t* e = buf + kClassOffset + 7 * k;
    const int32_t f[7] = {c.id, c.h_min, c.h_max, c.c_min, c.c_max, c.l_min, c.l_max};
    for (int i = 0; i < 7; ++i) e[i] = static_cast<uint8_t>(f[i]);
  }
  put_u32(buf + kCountOffset, static_cast<uint32_t>(cells));
  std::memcpy(buf + kHeaderBytes, table, static_cast<size_t>(cells));
  put_u32(buf + kHeaderBytes + cells, crc32(buf, kHeaderBytes + cells));
  *written = need;
  return RVK_OK;
}

RVK_API int32_t rvk_hcl_table_load(const uint8_t* buf, int64_t bytes, rvk_hcl_classes* classes,
                                   int32_t* bits_y, int32_t* bits_u, int32_t* bits_v,
                                   uint8_t* table, int64_t table_bytes) {
  using namespace rvk;
  detail_begin("rvk_hcl_table_load");
  if (!buf) return fail(RVK_ERR_NULL_POINTER, "buf is NULL");
  if (bytes <= 0)
    return fail(RVK_ERR_CORRUPT_DATA, "bytes = %lld, allowed >= %lld (an HCL table)",
                static_cast<long long>(bytes), static_cast<long long>(kOverheadBytes + 8));
  // Identity first (a foreign buffer is incompatible, whatever its length), then the length.
  const int64_t magic_bytes = bytes < 6 ? bytes : 6;
  if (std::memcmp(buf, kMagic, static_cast<size_t>(magic_bytes)) != 0)
    return fail(RVK_ERR_INCOMPATIBLE_DATA, "buf: no \"RVKHCL\" magic (not an HCL table)");
  if (bytes < 8)
    return fail(RVK_ERR_CORRUPT_DATA, "buf: %lld bytes, truncated inside the header",
                static_cast<long long>(bytes));
  if ((buf[6] | buf[7] << 8) != RVK_HCL_FORMAT_VERSION)
    return fail(RVK_ERR_INCOMPATIBLE_DATA, "buf: format version %d, this library reads %d",
                buf[6] | buf[7] << 8, RVK_HCL_FORMAT_VERSION);
  if (bytes < kOverheadBytes)
    return fail(RVK_ERR_CORRUPT_DATA, "buf: %lld bytes, truncated inside the header (%lld bytes)",
                static_cast<long long>(bytes), static_cast<long long>(kHeaderBytes));
  int64_t cells = 0;
  const int32_t by = buf[8], bu = buf[9], bv = buf[10];
  if (hcl_check_bits(by, bu, bv, &cells) != RVK_OK)
    return fail(RVK_ERR_CORRUPT_DATA, "buf: bits %d, %d, %d, allowed 1 ... 8 each and a sum <= 24",
                by, bu, bv);
  if (bytes != kOverheadBytes + cells || get_u32(buf + kCountOffset) != cells)
    return fail(RVK_ERR_CORRUPT_DATA,
                "buf: %lld bytes with cell count %u, bits %d, %d, %d need %lld cells, %lld bytes",
                static_cast<long long>(bytes), get_u32(buf + kCountOffset), by, bu, bv,
                static_cast<long long>(cells), static_cast<long long>(kOverheadBytes + cells));
  if (crc32(buf, kHeaderBytes + cells) != get_u32(buf + kHeaderBytes + cells))
    return fail(RVK_ERR_CORRUPT_DATA, "buf: checksum mismatch");
  // The checksum holds; still refuse fields no writer of this format produces.
  rvk_hcl_classes cs;
  std::memset(&cs, 0, sizeof cs);
  cs.struct_size = sizeof cs;
  cs.count = buf[11];
  if (cs.count > RVK_HCL_MAX_CLASSES)
    return fail(RVK_ERR_CORRUPT_DATA, "buf: class count %d, allowed 0 ... %d", cs.count,
                RVK_HCL_MAX_CLASSES);
  for (int32_t k = 0; k < RVK_HCL_MAX_CLASSES; ++k) {
    const uint8_t* e = buf + kClassOffset + 7 * k;
    if (k >= cs.count) {
      for (int i = 0; i < 7; ++i)
        if (e[i]) return fail(RVK_ERR_CORRUPT_DATA, "buf: unused class entry %d is not zero", k);
      continue;
    }
    cs.classes[k] = rvk_hcl_class{e[0], e[1], e[2], e[3], e[4], e[5], e[6]};
  }
  for (int64_t i = kClassOffset + 7 * RVK_HCL_MAX_CLASSES; i < kCountOffset; ++i)
    if (buf[i])
      return fail(RVK_ERR_CORRUPT_DATA, "buf: reserved header byte %lld is not zero",
                  static_cast<long long>(i));
  rvk_hcl_classes checked;
  if (hcl_read_classes(&cs, &checked) != RVK_OK)
    return fail(RVK_ERR_CORRUPT_DATA, "buf: a class entry is out of range (see rvk_hcl_class)");
  const uint8_t* cell = buf + kHeaderBytes;
  for (int64_t i = 0; i < cells; ++i)
    if (cell[i] > 15)
      return fail(RVK_ERR_CORRUPT_DATA, "buf: cell %lld = %d, allowed 0 ... 15",
                  static_cast<long long>(i), cell[i]);

  // Outputs: checked completely before the first write.
  if (classes) {
    uint32_t size = 0;
    std::memcpy(&size, classes, sizeof size);
    if (size != sizeof(rvk_hcl_classes))
      return fail(RVK_ERR_BAD_STRUCT_SIZE,
                  "classes->struct_size = %u, allowed exactly sizeof(rvk_hcl_classes) = %u", size,
                  static_cast<unsigned>(sizeof(rvk_hcl_classes)));
  }
  if (table && table_bytes < cells)
    return fail(RVK_ERR_BUFFER_TOO_SMALL,
                "table_bytes = %lld, allowed >= %lld (the stored table's cells)",
                static_cast<long long>(table_bytes), static_cast<long long>(cells));
  const void* outs[5] = {classes, bits_y, bits_u, bits_v, table};
  static const char* const out_names[5] = {"classes", "bits_y", "bits_u", "bits_v", "table"};
  const int64_t sizes[5] = {classes ? static_cast<int64_t>(sizeof *classes) : 0, 4, 4, 4, cells};
  for (int i = 0; i < 5; ++i) {
    if (hcl_ranges_overlap(outs[i], sizes[i], buf, bytes))
      return fail(RVK_ERR_OVERLAP, "%s overlaps buf", out_names[i]);
    for (int j = i + 1; j < 5; ++j)
      if (hcl_ranges_overlap(outs[i], sizes[i], outs[j], sizes[j]))
        return fail(RVK_ERR_OVERLAP, "%s and %s overlap", out_names[i], out_names[j]);
  }
  if (classes) *classes = checked;
  if (bits_y) *bits_y = by;
  if (bits_u) *bits_u = bu;
  if (bits_v) *bits_v = bv;
  if (table) std::memcpy(table, cell, static_cast<size_t>(cells));
  return RVK_OK;
}

}  // extern "C"
