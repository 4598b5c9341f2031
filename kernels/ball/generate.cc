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
                                            RVK_IF_AVX2(avx2::ball_pattern_row), nullptr,
                                            RVK_IF_AVX512(avx512::ball_pattern_row)};
  return table;
}

std::vector<double> grid_axis(double min_deg, double max_deg, double step_deg) {
  const int64_t n = static_cast<int64_t>(std::floor((max_deg - min_deg) / step_deg + 1e-9)) + 1;
  std::vector<double> v(static_cast<size_t>(n));
  for (int64_t i = 0; i < n; ++i)
    v[static_cast<size_t>(i)] = min_deg + static_cast<double>(i) * step_deg;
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

// One generate() call as its steps share it: the job, the row kernel and its context, and the
// cancel flag and progress state that parallel_for's workers and caller update.
struct Run {
  const GenerateJob* job;
  RowContext ctx;
  BallRowFn row;  // job.row or the dispatched path
  size_t ncp;     // padded c count
  std::atomic<bool> cancel{false};
  double reported = -1;  // last fraction passed to the callback (calling thread only)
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
  const double slots =
      static_cast<double>(na) * static_cast<double>(nb) * (1.0 + static_cast<double>(nblur));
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

namespace {

// The c axis as the row kernels read it: cos and sin of every c value, padded to a multiple of
// kLanes with copies of the last value (a padding lane computes a real rotation, never garbage;
// its patterns are simply not inserted). Allocates: may throw std::bad_alloc.
void fill_c_axis(const GenerateJob& job, size_t ncp, std::vector<double>* cosc,
                 std::vector<double>* sinc) {
  const size_t nc = job.c.size();
  cosc->resize(ncp);
  sinc->resize(ncp);
  for (size_t k = 0; k < ncp; ++k) {
    const double c = radians(job.c[k < nc ? k : nc - 1]);
    (*cosc)[k] = std::cos(c);
    (*sinc)[k] = std::sin(c);
  }
}

// What every row kernel call shares: the c axis, the surface, and for a texture the scales and
// the margins that decide when a sample takes the exact path (cell coordinates closer than the
// margin to a cell edge). near_edge stays null: only the twin fan-out asks for it, per call.
RowContext make_row_context(const GenerateJob& job, const std::vector<double>& cosc,
                            const std::vector<double>& sinc) {
  RowContext ctx;
  ctx.cos_c = cosc.data();
  ctx.sin_c = sinc.data();
  ctx.nc_padded = static_cast<int32_t>(cosc.size());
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
  return ctx;
}

// One pattern set per thread, so the workers never share a set (no locks, no atomics on the
// hot insert): sets[0] is the caller's output, the others are merged into it at the end.
struct ThreadSets {
  std::unique_ptr<PatternSet[]> extra;  // threads - 1 sets of 128 KiB
  std::vector<PatternSet*> sets;
};

// Allocates: may throw std::bad_alloc.
void make_thread_sets(int32_t threads, PatternSet* out, ThreadSets* ts) {
  if (threads > 1) ts->extra.reset(new PatternSet[static_cast<size_t>(threads - 1)]);
  ts->sets.push_back(out);
  for (int32_t t = 1; t < threads; ++t) ts->sets.push_back(&ts->extra[static_cast<size_t>(t - 1)]);
}

// The blur row cache. With blur offsets, neighbouring grid items share blurred angles (a', b')
// = (a + da, b + db), so each distinct pair's row is computed once and the blur combinations
// are made from the stored rows (B-Human's 2016 grid: 8 thousand rows instead of 97 thousand).
struct BlurCache {
  std::vector<std::pair<double, double>> uniq;  // the distinct (a', b'), in first-seen order
  std::vector<uint32_t> ref;                    // per grid item: 1 + nblur indices into uniq
  std::vector<uint32_t> rows;                   // uniq.size() x ncp patterns
};

// Used only when asked for and when every structure of the cache (blur_cache_bytes, not only
// the rows) fits the budget; otherwise each item recomputes its blurred rows.
bool use_blur_cache(const GenerateJob& job, size_t ncp) {
  return job.reuse_rows && !job.blur_da.empty() &&
         blur_cache_bytes(job.a.size(), job.b.size(), job.blur_da.size(), ncp) <=
             job.row_cache_budget;
}

// The cache lookup: maps every (item, offset) to its distinct row. Angles are keyed by their
// exact bit patterns, so a row is reused only for bit-identical angles and the result cannot
// differ from computing every row. Allocates: may throw std::bad_alloc.
void build_blur_cache(const GenerateJob& job, size_t ncp, BlurCache* cache) {
  const size_t na = job.a.size(), nb = job.b.size(), nblur = job.blur_da.size();
  std::map<std::pair<uint64_t, uint64_t>, uint32_t> index;
  cache->ref.resize(na * nb * (1 + nblur));
  for (size_t ia = 0; ia < na; ++ia)
    for (size_t ib = 0; ib < nb; ++ib)
      for (size_t k = 0; k <= nblur; ++k) {
        const double a = k == 0 ? job.a[ia] : job.a[ia] + job.blur_da[k - 1];
        const double b = k == 0 ? job.b[ib] : job.b[ib] + job.blur_db[k - 1];
        auto ins = index.emplace(std::make_pair(bits_of(a), bits_of(b)),
                                 static_cast<uint32_t>(cache->uniq.size()));
        if (ins.second) cache->uniq.emplace_back(a, b);
        cache->ref[(ia * nb + ib) * (1 + nblur) + k] = ins.first->second;
      }
  cache->rows.resize(cache->uniq.size() * ncp);
}

// Blur patterns of one rotation pair: P & N and P | N for every c (SPEC §5).
void insert_blurred(const uint32_t* P, const uint32_t* N, size_t nc, PatternSet* set) {
  for (size_t k = 0; k < nc; ++k) {
    set->insert(P[k] & N[k]);
    set->insert(P[k] | N[k]);
  }
}

// Fan-out with the blur cache, in two phases because phase 2 reads rows that any thread may
// have written in phase 1 (parallel_for joins its threads in between): 1. every distinct row
// (90% of the progress), 2. the blur combinations of each grid item from the stored rows.
bool fan_out_cached_blur(Run* run, BlurCache* cache, const std::vector<PatternSet*>& sets) {
  const size_t ncp = run->ncp, nc = run->job->c.size(), nblur = run->job->blur_da.size();
  const int64_t items = static_cast<int64_t>(run->job->a.size() * run->job->b.size());
  return parallel_for(run, static_cast<int64_t>(cache->uniq.size()), sets, 0.0, 0.9,
                      [&](int64_t u, PatternSet*, uint32_t*) {
                        const std::pair<double, double>& ab = cache->uniq[static_cast<size_t>(u)];
                        double RxRy[9];
                        rx_ry(ab.first, ab.second, RxRy);
                        run->row(run->ctx, RxRy, &cache->rows[static_cast<size_t>(u) * ncp]);
                      }) &&
         parallel_for(run, items, sets, 0.9, 1.0, [&](int64_t item, PatternSet* set, uint32_t*) {
           const uint32_t* r = &cache->ref[static_cast<size_t>(item) * (1 + nblur)];
           const uint32_t* P = &cache->rows[static_cast<size_t>(r[0]) * ncp];
           for (size_t d = 1; d <= nblur; ++d)
             insert_blurred(P, &cache->rows[static_cast<size_t>(r[d]) * ncp], nc, set);
         });
}

// Fan-out over the |b| <= 90° half of a full-circle texture grid (see Twins): each row also
// inserts its twins' patterns, computed exactly only for the rotations the row kernel flagged
// near an edge or a pole, and otherwise equal to the row's own pattern.
bool fan_out_twins(Run* run, const Twins& tw, const std::vector<PatternSet*>& sets) {
  const GenerateJob& job = *run->job;
  const size_t ncp = run->ncp, nc = job.c.size(), nr = tw.b_run.size();
  return parallel_for(run, static_cast<int64_t>(job.a.size() * nr), sets, 0.0, 1.0,
                      [&](int64_t item, PatternSet* set, uint32_t* scratch) {
                        const size_t ia = static_cast<size_t>(item) / nr,
                                     ib = tw.b_run[static_cast<size_t>(item) % nr];
                        uint32_t* P = scratch;
                        uint8_t* near = reinterpret_cast<uint8_t*>(scratch + ncp);
                        RowContext local = run->ctx;
                        local.near_edge = near;
                        double RxRy[9];
                        rx_ry(job.a[ia], job.b[ib], RxRy);
                        run->row(local, RxRy, P);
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
                          set->insert(exact_texture_pattern(*job.texture, Rt, run->ctx.cos_c[kt],
                                                            run->ctx.sin_c[kt]));
                        }
                      });
}

// Fan-out without shortcuts: one item per (a, b), its row and (blur) the row of each offset.
bool fan_out_direct(Run* run, const std::vector<PatternSet*>& sets) {
  const GenerateJob& job = *run->job;
  const size_t ncp = run->ncp, nb = job.b.size(), nc = job.c.size(), nblur = job.blur_da.size();
  return parallel_for(run, static_cast<int64_t>(job.a.size() * nb), sets, 0.0, 1.0,
                      [&](int64_t item, PatternSet* set, uint32_t* scratch) {
                        const size_t ia = static_cast<size_t>(item) / nb,
                                     ib = static_cast<size_t>(item) % nb;
                        uint32_t* P = scratch;
                        uint32_t* N = scratch + ncp;
                        double RxRy[9];
                        rx_ry(job.a[ia], job.b[ib], RxRy);
                        run->row(run->ctx, RxRy, P);
                        if (nblur == 0) {
                          for (size_t k = 0; k < nc; ++k) set->insert(P[k]);
                          return;
                        }
                        for (size_t d = 0; d < nblur; ++d) {
                          rx_ry(job.a[ia] + job.blur_da[d], job.b[ib] + job.blur_db[d], RxRy);
                          run->row(run->ctx, RxRy, N);
                          insert_blurred(P, N, nc, set);
                        }
                      });
}

// The merge: a union, so neither the thread count nor the order the items were handed out in
// can change the result.
void merge_sets(const std::vector<PatternSet*>& sets) {
  for (size_t t = 1; t < sets.size(); ++t) sets[0]->unite(*sets[t]);
}

}  // namespace

// Allocate everything first (so an out-of-memory ends the call before any progress report or
// work), then report 0, fan out with the cheapest strategy the job allows, merge, report 1.
int32_t generate(const GenerateJob& job, PatternSet* out) {
  ScopedDefaultFloatEnv fenv;  // the sin/cos tables, like the workers
  Run run;
  run.job = &job;
  run.row = job.row ? job.row : ball_row_table().select();
  run.ncp = (job.c.size() + kLanes - 1) / kLanes * kLanes;
  const int32_t threads = job.threads < 1 ? 1 : job.threads;
  const bool cache = use_blur_cache(job, run.ncp);
  std::vector<double> cosc, sinc;
  ThreadSets ts;
  BlurCache blur;
  Twins tw;
  bool twins = false;
  try {
    fill_c_axis(job, run.ncp, &cosc, &sinc);
    make_thread_sets(threads, out, &ts);
    if (cache) build_blur_cache(job, run.ncp, &blur);
    twins = make_twins(job, &tw);
  } catch (const std::bad_alloc&) {
    return RVK_ERR_OUT_OF_MEMORY;
  }
  run.ctx = make_row_context(job, cosc, sinc);
  for (PatternSet* set : ts.sets) set->clear();
  if (job.progress && job.progress(job.user, 0.0) != 0) return RVK_ERR_CANCELLED;
  run.reported = 0;
  const bool ok = cache   ? fan_out_cached_blur(&run, &blur, ts.sets)
                  : twins ? fan_out_twins(&run, tw, ts.sets)
                          : fan_out_direct(&run, ts.sets);
  if (!ok) return RVK_ERR_CANCELLED;
  merge_sets(ts.sets);
  if (job.progress && job.progress(job.user, 1.0) != 0) return RVK_ERR_CANCELLED;
  return RVK_OK;
}

}  // namespace ball

}  // namespace rvk
