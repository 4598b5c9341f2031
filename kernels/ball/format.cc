// Ball-table serialization: little-endian fields, the bit set, an FNV-1a 64 checksum.
#include "kernels/ball/format.h"

#include <cmath>
#include <cstring>

#include "kernels/api/error_detail.h"
#include "kernels/ball/generate.h"

namespace rvk {
namespace ball {

namespace {

constexpr char kMagic[8] = {'R', 'V', 'K', 'B', 'A', 'L', 'L', '\0'};
constexpr size_t kBitsOffset = kHeaderBytes;
constexpr size_t kSumOffset = kHeaderBytes + kPatternCount / 8;

void put32(uint8_t* p, uint32_t v) {
  for (int k = 0; k < 4; ++k) p[k] = static_cast<uint8_t>(v >> (8 * k));
}
void put64(uint8_t* p, uint64_t v) {
  for (int k = 0; k < 8; ++k) p[k] = static_cast<uint8_t>(v >> (8 * k));
}
void putf64(uint8_t* p, double d) {
  uint64_t v;
  std::memcpy(&v, &d, sizeof v);
  put64(p, v);
}
uint32_t get32(const uint8_t* p) {
  uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v |= static_cast<uint32_t>(p[k]) << (8 * k);
  return v;
}
uint64_t get64(const uint8_t* p) {
  uint64_t v = 0;
  for (int k = 0; k < 8; ++k) v |= static_cast<uint64_t>(p[k]) << (8 * k);
  return v;
}
double getf64(const uint8_t* p) {
  const uint64_t v = get64(p);
  double d;
  std::memcpy(&d, &v, sizeof d);
  return d;
}

}  // namespace

void serialize(const rvk_ball_table& t, uint8_t* buf) {
  std::memset(buf, 0, kHeaderBytes);
  std::memcpy(buf, kMagic, 8);
  put32(buf + 8, kFormatVersion);
  put32(buf + 12, kHeaderBytes);
  put32(buf + 16, kSampleCount);
  put32(buf + 20, kBitOrder);
  put64(buf + 24, sample_hash());
  put32(buf + 32, t.set.count());
  const rvk_ball_table_info& in = t.info;
  put32(buf + 36, static_cast<uint32_t>(in.surface));
  put32(buf + 40, static_cast<uint32_t>(in.texture_width));
  put32(buf + 44, static_cast<uint32_t>(in.texture_height));
  put64(buf + 48, in.texture_hash);
  put32(buf + 56, static_cast<uint32_t>(in.grid.blur_count));
  const rvk_ball_grid& g = in.grid;
  const double axes[9] = {g.a_min_deg,  g.a_max_deg, g.a_step_deg, g.b_min_deg, g.b_max_deg,
                          g.b_step_deg, g.c_min_deg, g.c_max_deg,  g.c_step_deg};
  for (int k = 0; k < 9; ++k) putf64(buf + 64 + 8 * k, axes[k]);
  for (int k = 0; k < RVK_BALL_MAX_BLUR; ++k) {
    putf64(buf + 136 + 8 * k, g.blur_da_deg[k]);
    putf64(buf + 392 + 8 * k, g.blur_db_deg[k]);
  }
  for (size_t i = 0; i < kSetWords; ++i) put64(buf + kBitsOffset + 8 * i, t.set.words[i]);
  put64(buf + kSumOffset, fnv1a(buf, kSumOffset));
}

static bool all_zero(const uint8_t* p, size_t n) {
  uint8_t any = 0;
  for (size_t i = 0; i < n; ++i) any |= p[i];
  return any == 0;
}

int32_t deserialize(const uint8_t* buf, int64_t bytes, rvk_ball_table* out) {
  ScopedDefaultFloatEnv fenv;  // grid_valid's arithmetic
  // Identity first (a foreign file is "incompatible", not "corrupt"), then integrity.
  if (bytes < 24) {
    if (bytes >= 8 && std::memcmp(buf, kMagic, 8) != 0)
      return fail(RVK_ERR_INCOMPATIBLE_DATA, "buf: no \"RVKBALL\" magic (not a ball table)");
    return fail(RVK_ERR_CORRUPT_DATA, "buf: %lld bytes, truncated (a table has %lld)",
                static_cast<long long>(bytes), static_cast<long long>(kTableBytes));
  }
  if (std::memcmp(buf, kMagic, 8) != 0)
    return fail(RVK_ERR_INCOMPATIBLE_DATA, "buf: no \"RVKBALL\" magic (not a ball table)");
  if (get32(buf + 8) != kFormatVersion)
    return fail(RVK_ERR_INCOMPATIBLE_DATA, "buf: format version %u, this library reads %u",
                get32(buf + 8), kFormatVersion);
  if (bytes != kTableBytes)
    return fail(RVK_ERR_CORRUPT_DATA, "buf: %lld bytes, a table has exactly %lld",
                static_cast<long long>(bytes), static_cast<long long>(kTableBytes));
  if (get64(buf + kSumOffset) != fnv1a(buf, kSumOffset))
    return fail(RVK_ERR_CORRUPT_DATA, "buf: checksum mismatch");
  if (get32(buf + 12) != kHeaderBytes)
    return fail(RVK_ERR_CORRUPT_DATA, "buf: header size %u, allowed %u", get32(buf + 12),
                kHeaderBytes);
  if (get32(buf + 16) != kSampleCount || get32(buf + 20) != kBitOrder ||
      get64(buf + 24) != sample_hash())
    return fail(
        RVK_ERR_INCOMPATIBLE_DATA,
        "buf: sample points (count %u, bit order %u, hash 0x%016llx) differ from this library's "
        "(count %u, bit order %u, hash 0x%016llx)",
        get32(buf + 16), get32(buf + 20), static_cast<unsigned long long>(get64(buf + 24)),
        static_cast<unsigned>(kSampleCount), static_cast<unsigned>(kBitOrder),
        static_cast<unsigned long long>(sample_hash()));
  uint32_t count = 0;
  for (size_t i = 0; i < kSetWords; ++i)
    count += static_cast<uint32_t>(__builtin_popcountll(get64(buf + kBitsOffset + 8 * i)));
  if (get32(buf + 32) != count)
    return fail(RVK_ERR_CORRUPT_DATA, "buf: pattern count %u, the bit set holds %u",
                get32(buf + 32), count);
  rvk_ball_table_info in;
  std::memset(&in, 0, sizeof in);
  in.struct_size = sizeof in;
  in.sample_hash = sample_hash();
  in.surface = static_cast<int32_t>(get32(buf + 36));
  in.texture_width = static_cast<int32_t>(get32(buf + 40));
  in.texture_height = static_cast<int32_t>(get32(buf + 44));
  in.texture_hash = get64(buf + 48);
  rvk_ball_grid& g = in.grid;
  g.struct_size = sizeof g;
  g.blur_count = static_cast<int32_t>(get32(buf + 56));
  double* axes[9] = {&g.a_min_deg,  &g.a_max_deg, &g.a_step_deg, &g.b_min_deg, &g.b_max_deg,
                     &g.b_step_deg, &g.c_min_deg, &g.c_max_deg,  &g.c_step_deg};
  for (int k = 0; k < 9; ++k) *axes[k] = getf64(buf + 64 + 8 * k);
  for (int k = 0; k < RVK_BALL_MAX_BLUR; ++k) {
    g.blur_da_deg[k] = getf64(buf + 136 + 8 * k);
    g.blur_db_deg[k] = getf64(buf + 392 + 8 * k);
  }
  // The checksum is an integrity check only: also refuse every header this library's writer
  // cannot produce. What each surface kind carries (rvk.h, "Load checks"):
  //   NONE        no pattern, no texture fields, no grid (all zero bytes)
  //   PROCEDURAL  >= 1 pattern, no texture fields, a grid generation accepts
  //   TEXTURE     >= 1 pattern, texture 1 ... 2^24 per side, a grid generation accepts
  //   EDITED      >= 1 pattern, and either nothing else (inserted into an empty table) or what
  //               a generated table carries (inserted after generation or load)
  // Grid: blur entries beyond blur_count are zero bytes (the writer zeroes them).
  if (in.surface < RVK_BALL_SURFACE_NONE || in.surface > RVK_BALL_SURFACE_EDITED ||
      get32(buf + 60) != 0)
    return fail(
        RVK_ERR_CORRUPT_DATA,
        "buf: surface %d (reserved %u), allowed RVK_BALL_SURFACE_NONE ... _EDITED (reserved 0)",
        in.surface, get32(buf + 60));
  const bool no_texture = all_zero(buf + 40, 16);  // width, height, hash
  const bool no_grid = all_zero(buf + 56, kHeaderBytes - 56);
  const bool texture_ok = in.texture_width >= 1 && in.texture_width <= (1 << 24) &&
                          in.texture_height >= 1 && in.texture_height <= (1 << 24);
  bool grid_ok = !no_grid && grid_valid(g);
  if (grid_ok)
    grid_ok = all_zero(buf + 136 + 8 * g.blur_count, 8 * (RVK_BALL_MAX_BLUR - g.blur_count)) &&
              all_zero(buf + 392 + 8 * g.blur_count, 8 * (RVK_BALL_MAX_BLUR - g.blur_count));
  bool consistent = false;
  switch (in.surface) {
    case RVK_BALL_SURFACE_NONE: consistent = count == 0 && no_texture && no_grid; break;
    case RVK_BALL_SURFACE_PROCEDURAL: consistent = count > 0 && no_texture && grid_ok; break;
    case RVK_BALL_SURFACE_TEXTURE: consistent = count > 0 && texture_ok && grid_ok; break;
    default:  // EDITED
      consistent =
          count > 0 && ((no_texture && no_grid) || ((no_texture || texture_ok) && grid_ok));
  }
  if (!consistent)
    return fail(RVK_ERR_CORRUPT_DATA,
                "buf: surface %d with %u patterns does not match its texture and grid fields",
                in.surface, count);
  for (size_t i = 0; i < kSetWords; ++i) out->set.words[i] = get64(buf + kBitsOffset + 8 * i);
  out->info = in;
  return RVK_OK;
}

}  // namespace ball
}  // namespace rvk
