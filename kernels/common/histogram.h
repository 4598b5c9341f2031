// The histogram family (SPEC §4): the row-kernel signature every ISA implements.
//
// A row kernel adds the `width` bytes of one row to a set of sub-histograms ("banks"): bytes
// that are close together go to different banks, so a run of equal pixels does not make every
// increment wait for the previous store to the same counter. Which byte goes to which bank is
// up to each path; only the sum over the banks is defined, and it is exact (counts are counts:
// every path gives the same histogram by construction, unsigned wrap-around included).
#ifndef RVK_KERNELS_COMMON_HISTOGRAM_H
#define RVK_KERNELS_COMMON_HISTOGRAM_H

#include <cstdint>
#include <cstring>

#include "kernels/dispatch/dispatch.h"

namespace rvk {

// 8 banks of uint32: measured on the development machine (AMD EPYC with AVX-512, Zen 4 class)
// against 1, 2, 4 and 16 banks, uint16 banks, byte loads and SIMD-staged indices; 8 banks fed
// from 64-bit words were best or near-best on real, random and flat content (flat: 1.5x over
// one bank). Every variant ends near one increment per ~0.25 ns: the loads and stores of the
// increments are the limit, not the byte extraction.
// uint32 needs no flushing: the ABI limits a region to UINT32_MAX pixels.
constexpr int kHistogramBanks = 8;
// Banks lie 272 counters (1088 bytes, 17 cache lines) apart, not 256: with 1024-byte banks,
// bin v of bank j and of bank j + 4 are 4096 bytes apart, and the CPU's 4K-aliasing check
// makes a load wait for an unrelated store ("nearly flat" content: 0.93 -> 0.79, two-level
// random: 0.69 -> 0.54, real frames 0.52 -> 0.49 TSC ticks per pixel).
constexpr int kHistogramBankStride = 272;

struct HistogramBanks {
  alignas(64) uint32_t bin[kHistogramBanks][kHistogramBankStride];  // [k][v], v < 256 used
};

// Byte j of w into bank j, written out so that every shift is a constant at any -O level; the
// step every row kernel is built of. `static`: each ISA's file keeps its own copy, compiled
// with its own flags (one shared out-of-line copy could carry AVX2 code into the baseline).
static inline void count_word(uint64_t w, uint32_t (*b)[kHistogramBankStride]) {
  ++b[0][w & 255];
  ++b[1][(w >> 8) & 255];
  ++b[2][(w >> 16) & 255];
  ++b[3][(w >> 24) & 255];
  ++b[4][(w >> 32) & 255];
  ++b[5][(w >> 40) & 255];
  ++b[6][(w >> 48) & 255];
  ++b[7][w >> 56];
}

// The row loop of the SIMD paths: whole 32-byte blocks through count_block(p, bins), then the
// last width % 32 bytes staged in a zeroed block, whose padding zeros are counted too and
// taken back from bin 0. `static` for the reason count_word is.
constexpr int kHistogramBlock = 32;
template <class CountBlock>
static inline void count_row_in_blocks(const uint8_t* src, int32_t width,
                                       uint32_t (*b)[kHistogramBankStride],
                                       CountBlock count_block) {
  int32_t x = 0;
  for (; x + kHistogramBlock <= width; x += kHistogramBlock) count_block(src + x, b);
  const int32_t rest = width - x;
  if (rest > 0) {
    alignas(32) uint8_t tail[kHistogramBlock] = {};
    std::memcpy(tail, src + x, static_cast<size_t>(rest));
    count_block(tail, b);
    b[0][0] -= static_cast<uint32_t>(kHistogramBlock - rest);  // the padding zeros
  }
}

// Adds the `width` (>= 1) bytes at src to `banks`. Reads exactly those bytes.
using HistogramRowFn = void (*)(const uint8_t* src, int32_t width, HistogramBanks* banks);

RVK_DECLARE_ALL_ISAS(void histogram_row(const uint8_t* src, int32_t width, HistogramBanks* banks))

const IsaTable<HistogramRowFn>& histogram_table();

// Histogram of a validated region (width, height >= 0, at most UINT32_MAX pixels) with the
// path `row`: zeroes banks, runs `row` over each row, sums the banks into hist.
void histogram_region(HistogramRowFn row, const uint8_t* src, int64_t stride, int32_t width,
                      int32_t height, uint32_t hist[256]);

// The pair-table histogram (rvk_histogram_with_scratch, kernels/common/histogram_pairs.cc).
// Each row is read as 16-bit words, one per pair of adjacent pixels (p, q), and the word is
// counted in a table of 65536 uint32 counters: one increment per two pixels, where the banks
// above need one per pixel (the loads and stores of the increments are the limit there). A
// table cell stands for one pixel of each of its two byte values, whichever byte came first:
// hist[v] = (sum of row v) + (sum of column v), so the byte order of the load does not matter.
// An odd row's last pixel is counted on its own. uint32 needs no flushing (at most UINT32_MAX
// pixels, so every cell, row and column sum fits). One scalar kernel for every ISA: the 16-bit
// index loads are already the cheapest feed (measured against 64-bit words split in registers
// or from 32-byte vectors: slower), and a vector unit has nothing else to do here.
constexpr int kPairCells = 65536;
// Scratch bytes the caller provides: the table plus room to align it to 64 bytes.
constexpr int64_t kPairScratchBytes = int64_t{kPairCells} * 4 + 64;
// Below this many pixels histogram_region with the banks is used instead: the table's fixed
// cost (zeroing and summing 256 KiB, ~5 us) ate the gain on a 320x240 real frame (76 800
// pixels: 19.7 vs 19.4 us on the development machine); 640x480 gains 1.5x.
constexpr int64_t kPairMinPixels = 98304;

// Histogram of a validated region (as histogram_region) through the pair table at
// `scratch` (kPairScratchBytes bytes, any alignment, any content; overwritten).
void histogram_region_pairs(const uint8_t* src, int64_t stride, int32_t width, int32_t height,
                            void* scratch, uint32_t hist[256]);

}  // namespace rvk

#endif  // RVK_KERNELS_COMMON_HISTOGRAM_H
