// The YUV 4:2:2 split family (SPEC §1): the row-kernel signature every ISA implements and the
// exact scalar formulas the portable path is written in.
#ifndef RVK_KERNELS_COMMON_SPLIT_H
#define RVK_KERNELS_COMMON_SPLIT_H

#include <cmath>
#include <cstdint>
#include <cstring>

#include "kernels/dispatch/dispatch.h"

namespace rvk {

// Parameters as the row kernels see them (already validated by the ABI layer).
struct SplitRowParams {
  int32_t format;                    // RVK_FORMAT_YUYV or RVK_FORMAT_UYVY
  int32_t max_non_color_saturation;  // 0 ... 256
  int32_t black_white_delimiter;     // 0 ... 256
  int32_t field_hue_min;             // 0 ... 255
  int32_t field_hue_max;             // 0 ... 255
};

// One row: `width` pixels (even, >= 2) of packed 4:2:2 at src; each output pointer may be null.
// Reads exactly 2*width bytes and writes exactly width bytes per non-null output.
using SplitRowFn = void (*)(const uint8_t* src, int32_t width, const SplitRowParams& p,
                            uint8_t* gray, uint8_t* cls, uint8_t* sat, uint8_t* hue);

RVK_DECLARE_ALL_ISAS(void split_row(const uint8_t* src, int32_t width, const SplitRowParams& p,
                                    uint8_t* gray, uint8_t* cls, uint8_t* sat, uint8_t* hue))

namespace split_math {

// Q = floor(sqrt(524288 * r)), r = u^2 + v^2, exactly (Q <= 131072). Saturation only needs Q:
// the largest s with (2s-1)*Y <= Q is floor((Q + Y) / (2Y)), which is SPEC §1's exact rule
// ((2s-1)Y)^2 <= 524288 r, because (2s-1)Y is an integer and Q the integer square root.
inline uint32_t saturation_root(int u, int v) {
  const uint64_t a = 524288ull * static_cast<uint64_t>(u * u + v * v);
  uint64_t q = static_cast<uint64_t>(std::sqrt(static_cast<double>(a)));
  while (q * q > a) --q;
  while ((q + 1) * (q + 1) <= a) ++q;
  return static_cast<uint32_t>(q);
}

inline uint8_t saturation(int y, uint32_t q) {
  if (y == 0) return 0;
  const uint32_t s = (q + static_cast<uint32_t>(y)) / (2u * static_cast<uint32_t>(y));
  return static_cast<uint8_t>(s > 255u ? 255u : s);
}

// round(atan2(v, u) * 128 / pi) mod 256; 0 for u = v = 0. No result lies within 2e-4 of a
// half-integer, so double precision rounds every one of the 65536 (u, v) pairs exactly.
inline uint8_t hue(int u, int v) {
  if (u == 0 && v == 0) return 0;
  const double t = std::atan2(static_cast<double>(v), static_cast<double>(u)) * (128.0 / M_PI);
  const long k = std::lround(t);  // never a tie
  return static_cast<uint8_t>(k & 255);
}

inline bool hue_in_field(int h, const SplitRowParams& p) {
  return p.field_hue_min <= p.field_hue_max ? (h >= p.field_hue_min && h <= p.field_hue_max)
                                            : (h >= p.field_hue_min || h <= p.field_hue_max);
}

inline uint8_t classify(int y, int s, bool field_hue, const SplitRowParams& p) {
  if (s < p.max_non_color_saturation)
    return static_cast<uint8_t>(y >= p.black_white_delimiter ? RVK_CLASS_WHITE : RVK_CLASS_BLACK);
  return static_cast<uint8_t>(field_hue ? RVK_CLASS_FIELD : RVK_CLASS_NONE);
}

// ---- Shared by the SIMD paths ----

// Integer direction vectors (C, S) of the 256 hue boundaries: boundary i lies between hue i - 1
// and hue i, at angle (i - 1/2) * 360/256 degrees from +U towards +V. For every (u, v) != (0, 0)
// with u, v in [-128, 127], the integer cross product C * v - S * u is never 0 and has the sign
// of cos(b) * v - sin(b) * u for the true boundary angle b, so "which side of boundary i" is an
// exact integer test: kernels/common/split_table.cc finds every hue of kPairTable with them.
// Found offline: around each boundary direction and its opposite, the nearest lattice
// directions of +-(u, v) on either side, and their sum (reduced), which lies strictly between
// them; components are at most 218 in magnitude. Checked through the table for every (u, v)
// (SplitPairTable.EveryEntryIsHueAndRootOfItsPair).
// clang-format off
constexpr int16_t kHueBoundary[256][2] = {
    {163, -2}, {163, 2}, {136, 5}, {179, 11}, {151, 13}, {136, 15}, {184, 25}, {143, 23}, {145, 27},
    {137, 29}, {139, 33}, {129, 34}, {169, 49}, {161, 51}, {218, 75}, {191, 71}, {133, 53},
    {135, 58}, {131, 60}, {209, 102}, {133, 69}, {129, 71}, {139, 81}, {185, 114}, {186, 121},
    {137, 94}, {184, 133}, {163, 124}, {131, 105}, {145, 122}, {216, 191}, {141, 131}, {165, 161},
    {161, 165}, {131, 141}, {191, 216}, {122, 145}, {105, 131}, {124, 163}, {133, 184}, {94, 137},
    {121, 186}, {114, 185}, {81, 139}, {71, 129}, {69, 133}, {102, 209}, {60, 131}, {58, 135},
    {53, 133}, {71, 191}, {75, 218}, {51, 161}, {49, 169}, {34, 129}, {33, 139}, {29, 137},
    {27, 145}, {23, 143}, {25, 184}, {15, 136}, {13, 151}, {11, 179}, {5, 136}, {2, 163}, {-2, 163},
    {-5, 136}, {-11, 179}, {-13, 151}, {-15, 136}, {-25, 184}, {-23, 143}, {-27, 145}, {-29, 137},
    {-33, 139}, {-34, 129}, {-49, 169}, {-51, 161}, {-75, 218}, {-71, 191}, {-53, 133}, {-58, 135},
    {-60, 131}, {-102, 209}, {-69, 133}, {-71, 129}, {-81, 139}, {-114, 185}, {-121, 186},
    {-94, 137}, {-133, 184}, {-124, 163}, {-105, 131}, {-122, 145}, {-191, 216}, {-131, 141},
    {-161, 165}, {-165, 161}, {-141, 131}, {-216, 191}, {-145, 122}, {-131, 105}, {-163, 124},
    {-184, 133}, {-137, 94}, {-186, 121}, {-185, 114}, {-139, 81}, {-129, 71}, {-133, 69},
    {-209, 102}, {-131, 60}, {-135, 58}, {-133, 53}, {-191, 71}, {-218, 75}, {-161, 51}, {-169, 49},
    {-129, 34}, {-139, 33}, {-137, 29}, {-145, 27}, {-143, 23}, {-184, 25}, {-136, 15}, {-151, 13},
    {-179, 11}, {-136, 5}, {-163, 2}, {-163, -2}, {-136, -5}, {-179, -11}, {-151, -13}, {-136, -15},
    {-184, -25}, {-143, -23}, {-145, -27}, {-137, -29}, {-139, -33}, {-129, -34}, {-169, -49},
    {-161, -51}, {-218, -75}, {-191, -71}, {-133, -53}, {-135, -58}, {-131, -60}, {-209, -102},
    {-133, -69}, {-129, -71}, {-139, -81}, {-185, -114}, {-186, -121}, {-137, -94}, {-184, -133},
    {-163, -124}, {-131, -105}, {-145, -122}, {-216, -191}, {-141, -131}, {-165, -161},
    {-161, -165}, {-131, -141}, {-191, -216}, {-122, -145}, {-105, -131}, {-124, -163},
    {-133, -184}, {-94, -137}, {-121, -186}, {-114, -185}, {-81, -139}, {-71, -129}, {-69, -133},
    {-102, -209}, {-60, -131}, {-58, -135}, {-53, -133}, {-71, -191}, {-75, -218}, {-51, -161},
    {-49, -169}, {-34, -129}, {-33, -139}, {-29, -137}, {-27, -145}, {-23, -143}, {-25, -184},
    {-15, -136}, {-13, -151}, {-11, -179}, {-5, -136}, {-2, -163}, {2, -163}, {5, -136}, {11, -179},
    {13, -151}, {15, -136}, {25, -184}, {23, -143}, {27, -145}, {29, -137}, {33, -139}, {34, -129},
    {49, -169}, {51, -161}, {75, -218}, {71, -191}, {53, -133}, {58, -135}, {60, -131}, {102, -209},
    {69, -133}, {71, -129}, {81, -139}, {114, -185}, {121, -186}, {94, -137}, {133, -184},
    {124, -163}, {105, -131}, {122, -145}, {191, -216}, {131, -141}, {161, -165}, {165, -161},
    {141, -131}, {216, -191}, {145, -122}, {131, -105}, {163, -124}, {184, -133}, {137, -94},
    {186, -121}, {185, -114}, {139, -81}, {129, -71}, {133, -69}, {209, -102}, {131, -60},
    {135, -58}, {133, -53}, {191, -71}, {218, -75}, {161, -51}, {169, -49}, {129, -34}, {139, -33},
    {137, -29}, {145, -27}, {143, -23}, {184, -25}, {136, -15}, {151, -13}, {179, -11}, {136, -5},
};
// clang-format on

// The per-pair table of the SIMD paths, indexed by the raw bytes U | V << 8: entry =
// hue << 24 | min(Q, 131071) << 7, with the exact hue (as split_math::hue) and Q (as
// saturation_root) of (u, v) = (U - 128, V - 128). 256 KiB of read-only data, generated at
// compile time in kernels/common/split_table.cc (baseline-compiled, shared by every ISA).
// The mask 0x00FFFFFF leaves 128 Q, a float-exact integer (Q has at most 17 significant bits).
// Clamping Q at 131071 changes only (U, V) = (0, 0), Q = 131072, and changes no output: every
// saturation with Q >= 131071 is 255 ((131071 + Y) / 2Y > 257), and the class tests compare Q
// with (2T - 1) Y <= 509 * 255 < 131071.
struct PairTable {
  uint32_t e[65536];
};
extern const PairTable kPairTable;

// Class without the saturation plane (SSSE3, AVX2, AVX-512): for 1 <= T <= 255 and D = 2T - 1, the
// float c in [1 / (128 D), (1 + 2^-23) / (128 D)], so that trunc(fl(128 Q * c)) is
// floor(Q / D) below 256 (the proof is in kernels/ssse3/split.cc); 0 for T = 256 (nothing is
// coloured) and T = 0 (unused: everything is coloured). The float nearest 1 / (128 D), one
// step up if it is below: c * 128 D is exact in double (24 + 9 bits), so the test is exact.
// (The step is integer code, not a call of libm's nextafterf: legacy-SSE library code called
// from the AVX2 row loop once per row cost more than the row itself.)
// In an unnamed namespace: each ISA's translation unit keeps its own copy, compiled with its
// own flags (an inline function with external linkage could be merged by the linker with
// another ISA's copy).
namespace {
inline float colour_m_factor(int t) {
  if (t <= 0 || t >= 256) return 0.0f;
  const double d128 = 128.0 * (2 * t - 1);
  float c = static_cast<float>(1.0 / d128);
  if (static_cast<double>(c) * d128 < 1.0) {  // one step up: c is positive and normal
    uint32_t bits;
    std::memcpy(&bits, &c, sizeof bits);
    ++bits;
    std::memcpy(&c, &bits, sizeof c);
  }
  return c;
}
}  // namespace

}  // namespace split_math
}  // namespace rvk

#endif  // RVK_KERNELS_COMMON_SPLIT_H
