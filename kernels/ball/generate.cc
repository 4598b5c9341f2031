// Threaded ball-table generation: work items are (a, b) grid pairs handed out by an atomic
// counter; each worker fills its own pattern set, and the sets are united at the end (a union
// does not depend on the order, so the result does not depend on the thread count).
#include "kernels/ball/generate.h"

#include <atomic>
#include <cstring>
#include <map>
#include <cmath>
#include <memory>
#include <new>
#include <thread>
#include <vector>

namespace rvk {

namespace ball {

const IsaTable<BallRowFn>& ball_row_table() {
  static const IsaTable<BallRowFn> table = {portable::ball_pattern_row, nullptr,
                                            RVK_IF_AVX2(avx2::ball_pattern_row), nullptr, RVK_IF_AVX512(avx512::ball_pattern_row)};
  return table;
}

std::vector<double> grid_axis(double min_deg, double max_deg, double step_deg) {
  const int64_t n = static_cast<int64_t>(std::floor((max_deg - min_deg) / step_deg + 1e-9)) + 1;
  std::vector<double> v(static_cast<size_t>(n));
  for (int64_t i = 0; i < n; ++i) v[static_cast<size_t>(i)] = min_deg + static_cast<double>(i) * step_deg;
  return v;
}

bool grid_valid(const rvk_ball_grid& g) {
  if (g.blur_count < 0 || g.blur_count > RVK_BALL_MAX_BLUR) return false;
  const double* axes[3] = {&g.a_min_deg, &g.b_min_deg, &g.c_min_deg};
  double total = 1.0 + g.blur_count;
  for (int k = 0; k < 3; ++k) {
    const double mn = axes[k][0], mx = axes[k][1], step = axes[k][2];
    if (!std::isfinite(mn) || !std::isfinite(mx) || !std::isfinite(step)) return false;
    if (std::fabs(mn) > 3600 || std::fabs(mx) > 3600 || !(step > 0) || step > 7200 || mn > mx)
      return false;
    const double n = std::floor((mx - mn) / step + 1e-9) + 1;
    if (n > 100000) return false;
    total *= n;
  }
  if (total > 1099511627776.0) return false;  // 2^40 rotations
  for (int k = 0; k < g.blur_count; ++k) {
    if (!std::isfinite(g.blur_da_deg[k]) || !std::isfinite(g.blur_db_deg[k]) ||
        std::fabs(g.blur_da_deg[k]) > 3600 || std::fabs(g.blur_db_deg[k]) > 3600)
      return false;
  }
  return true;
}

void rx_ry(double a_deg, double b_deg, double out[9]) {
  const double a = radians(a_deg), b = radians(b_deg);
  const double Rx[9] = {1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a)};
  const double Ry[9] = {std::cos(b), 0, std::sin(b), 0, 1, 0, -std::sin(b), 0, std::cos(b)};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out[3 * i + j] = Rx[3 * i] * Ry[j] + Rx[3 * i + 1] * Ry[3 + j] + Rx[3 * i + 2] * Ry[6 + j];
}

namespace {

struct Run {
  const GenerateJob* job;
  RowContext ctx;
  BallRowFn row;
  size_t ncp;                   // padded c count
  std::atomic<bool> cancel{false};
  double reported = -1;         // last fraction passed to the callback (calling thread only)
};

// Runs fn(item, set, scratch) for item in [0, items) on `threads` threads (the calling thread
// included, with its own set `sets[0]`), handing items out by an atomic counter. The calling
// thread reports progress f0 ... f1 about every 1%. Returns false if cancelled.
template <class Fn>
bool parallel_for(Run* run, int64_t items, const std::vector<PatternSet*>& sets, double f0,
                  double f1, Fn fn) {
  std::atomic<int64_t> next{0}, done{0};
  auto worker = [&](PatternSet* set, bool report) {
    ScopedDefaultFloatEnv fenv;  // libm and the row kernels assume round-to-nearest
    std::vector<uint32_t> scratch(2 * run->ncp);
    const GenerateJob& job = *run->job;
    for (;;) {
      if (run->cancel.load(std::memory_order_relaxed)) return;
      const int64_t item = next.fetch_add(1, std::memory_order_relaxed);
      if (item >= items) return;
      fn(item, set, scratch.data());
      const int64_t now = done.fetch_add(1, std::memory_order_relaxed) + 1;
      if (report && job.progress) {
        const double f = f0 + (f1 - f0) * static_cast<double>(now) / static_cast<double>(items);
        if (f - run->reported >= 0.01) {
          run->reported = f;
          if (job.progress(job.user, f) != 0) run->cancel.store(true);
        }
      }
    }
  };
  std::vector<std::thread> pool;
  try {
    for (size_t t = 1; t < sets.size(); ++t) pool.emplace_back(worker, sets[t], false);
  } catch (...) {
    // Could not start every thread: the ones started and this thread do the work.
  }
  worker(sets[0], true);
  for (auto& th : pool) th.join();
  return !run->cancel.load();
}

// Grid values as exact bit patterns (rows are reused only for bit-identical angles).
uint64_t bits_of(double d) {
  uint64_t u;
  std::memcpy(&u, &d, sizeof u);
  return u;
}

}  // namespace

double blur_cache_bytes(size_t na, size_t nb, size_t nblur, size_t ncp) {
  // Per (grid item, offset) slot, at most one distinct row each: its index in ref (4 bytes),
  // its (a', b') in uniq (16 bytes, 32 while the vector grows), its node in the std::map index
  // (a 56-byte red-black node, 64 with malloc's header), and the row itself (ncp patterns).
  const double slots = static_cast<double>(na) * static_cast<double>(nb) * (1.0 + nblur);
  return slots * (4.0 + 32.0 + 64.0 + 4.0 * static_cast<double>(ncp));
}

namespace {

// Exact pattern of one rotation RxRy·Rz(c) on a texture, with the row kernels' arithmetic
// (the reference's): M by full 3x3 sums with Rz = [[cc, -sc, 0], [sc, cc, 0], [0, 0, 1]].
uint32_t exact_texture_pattern(const TextureSurface& t, const double R[9], double cc, double sc) {
  const double B[9] = {cc, -sc, 0, sc, cc, 0, 0, 0, 1};
  double M[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      M[3 * i + j] = R[3 * i] * B[j] + R[3 * i + 1] * B[3 + j] + R[3 * i + 2] * B[6 + j];
  uint32_t bits = 0;
  for (const Sample& s : kSamples) {
    const double x = M[0] * s.x + M[1] * s.y + M[2] * s.z;
    const double y = M[3] * s.x + M[4] * s.y + M[5] * s.z;
    const double z = M[6] * s.x + M[7] * s.y + M[8] * s.z;
    bits = (bits << 1) | (texture_white_exact(t, x, y, z) ? 1u : 0u);
  }
  return bits;
}

double wrap360(double d) { return d - 360.0 * std::round(d / 360.0); }

// Euler twins: Rx(a + 180°)·Ry(180° - b)·Rz(c + 180°) = Rx(a)·Ry(b)·Rz(c). When every axis is
// a full circle whose values map onto each other this way (checked on the values, to 1e-12°),
// each grid rotation with |b| > 90° is the twin of exactly one with |b| < 90°: only |b| <= 90°
// is generated, and the twin of a rotation is generated separately (exactly) only when one of
// its samples was near a cell edge or a pole; otherwise both have the same exact pattern (their
// matrices differ by ~1e-16 per element, far inside the margins). Halves the 1° grid.
struct Twins {
  std::vector<size_t> a, b, c;  // index of the twin angle on each axis
  std::vector<size_t> b_run;    // the b indices generated (|b| <= 90)
};

bool shift_map(const std::vector<double>& v, bool mirror, std::vector<size_t>* map) {
  const size_t n = v.size();
  if (n < 2 || n % 2 != 0) return false;
  map->resize(n);
  for (size_t i = 0; i < n; ++i) {
    const size_t j = mirror ? (n + n / 2 - i) % n : (i + n / 2) % n;
    const double want = mirror ? 180.0 - v[i] : v[i] + 180.0;
    if (std::fabs(wrap360(v[j] - want)) > 1e-12) return false;
    (*map)[i] = j;
  }
  return true;
}

bool make_twins(const GenerateJob& job, Twins* tw) {
  if (!job.texture || job.exact_only || !job.use_twins || !job.blur_da.empty()) return false;
  if (!shift_map(job.a, false, &tw->a) || !shift_map(job.c, false, &tw->c) ||
      !shift_map(job.b, true, &tw->b))
    return false;
  size_t inner = 0, outer = 0;
  for (size_t i = 0; i < job.b.size(); ++i) {
    const double b = job.b[i];
    if (b >= -90.0 && b <= 90.0) {
      tw->b_run.push_back(i);
      if (b > -90.0 && b < 90.0) {
        ++inner;
        const double bt = job.b[tw->b[i]];
        if (bt >= -90.0 && bt <= 90.0) return false;  // must map outside
      }
    } else {
      ++outer;
    }
  }
  return inner == outer;  // with the above: a bijection between |b| < 90 and |b| > 90
}

}  // namespace

int32_t generate(const GenerateJob& job, PatternSet* out) {
  ScopedDefaultFloatEnv fenv;  // the sin/cos tables below, like the workers
  Run run;
  run.job = &job;
  run.row = job.row ? job.row : ball_row_table().select();
  const size_t na = job.a.size(), nb = job.b.size(), nc = job.c.size(), nblur = job.blur_da.size();
  run.ncp = (nc + kLanes - 1) / kLanes * kLanes;
  const size_t ncp = run.ncp;
  std::vector<double> cosc, sinc;
  std::unique_ptr<PatternSet[]> extra;
  std::vector<PatternSet*> sets;
  const int32_t threads = job.threads < 1 ? 1 : job.threads;
  // Blur: the rows of distinct (a', b') angle pairs are computed once and kept when they fit
  // (B-Human's 2016 grid: 8 thousand rows instead of 97 thousand).
  // Every structure of the cache counts against the budget (blur_cache_bytes), not only the rows.
  const bool cache = job.reuse_rows && nblur > 0 &&
                     blur_cache_bytes(na, nb, nblur, ncp) <= job.row_cache_budget;
  std::vector<std::pair<double, double>> uniq;   // distinct (a', b') of the cache
  std::vector<uint32_t> ref;                      // per grid item: 1 + nblur row indices
  std::vector<uint32_t> rows;                     // uniq.size() x ncp patterns
  try {
    cosc.resize(ncp);
    sinc.resize(ncp);
    if (threads > 1) extra.reset(new PatternSet[static_cast<size_t>(threads - 1)]);
    sets.push_back(out);
    for (int32_t t = 1; t < threads; ++t) sets.push_back(&extra[static_cast<size_t>(t - 1)]);
    if (cache) {
      std::map<std::pair<uint64_t, uint64_t>, uint32_t> index;
      ref.resize(na * nb * (1 + nblur));
      for (size_t ia = 0; ia < na; ++ia)
        for (size_t ib = 0; ib < nb; ++ib)
          for (size_t k = 0; k <= nblur; ++k) {
            const double a = k == 0 ? job.a[ia] : job.a[ia] + job.blur_da[k - 1];
            const double b = k == 0 ? job.b[ib] : job.b[ib] + job.blur_db[k - 1];
            auto ins = index.emplace(std::make_pair(bits_of(a), bits_of(b)),
                                     static_cast<uint32_t>(uniq.size()));
            if (ins.second) uniq.emplace_back(a, b);
            ref[(ia * nb + ib) * (1 + nblur) + k] = ins.first->second;
          }
      rows.resize(uniq.size() * ncp);
    }
  } catch (const std::bad_alloc&) {
    return RVK_ERR_OUT_OF_MEMORY;
  }
  for (size_t k = 0; k < ncp; ++k) {
    const double c = radians(job.c[k < nc ? k : nc - 1]);
    cosc[k] = std::cos(c);
    sinc[k] = std::sin(c);
  }
  RowContext& ctx = run.ctx;
  ctx.cos_c = cosc.data();
  ctx.sin_c = sinc.data();
  ctx.nc_padded = static_cast<int32_t>(ncp);
  ctx.texture = job.texture;
  ctx.procedural = &procedural_surface();
  ctx.exact_only = job.exact_only;
  ctx.col_scale = ctx.row_scale = 0;
  ctx.col_margin = ctx.row_margin = 0.5;
  if (job.texture) {
    const double W = job.texture->width, H = job.texture->height;
    ctx.col_scale = W / (2 * M_PI);
    ctx.row_scale = H / M_PI;
    // Error of the approximate cell coordinate: the atan2 bound (plus the reference's few ulps)
    // times the scale; the margin adds a factor of 100 and an absolute floor.
    ctx.col_margin = 1e-6 + 100.0 * (kAtanApproxError + 1e-14) * ctx.col_scale;
    ctx.row_margin = 1e-6 + 100.0 * (kAtanApproxError + 1e-14) * ctx.row_scale;
  }
  ctx.near_edge = nullptr;
  Twins tw;
  bool twins = false;
  try {
    twins = make_twins(job, &tw);
  } catch (const std::bad_alloc&) {
    return RVK_ERR_OUT_OF_MEMORY;
  }
  for (PatternSet* set : sets) set->clear();
  if (job.progress && job.progress(job.user, 0.0) != 0) return RVK_ERR_CANCELLED;
  run.reported = 0;
  const int64_t items = static_cast<int64_t>(na * nb);
  bool ok;
  if (cache) {
    // Phase 1: every distinct row; phase 2: the blur combinations from the stored rows.
    ok = parallel_for(&run, static_cast<int64_t>(uniq.size()), sets, 0.0, 0.9,
                      [&](int64_t u, PatternSet*, uint32_t*) {
                        double RxRy[9];
                        rx_ry(uniq[u].first, uniq[u].second, RxRy);
                        run.row(run.ctx, RxRy, &rows[static_cast<size_t>(u) * ncp]);
                      }) &&
         parallel_for(&run, items, sets, 0.9, 1.0, [&](int64_t item, PatternSet* set, uint32_t*) {
           const uint32_t* r = &ref[static_cast<size_t>(item) * (1 + nblur)];
           const uint32_t* P = &rows[static_cast<size_t>(r[0]) * ncp];
           for (size_t d = 1; d <= nblur; ++d) {
             const uint32_t* N = &rows[static_cast<size_t>(r[d]) * ncp];
             for (size_t k = 0; k < nc; ++k) {
               set->insert(P[k] & N[k]);
               set->insert(P[k] | N[k]);
             }
           }
         });
  } else if (twins) {
    const size_t nr = tw.b_run.size();
    ok = parallel_for(&run, static_cast<int64_t>(na * nr), sets, 0.0, 1.0,
                      [&](int64_t item, PatternSet* set, uint32_t* scratch) {
      const size_t ia = static_cast<size_t>(item) / nr, ib = tw.b_run[static_cast<size_t>(item) % nr];
      uint32_t* P = scratch;
      uint8_t* near = reinterpret_cast<uint8_t*>(scratch + ncp);
      RowContext local = run.ctx;
      local.near_edge = near;
      double RxRy[9];
      rx_ry(job.a[ia], job.b[ib], RxRy);
      run.row(local, RxRy, P);
      double Rt[9];
      bool have_rt = false;
      for (size_t k = 0; k < nc; ++k) {
        set->insert(P[k]);
        if (!near[k]) continue;
        if (!have_rt) {
          rx_ry(job.a[tw.a[ia]], job.b[tw.b[ib]], Rt);
          have_rt = true;
        }
        const size_t kt = tw.c[k];
        set->insert(exact_texture_pattern(*job.texture, Rt, cosc[kt], sinc[kt]));
      }
    });
  } else {
    ok = parallel_for(&run, items, sets, 0.0, 1.0, [&](int64_t item, PatternSet* set, uint32_t* scratch) {
      const size_t ia = static_cast<size_t>(item) / nb, ib = static_cast<size_t>(item) % nb;
      uint32_t* P = scratch;
      uint32_t* N = scratch + ncp;
      double RxRy[9];
      rx_ry(job.a[ia], job.b[ib], RxRy);
      run.row(run.ctx, RxRy, P);
      if (nblur == 0) {
        for (size_t k = 0; k < nc; ++k) set->insert(P[k]);
        return;
      }
      for (size_t d = 0; d < nblur; ++d) {
        rx_ry(job.a[ia] + job.blur_da[d], job.b[ib] + job.blur_db[d], RxRy);
        run.row(run.ctx, RxRy, N);
        for (size_t k = 0; k < nc; ++k) {
          set->insert(P[k] & N[k]);
          set->insert(P[k] | N[k]);
        }
      }
    });
  }
  if (!ok) return RVK_ERR_CANCELLED;
  for (size_t t = 1; t < sets.size(); ++t) out->unite(*sets[t]);
  if (job.progress && job.progress(job.user, 1.0) != 0) return RVK_ERR_CANCELLED;
  return RVK_OK;
}

}  // namespace ball

}  // namespace rvk
