// Ball-table generation over a rotation grid (SPEC §5): the row kernel interface shared by the
// ISA paths, and the threaded driver. Compiled for the baseline only.
#ifndef RVK_KERNELS_BALL_GENERATE_H
#define RVK_KERNELS_BALL_GENERATE_H

#include <cmath>
#include <cstdint>
#include <vector>

#include "kernels/ball/surface.h"
#include "kernels/ball/table.h"
#include "kernels/dispatch/dispatch.h"
#include "rvk/rvk.h"

namespace rvk {
namespace ball {

constexpr int kLanes = 4;  // c values per block of the row kernel

// What a row kernel needs: the c axis and the surface.
struct RowContext {
  const double* cos_c;  // cos(rad(c_k)), padded with copies to a multiple of kLanes
  const double* sin_c;
  int32_t nc_padded;                    // multiple of kLanes
  const TextureSurface* texture;        // or null: procedural
  const ProceduralSurface* procedural;  // used when texture is null
  double col_scale, row_scale;          // W / (2π), H / π
  double col_margin, row_margin;        // in cells: closer than this to a cell edge = exact path
  bool exact_only;                      // every sample through the exact rule (the reference)
  // Texture rows only, may be null: near_edge[k] = 1 if some sample of rotation k was within
  // the margin of a cell edge or within kPoleR2 of a pole (x² + z² < kPoleR2). Otherwise every
  // sample is so far from an edge that a rotation differing from M by 1e-13 per element (the
  // same rotation reached through other grid angles) has the same exact pattern.
  uint8_t* near_edge;
};

constexpr double kPoleR2 = 1e-8;  // (1e-4)²: lon error <= 1e-13 / 1e-4 = 1e-9 rad there

// Patterns of M = RxRy·Rz(c_k) for every (padded) k: out[k], k < nc_padded. RxRy is row-major
// and computed exactly as the reference does ((Rx·Ry) with full 3x3 sums).
using BallRowFn = void (*)(const RowContext& ctx, const double RxRy[9], uint32_t* out);
}  // namespace ball
// The ISA paths (rvk::portable::ball_pattern_row, rvk::avx2::ball_pattern_row).
RVK_DECLARE_ALL_ISAS(void ball_pattern_row(const ball::RowContext& ctx, const double RxRy[9],
                                           uint32_t* out))
namespace ball {

const IsaTable<BallRowFn>& ball_row_table();

// Error bound of atan2_approx (radians), checked by tests/ball_table_generate_test.cc; the
// margins are derived from it with a wide safety factor.
constexpr double kAtanApproxError = 1e-10;

// Per-axis grid values: n = floor((max - min) / step + 1e-9) + 1, v_i = min + i·step.
std::vector<double> grid_axis(double min_deg, double max_deg, double step_deg);
// True if g is inside the limits of rvk.h (rvk_ball_grid): blur_count 0 ... RVK_BALL_MAX_BLUR,
// every axis value finite, |angle| <= 3600, 0 < step <= 7200, min <= max, n <= 100000 per axis,
// (1 + blur_count) · na · nb · nc <= 2^40, the first blur_count offsets finite with |.| <= 3600
// (the entries beyond blur_count are not looked at). Shared by generation and the table loader;
// call it in the default floating-point environment.
bool grid_valid(const rvk_ball_grid& g);
// Radians as the reference computes them: (deg · π) / 180.
constexpr double radians(double deg) { return deg * M_PI / 180.0; }
// (Rx(a)·Ry(b)) row-major with full 3x3 sums in index order.
void rx_ry(double a_deg, double b_deg, double out[9]);

// The blur row cache: at most this many bytes of memory (kRowCacheBytes by default).
constexpr double kRowCacheBytes = 256.0 * 1024 * 1024;
// An upper bound of the bytes the blur row cache of a na x nb grid with nblur offsets and ncp
// (padded) c values allocates at its peak: every structure, not only the rows.
double blur_cache_bytes(size_t na, size_t nb, size_t nblur, size_t ncp);

struct GenerateJob {
  const TextureSurface* texture = nullptr;  // null: procedural
  std::vector<double> a, b, c;
  std::vector<double> blur_da, blur_db;
  int32_t threads = 1;  // >= 1
  rvk_progress_fn progress = nullptr;
  void* user = nullptr;
  bool exact_only = false;
  bool reuse_rows = true;  // blur: compute each distinct (a', b') row once if the cache fits
  double row_cache_budget = kRowCacheBytes;  // bytes the cache may use (blur_cache_bytes)
  bool use_twins = true;    // full-circle texture grids: skip b outside [-90, 90] (see .cc)
  BallRowFn row = nullptr;  // null: the dispatched path
};

// Fills *out (cleared first) with the job's pattern set. RVK_OK, RVK_ERR_CANCELLED or
// RVK_ERR_OUT_OF_MEMORY.
int32_t generate(const GenerateJob& job, PatternSet* out);

}  // namespace ball
}  // namespace rvk

#endif  // RVK_KERNELS_BALL_GENERATE_H
