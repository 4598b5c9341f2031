// The serialized ball table (format version 1; layout documented in rvk.h beside
// RVK_BALL_TABLE_BYTES). Compiled for the baseline only.
#ifndef RVK_KERNELS_BALL_FORMAT_H
#define RVK_KERNELS_BALL_FORMAT_H

#include <cstdint>

#include "kernels/ball/table.h"

namespace rvk {
namespace ball {

constexpr uint32_t kFormatVersion = 1;
constexpr uint32_t kHeaderBytes = 648;
constexpr uint32_t kBitOrder = 1;  // sample 0 = bit 19; bit p & 7 of byte p >> 3 is pattern p
constexpr int64_t kTableBytes = kHeaderBytes + kPatternCount / 8 + 8;
static_assert(kTableBytes == RVK_BALL_TABLE_BYTES, "format size");

// Writes the table into buf (kTableBytes bytes).
void serialize(const rvk_ball_table& t, uint8_t* buf);
// Parses buf into *out; RVK_OK, RVK_ERR_CORRUPT_DATA or RVK_ERR_INCOMPATIBLE_DATA.
int32_t deserialize(const uint8_t* buf, int64_t bytes, rvk_ball_table* out);

}  // namespace ball
}  // namespace rvk

#endif  // RVK_KERNELS_BALL_FORMAT_H
