// Fuzzes the SPEC §7 contour fit and one-call ball detection: rvk_ball_fit_grid_count,
// rvk_ball_fit(_batch), rvk_contour_fit, rvk_ball_fit_camera(_params_default),
// rvk_ball_detect(_params_default, _plan, _scratch_bytes, _batch). Each input picks one family
// and an ISA restriction; planes of any size, stride and alignment (real, decoy or NULL), CNS
// content with extreme bytes, candidates with raw values (NaN, inf, huge), params and result
// struct sizes valid and not, coded contours with out-of-range normals and offsets, grid and
// scratch buffers of random (often too small) sizes. Every output lies between canary bytes:
// any byte written outside the documented output, or anything written on an error status,
// aborts. For OK results: the status is OK exactly when the arguments are valid (where the
// rule is simple), the invariants of the header hold, grid and no-grid searches agree, batch
// results equal single calls, the contour fit's response equals a scalar restatement, and the
// same call under the other ISA side (portable vs the current path) gives the same bytes.
// Window sizes, radius ranges and counts are bounded (kBudget) so one input stays fast.
#include <rvk/rvk.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "fuzz/fuzz_input.h"

namespace {

using rvk_fuzz::Input;
using rvk_fuzz::real_value;

#define CHECK(c)                \
  do {                          \
    if (!(c)) __builtin_trap(); \
  } while (0)

// Contour point x centre evaluations allowed per call (larger valid searches are shrunk): the
// library is built with the fuzzer's comparison tracing, which makes each one cost ~10 ns.
constexpr int64_t kBudget = 16000;
// Bytes of the largest plane backed with memory (CNS; gray planes an eighth, so that the
// detection's scratch of 2 * width * height stays small).
constexpr size_t kMaxPlane = size_t{1} << 18;

// An output buffer of n bytes (start `mis` bytes off 16-byte alignment) between canaries; every
// byte, inside too, starts as a pattern, so a write outside the documented bytes is seen.
struct Guarded {
  static constexpr size_t kPad = 32;
  std::vector<uint8_t> v, before;
  size_t n, off;
  Guarded(size_t bytes, size_t mis, uint8_t seed)
      : v(2 * kPad + mis + bytes), n(bytes), off(kPad + mis) {
    for (size_t i = 0; i < v.size() && i < 256; ++i) v[i] = static_cast<uint8_t>(i * 167 + seed);
    for (size_t i = 256; i < v.size(); i += 256)  // the pattern repeats every 256 bytes
      std::memcpy(v.data() + i, v.data(), v.size() - i < 256 ? v.size() - i : 256);
    before = v;
  }
  uint8_t* ptr() { return v.data() + off; }
  void snap() { before = v; }
  bool untouched() const { return v == before; }
  // True if every byte changed since snap() lies in the buffer at an index i with allowed(i).
  template <class F>
  bool only(F allowed) const {
    for (size_t c = 0; c < v.size(); c += 64) {  // unchanged 64-byte chunks at memcmp speed
      const size_t end = c + 64 < v.size() ? c + 64 : v.size();
      if (std::memcmp(v.data() + c, before.data() + c, end - c) == 0) continue;
      for (size_t i = c; i < end; ++i)
        if (v[i] != before[i] && (i < off || i >= off + n || !allowed(i - off))) return false;
    }
    return true;
  }
  bool only_range(size_t lo, size_t hi) const {
    return only([&](size_t i) { return i >= lo && i < hi; });
  }
};

// An input plane: exactly its span when it can be backed (fuzz_input.h), optionally `mis` bytes
// off alignment (the span still ends at the allocation's end); a small real decoy for every
// invalid plane (bad size, short stride, impossible span: the library must refuse it); NULL for
// a valid plane too large to back (more than max_bytes: kept small so that one input stays
// fast), or when `wanted` is false.
struct Src {
  std::vector<uint8_t> mem;
  uint8_t* p = nullptr;
  size_t bytes = 0;
  Src(Input& in, int32_t w, int32_t h, int64_t stride, int32_t bpp, bool wanted, size_t max_bytes) {
    const uint8_t mode = in.take<uint8_t>();
    const size_t mis = (mode & 1) ? (mode >> 1) % 16 : 0;
    bytes = wanted ? rvk_fuzz::plane_bytes(w, h, stride, bpp) : 0;
    if (bytes > max_bytes) bytes = 0;
    const bool valid = w > 0 && h > 0 && stride >= int64_t(w) * bpp &&
                       !rvk_fuzz::plane_impossible(w, h, stride, bpp);
    if (!wanted || (valid && !bytes)) return;
    mem.resize(mis + (bytes ? bytes : 64));
    p = mem.data() + mis;
    if (!bytes) return;
    switch ((mode >> 5) & 3) {
      case 0: {  // input bytes, then a pattern
        const size_t k = in.remaining() < bytes ? in.remaining() : bytes;
        in.fill(p, k);
        for (size_t i = k; i < bytes; ++i) p[i] = static_cast<uint8_t>(i * 131 + 7);
        break;
      }
      case 1: std::memset(p, in.take<uint8_t>(), bytes); break;
      case 2: {  // extreme bytes (CNS 0 / 255 are the largest gradients)
        static const uint8_t kEx[8] = {0, 255, 128, 1, 254, 127, 129, 0};
        for (size_t i = 0; i < bytes; ++i)
          p[i] = kEx[(in.remaining() ? in.take<uint8_t>() : i * 7 + i / 5) % 8];
        break;
      }
      default:  // flat with a few random bytes
        std::memset(p, 128, bytes);
        for (int k = 0; k < 16; ++k) p[in.take<uint16_t>() % bytes] = in.take<uint8_t>();
    }
  }
  bool real() const { return bytes != 0; }
};

// The other side of the ISA comparison: portable if the current path may be wider, else AUTO.
template <class F>
void on_other_isa(F f) {
  const int32_t cur = rvk_get_isa();
  rvk_set_isa(cur == RVK_ISA_PORTABLE ? RVK_ISA_AUTO : RVK_ISA_PORTABLE);
  f();
  rvk_set_isa(RVK_ISA_AUTO);
  rvk_set_isa(cur);
}

bool result_size_ok(uint32_t s, size_t full) { return s >= 4 && s <= full && s % 4 == 0; }
template <class T>
bool params_size_ok(uint32_t s) {
  return s >= 4 && s <= sizeof(T) && (s == 4 || s % alignof(T) == 0);
}
// A struct_size: mostly sizeof(T), sometimes any byte.
template <class T>
uint32_t pick_size(Input& in, bool random) {
  return random ? in.take<uint8_t>() : static_cast<uint32_t>(sizeof(T));
}
// A caller's params struct as the library reads it: defaults, then bytes [4, size) of user.
template <class T>
T effective(const T& defaults, const T* user) {
  T e = defaults;
  if (user && params_size_ok<T>(user->struct_size))
    std::memcpy(reinterpret_cast<uint8_t*>(&e) + 4, reinterpret_cast<const uint8_t*>(user) + 4,
                user->struct_size - 4);
  return e;
}

// Checks a *_default function: OK iff struct_size follows the rule; then bytes [4, size) are the
// defaults, nothing else written; on an error nothing written.
template <class T, class F>
T check_default(Input& in, F fn) {
  T full;
  full.struct_size = sizeof full;
  CHECK(fn(&full) == RVK_OK);
  const uint32_t size = in.take<uint8_t>() % (sizeof(T) + 8);
  Guarded g(sizeof(T), 0, in.take<uint8_t>());
  std::memcpy(g.ptr(), &size, 4);
  g.snap();
  const int32_t st = fn(reinterpret_cast<T*>(g.ptr()));
  CHECK((st == RVK_OK) == params_size_ok<T>(size));
  if (st != RVK_OK) CHECK(st == RVK_ERR_BAD_STRUCT_SIZE && g.untouched());
  else
    CHECK(g.only_range(4, size) &&
          std::memcmp(g.ptr() + 4, reinterpret_cast<uint8_t*>(&full) + 4, size - 4) == 0);
  CHECK(fn(nullptr) == RVK_ERR_NULL_POINTER);
  return full;
}

// ---- Circle fit ---------------------------------------------------------------------------

bool fit_valid(const rvk_ball_fit_candidate& c) {
  const int32_t M = RVK_BALL_FIT_MAX_COORD;
  return c.x >= -M && c.x <= M && c.y >= -M && c.y <= M && c.radius_min >= 2 &&
         c.radius_min <= c.radius_max && c.radius_max <= 512 && c.half_window >= 0 &&
         c.half_window <= 255;
}
int64_t fit_grid(const rvk_ball_fit_candidate& c) {
  const int64_t n = 2 * int64_t{c.half_window} + 1;
  return (int64_t{c.radius_max} - c.radius_min + 1) * n * n;
}
int64_t points(int32_t r) { return r < 6 ? 16 : (r < 12 ? 32 : 64); }
int64_t fit_cost(const rvk_ball_fit_candidate& c) {
  return fit_valid(c) ? fit_grid(c) * points(c.radius_max) : 0;
}
// Shrinks a valid candidate's window, then its radius range, until its search fits the budget.
void bound(rvk_ball_fit_candidate* c) {
  while (fit_cost(*c) > kBudget && c->half_window > 0) c->half_window /= 2;
  if (fit_cost(*c) > kBudget) c->radius_max = c->radius_min;
}

// A coordinate near [0, extent) (edges, a little outside), sometimes anything.
int32_t coord(Input& in, int32_t extent, bool raw) {
  if (raw) return in.take<int32_t>();
  const int32_t e = extent > 0 && extent < 4096 ? extent : 64;
  return static_cast<int32_t>(in.take<uint16_t>() % (e + 81)) - 40;
}

rvk_ball_fit_candidate fit_candidate(Input& in, int32_t w, int32_t h) {
  const uint8_t m = in.take<uint8_t>();
  rvk_ball_fit_candidate c;
  c.x = coord(in, w, m >= 250);
  c.y = coord(in, h, m >= 250);
  c.radius_min = (m & 1) ? in.take<uint16_t>() % 520 : 2 + in.take<uint8_t>() % 30;
  c.radius_max = (m & 2) ? c.radius_min + in.take<int8_t>() : c.radius_min + in.take<uint8_t>() % 4;
  c.half_window = (m & 4) ? in.take<int16_t>() % 300 : in.take<uint8_t>() % 7;
  if (m >= 240 && m < 250) {  // raw limits: mostly invalid, rejected before any work
    c.radius_min = in.take<int32_t>();
    c.radius_max = in.take<int32_t>();
    c.half_window = in.take<int32_t>();
  }
  bound(&c);
  return c;
}

// A caller's buffer argument for `need` units of `unit` bytes (an accepting call writes exactly
// `need`): NULL, or `claim` units declared (exact, too small, larger, any int64) over
// min(claim, cap) units of memory, `mis` bytes off alignment.
struct Claimed {
  bool null;
  int64_t claim;
  Guarded g;
  static int64_t pick(Input& in, uint8_t m, int64_t need) {
    switch (m % 4) {
      case 0: return need;
      case 1: return need - 1 - in.take<uint8_t>() % 4;
      case 2: return need + in.take<uint8_t>() % 8;
      default: return in.take<int64_t>();
    }
  }
  Claimed(bool null_, int64_t claim_, int64_t cap, size_t unit, size_t mis, uint8_t seed)
      : null(null_),
        claim(claim_),
        g(null_ ? 0 : unit * static_cast<size_t>(claim_ < 0 ? 0 : (claim_ < cap ? claim_ : cap)),
          mis, seed) {}
  void* ptr() { return null ? nullptr : g.ptr(); }
  uint16_t* grid() { return static_cast<uint16_t*>(ptr()); }
  uint16_t at(int64_t i) const {
    uint16_t q;
    std::memcpy(&q, g.v.data() + g.off + 2 * i, 2);
    return q;
  }
};

// A grid argument (uint16 entries, 2-aligned), NULL a quarter of the time.
Claimed grid_arg(Input& in, int64_t need, uint8_t seed) {
  const uint8_t m = in.take<uint8_t>();
  const int64_t claim = Claimed::pick(in, m, need);
  return Claimed(m >> 6 == 3, claim, need + 8, 2, 0, seed);
}
// A grid for a comparison call: exactly `need` entries.
Claimed exact_grid(int64_t need, uint8_t seed) { return Claimed(false, need, need, 2, 0, seed); }

// The index of the grid's first maximum (the tie rule: index, then dy, then dx).
int64_t first_max(const Claimed& grid, int64_t need) {
  int64_t first = 0;
  for (int64_t i = 1; i < need; ++i)
    if (grid.at(i) > grid.at(first)) first = i;
  return first;
}

// The grid's first maximum is the result's best.
void check_grid_best(const Claimed& grid, int64_t need, int64_t best, int32_t response) {
  CHECK(first_max(grid, need) == best && grid.at(best) == response);
}

template <class R>
R read(const Guarded& g, size_t at = 0) {
  R r;
  std::memcpy(&r, g.v.data() + g.off + at, sizeof r);
  return r;
}

bool near16(int32_t v16, int32_t v) {
  return v16 - 16 * int64_t{v} >= -8 && v16 - 16 * int64_t{v} <= 8;
}

rvk_ball_fit_result full_fit(const Src& cns, int64_t cs, int32_t w, int32_t h,
                             const rvk_ball_fit_candidate& c, uint16_t* grid, int64_t need) {
  rvk_ball_fit_result r;
  r.struct_size = sizeof r;
  CHECK(rvk_ball_fit(cns.p, cs, w, h, &c, &r, grid, need) == RVK_OK);
  CHECK(r.response >= 0 && r.response <= 65535 && r.radius >= c.radius_min &&
        r.radius <= c.radius_max && r.x >= c.x - c.half_window && r.x <= c.x + c.half_window &&
        r.y >= c.y - c.half_window && r.y <= c.y + c.half_window && near16(r.x16, r.x) &&
        near16(r.y16, r.y) && near16(r.radius16, r.radius));
  return r;
}

// The result-array contract of the batch functions: element k gets bytes [4, size) only.
bool only_elements(const Guarded& g, int32_t n, size_t esize, uint32_t size) {
  return g.only([&](size_t i) { return i < n * esize && i % esize >= 4 && i % esize < size; });
}

void fuzz_circle_fit(Input& in) {
  const int32_t w = in.size(), h = in.size();
  const int64_t cs = in.stride(int64_t(w) * 2);
  const uint8_t mode = in.take<uint8_t>();
  const Src cns(in, w, h, cs, 2, !(mode & 1), kMaxPlane);
  constexpr int kMax = 3;
  rvk_ball_fit_candidate c[kMax];
  for (rvk_ball_fit_candidate& x : c) x = fit_candidate(in, w, h);
  const int32_t count = (mode & 2) ? in.take<int8_t>() : in.take<uint8_t>() % (kMax + 1);
  const int32_t n = count > kMax ? kMax : count;
  const uint32_t rsize = pick_size<rvk_ball_fit_result>(in, mode & 4);
  const size_t esize = rsize < 4 ? 4 : rsize;
  const uint8_t seed = in.take<uint8_t>();
  const int64_t need = fit_valid(c[0]) ? fit_grid(c[0]) : 4;
  Claimed grid = grid_arg(in, need, seed);
  in.pick_isa();

  int64_t gc = 0;
  CHECK(rvk_ball_fit_grid_count(nullptr, &gc) == RVK_ERR_NULL_POINTER &&
        rvk_ball_fit_grid_count(&c[0], nullptr) == RVK_ERR_NULL_POINTER);
  Guarded gcount(8, 0, seed);
  int32_t st = rvk_ball_fit_grid_count(&c[0], reinterpret_cast<int64_t*>(gcount.ptr()));
  CHECK((st == RVK_OK) == fit_valid(c[0]));
  if (st == RVK_OK) CHECK(read<int64_t>(gcount) == need);
  else CHECK(st == RVK_ERR_BAD_PARAM && gcount.untouched());

  Guarded res(esize, 0, seed ^ 1);
  std::memcpy(res.ptr(), &rsize, 4);
  res.snap();
  st = rvk_ball_fit(cns.p, cs, w, h, &c[0], reinterpret_cast<rvk_ball_fit_result*>(res.ptr()),
                    grid.grid(), grid.claim);
  const bool size_ok = result_size_ok(rsize, sizeof(rvk_ball_fit_result));
  CHECK((st == RVK_OK) ==
        (cns.real() && fit_valid(c[0]) && size_ok && (grid.null || grid.claim >= need)));
  if (st != RVK_OK) {
    CHECK(res.untouched() && grid.g.untouched());
  } else {
    CHECK(res.only_range(4, rsize) && grid.g.only_range(0, 2 * need));
    const rvk_ball_fit_result full =
        full_fit(cns, cs, w, h, c[0], nullptr, 0);  // the no-grid search
    CHECK(std::memcmp(res.ptr() + 4, reinterpret_cast<const uint8_t*>(&full) + 4, rsize - 4) == 0);
    const int64_t S = c[0].half_window, nn = 2 * S + 1;
    if (!grid.null)
      check_grid_best(
          grid, need,
          ((full.radius - c[0].radius_min) * nn + full.y - c[0].y + S) * nn + full.x - c[0].x + S,
          full.response);
    on_other_isa([&] {
      Claimed other = exact_grid(need, seed);
      const rvk_ball_fit_result o = full_fit(cns, cs, w, h, c[0], other.grid(), need);
      CHECK(std::memcmp(&o, &full, sizeof o) == 0);
      if (!grid.null) CHECK(std::memcmp(other.g.ptr(), grid.g.ptr(), 2 * need) == 0);
    });
  }

  Guarded batch(esize * (n > 0 ? n : 1), 0, seed ^ 2);
  std::memcpy(batch.ptr(), &rsize, 4);
  batch.snap();
  const bool null_c = mode & 8, null_r = mode & 16;
  st = rvk_ball_fit_batch(cns.p, cs, w, h, null_c ? nullptr : c, n,
                          null_r ? nullptr : reinterpret_cast<rvk_ball_fit_result*>(batch.ptr()));
  bool all = true;
  for (int32_t k = 0; k < n; ++k) all &= fit_valid(c[k]);
  CHECK((st == RVK_OK) ==
        (cns.real() && n >= 0 && (n == 0 || (!null_c && !null_r && size_ok && all))));
  if (st != RVK_OK) {
    CHECK(batch.untouched());
    return;
  }
  CHECK(only_elements(batch, n, esize, rsize));
  for (int32_t k = 0; k < n; ++k) {
    const rvk_ball_fit_result one = full_fit(cns, cs, w, h, c[k], nullptr, 0);
    CHECK(std::memcmp(batch.ptr() + k * esize + 4, reinterpret_cast<const uint8_t*>(&one) + 4,
                      rsize - 4) == 0);
  }
}

// ---- Coded contour ------------------------------------------------------------------------

// Q of a coded contour at (px, py), restated from the header (pixels outside read as 0).
int64_t contour_q(const Src& cns, int64_t cs, int32_t w, int32_t h, const std::vector<int16_t>& off,
                  const std::vector<int8_t>& nrm, int32_t count, int64_t px, int64_t py) {
  int64_t R = 0, D = 0;
  for (int32_t k = 0; k < count; ++k) {
    const int64_t x = px + off[2 * k], y = py + off[2 * k + 1], nx = nrm[2 * k],
                  ny = nrm[2 * k + 1];
    D += (nx * nx + ny * ny) / 4;
    if (x < 0 || y < 0 || x >= w || y >= h) continue;
    const uint8_t* p = cns.p + y * cs + 2 * x;
    const int64_t v = (p[0] - 128) * nx + (p[1] - 128) * ny;
    R += v * v / 65536;
  }
  const int64_t q = 65535 * R / D;
  return q < 65535 ? q : 65535;
}

void fuzz_contour_fit(Input& in) {
  const int32_t w = in.size(), h = in.size();
  const int64_t cs = in.stride(int64_t(w) * 2);
  const uint8_t mode = in.take<uint8_t>();
  const Src cns(in, w, h, cs, 2, !(mode & 1), kMaxPlane);
  const int32_t count = (mode & 2) ? in.take<int16_t>() % 4200 : 1 + in.take<uint8_t>() % 48;
  const int32_t n =
      count < 0 ? 0 : (count > RVK_CONTOUR_MAX_POINTS ? RVK_CONTOUR_MAX_POINTS : count);
  // Exactly n points (one dummy point when there are none: the library must not read it).
  std::vector<int16_t> off(2 * (n ? n : 1));
  std::vector<int8_t> nrm(2 * (n ? n : 1));
  const uint8_t pm = in.take<uint8_t>();
  static const int8_t kExtreme[9][2] = {{-128, 0}, {0, -128}, {64, 64}, {-64, -64}, {64, -64},
                                        {-64, 64}, {127, 1},  {0, 0},   {1, 1}};
  bool normals_ok = true;
  int64_t D = 0;
  for (int32_t k = 0; k < n; ++k) {
    off[2 * k] = (pm & 1) ? in.take<int16_t>() : in.take<int8_t>() % 24;
    off[2 * k + 1] = (pm & 1) ? in.take<int16_t>() : in.take<int8_t>() % 24;
    const uint8_t sel = in.take<uint8_t>();
    int nx, ny;
    if (pm & 2) {  // raw: often |nx| + |ny| > 128
      nx = in.take<int8_t>();
      ny = in.take<int8_t>();
    } else if (sel % 4 == 0) {
      nx = kExtreme[(sel >> 2) % 9][0];
      ny = kExtreme[(sel >> 2) % 9][1];
    } else {
      nx = in.take<int8_t>();
      const int limit = 128 - (nx < 0 ? -nx : nx);
      ny = in.take<int8_t>() % (limit + 1);
    }
    nrm[2 * k] = static_cast<int8_t>(nx);
    nrm[2 * k + 1] = static_cast<int8_t>(ny);
    normals_ok &= (nx < 0 ? -nx : nx) + (ny < 0 ? -ny : ny) <= 128;
    D += (nx * nx + ny * ny) / 4;
  }
  const int32_t x0 = coord(in, w, pm & 4), y0 = coord(in, h, pm & 4);
  int32_t S = (pm & 8) ? in.take<int16_t>() % 300 : in.take<uint8_t>() % 7;
  while (S > 0 && S <= 255 && int64_t{n} * (2 * S + 1) * (2 * S + 1) > kBudget) S /= 2;
  const uint32_t rsize = pick_size<rvk_ball_fit_result>(in, mode & 4);
  const uint8_t seed = in.take<uint8_t>();
  const bool s_ok = S >= 0 && S <= 255;
  const int64_t nn = 2 * int64_t{S} + 1, need = s_ok ? nn * nn : 4;
  Claimed grid = grid_arg(in, need, seed);
  const bool null_o = pm & 16, null_n = pm & 32;
  in.pick_isa();

  Guarded res(rsize < 4 ? 4 : rsize, 0, seed ^ 3);
  std::memcpy(res.ptr(), &rsize, 4);
  res.snap();
  auto call = [&](uint8_t* r, uint16_t* g, int64_t claim) {
    return rvk_contour_fit(cns.p, cs, w, h, null_o ? nullptr : off.data(),
                           null_n ? nullptr : nrm.data(), count, x0, y0, S,
                           reinterpret_cast<rvk_ball_fit_result*>(r), g, claim);
  };
  const int32_t st = call(res.ptr(), grid.grid(), grid.claim);
  const int32_t M = RVK_BALL_FIT_MAX_COORD;
  CHECK((st == RVK_OK) ==
        (cns.real() && !null_o && !null_n && count >= 1 && count <= RVK_CONTOUR_MAX_POINTS &&
         normals_ok && D >= 1 && s_ok && x0 >= -M && x0 <= M && y0 >= -M && y0 <= M &&
         result_size_ok(rsize, sizeof(rvk_ball_fit_result)) && (grid.null || grid.claim >= need)));
  if (st != RVK_OK) {
    CHECK(res.untouched() && grid.g.untouched());
    return;
  }
  CHECK(res.only_range(4, rsize) && grid.g.only_range(0, 2 * need));
  auto full_call = [&](uint16_t* g) {
    rvk_ball_fit_result r;
    r.struct_size = sizeof r;
    CHECK(call(reinterpret_cast<uint8_t*>(&r), g, need) == RVK_OK);
    CHECK(r.radius == 0 && r.radius16 == 0 && r.x >= x0 - S && r.x <= x0 + S && r.y >= y0 - S &&
          r.y <= y0 + S && near16(r.x16, r.x) && near16(r.y16, r.y) &&
          r.response == contour_q(cns, cs, w, h, off, nrm, n, r.x, r.y));
    return r;
  };
  const rvk_ball_fit_result full = full_call(nullptr);
  CHECK(std::memcmp(res.ptr() + 4, reinterpret_cast<const uint8_t*>(&full) + 4, rsize - 4) == 0);
  if (!grid.null) {
    check_grid_best(grid, need, (full.y - y0 + S) * nn + full.x - x0 + S, full.response);
    for (int t = 0; t < 2; ++t) {
      const int64_t i = in.take<uint16_t>() % need;
      CHECK(grid.at(i) == contour_q(cns, cs, w, h, off, nrm, n, x0 - S + i % nn, y0 - S + i / nn));
    }
  }
  on_other_isa([&] {
    Claimed other = exact_grid(need, seed);
    const rvk_ball_fit_result o = full_call(other.grid());
    CHECK(std::memcmp(&o, &full, sizeof o) == 0);
    if (!grid.null) CHECK(std::memcmp(other.g.ptr(), grid.g.ptr(), 2 * need) == 0);
  });
}

// ---- Camera-model fit ---------------------------------------------------------------------

void fuzz_camera_fit(Input& in) {
  const int32_t w = in.size(), h = in.size();
  const int64_t cs = in.stride(int64_t(w) * 2);
  const uint8_t mode = in.take<uint8_t>();
  const Src cns(in, w, h, cs, 2, !(mode & 1), kMaxPlane);
  const rvk_ball_fit_camera_params def =
      check_default<rvk_ball_fit_camera_params>(in, rvk_ball_fit_camera_params_default);
  CHECK(def.half_window == 4 && def.step_min == -3 && def.step_max == 3);
  const rvk_camera cam = rvk_fuzz::camera(in, mode & 2, mode & 4);
  const rvk_ball_candidate_3d c{real_value(in, 1, 0), real_value(in, 0.6, 0.2),
                                real_value(in, 3, 3.2), real_value(in, 0.1, 0.1)};
  rvk_ball_fit_camera_params p = def;
  const uint8_t pm = in.take<uint8_t>();
  if (pm & 1) {
    p.half_window = (pm & 2) ? in.take<int16_t>() % 300 : in.take<uint8_t>() % 7;
    p.step_min = (pm & 4) ? in.take<int8_t>() : -(in.take<uint8_t>() % 5);
    p.step_max = (pm & 8) ? in.take<int8_t>() : in.take<uint8_t>() % 5;
  }
  if (pm & 16) p.struct_size = in.take<uint8_t>();
  const rvk_ball_fit_camera_params* pp = (pm & 32) ? nullptr : &p;
  rvk_ball_fit_camera_params e = effective(def, pp);
  auto e_ok = [&] {
    return e.half_window >= 0 && e.half_window <= 255 && e.step_min <= e.step_max &&
           int64_t{e.step_max} - e.step_min <= 63;
  };
  auto cells = [&] {
    const int64_t nn = 2 * int64_t{e.half_window} + 1;
    return (int64_t{e.step_max} - e.step_min + 1) * nn * nn;
  };
  // Bound the search (only fields inside the caller's struct can shrink; the defaults are small).
  while (e_ok() && cells() * 64 > kBudget && pp && p.struct_size >= 8 && e.half_window > 0)
    e.half_window = p.half_window /= 2;
  if (e_ok() && cells() * 64 > kBudget && pp && p.struct_size >= 16)
    e.step_max = p.step_max = p.step_min;
  const int64_t need = e_ok() ? cells() : 4;
  const uint32_t rsize = pick_size<rvk_ball_fit_result>(in, mode & 16);
  const uint8_t seed = in.take<uint8_t>();
  Claimed grid = grid_arg(in, need, seed);
  const bool null_cam = mode & 32;
  in.pick_isa();

  Guarded res(rsize < 4 ? 4 : rsize, 0, seed ^ 4);
  std::memcpy(res.ptr(), &rsize, 4);
  res.snap();
  auto call = [&](uint8_t* r, uint16_t* g, int64_t claim) {
    return rvk_ball_fit_camera(cns.p, cs, w, h, null_cam ? nullptr : &cam, &c, pp,
                               reinterpret_cast<rvk_ball_fit_result*>(r), g, claim);
  };
  const int32_t st = call(res.ptr(), grid.grid(), grid.claim);
  if (st != RVK_OK) {
    CHECK(res.untouched() && grid.g.untouched());
    return;
  }
  // Accepted: at least every simple rule holds.
  CHECK(cns.real() && !null_cam && cam.struct_size == sizeof cam &&
        (!pp || params_size_ok<rvk_ball_fit_camera_params>(p.struct_size)) &&
        result_size_ok(rsize, sizeof(rvk_ball_fit_result)) && std::isfinite(c.x) &&
        std::isfinite(c.y) && std::isfinite(c.radius) && c.radius > 0 && c.z > c.radius && e_ok() &&
        (grid.null || grid.claim >= need));
  CHECK(res.only_range(4, rsize) && grid.g.only_range(0, 2 * need));
  const int64_t nn = 2 * int64_t{e.half_window} + 1;
  auto full_call = [&](uint16_t* g) {
    rvk_ball_fit_result r;
    r.struct_size = sizeof r;
    CHECK(call(reinterpret_cast<uint8_t*>(&r), g, need) == RVK_OK);
    const bool edge = r.radius == e.step_min || r.radius == e.step_max;
    CHECK(r.response >= 0 && r.response <= 65535 && r.radius >= e.step_min &&
          r.radius <= e.step_max && near16(r.x16, r.x) && near16(r.y16, r.y) &&
          near16(r.radius16, r.radius) && (!edge || r.radius16 == 16 * r.radius));
    return r;
  };
  const rvk_ball_fit_result full = full_call(nullptr);
  CHECK(std::memcmp(res.ptr() + 4, reinterpret_cast<const uint8_t*>(&full) + 4, rsize - 4) == 0);
  if (!grid.null) {
    const int64_t first = first_max(grid, need);
    CHECK(first / (nn * nn) == full.radius - e.step_min && grid.at(first) == full.response);
  }
  on_other_isa([&] {
    Claimed other = exact_grid(need, seed);
    const rvk_ball_fit_result o = full_call(other.grid());
    CHECK(std::memcmp(&o, &full, sizeof o) == 0);
    if (!grid.null) CHECK(std::memcmp(other.g.ptr(), grid.g.ptr(), 2 * need) == 0);
  });
}

// ---- Detection ----------------------------------------------------------------------------

// A params field: mostly inside [lo, hi], sometimes any int16.
int32_t field(Input& in, int32_t lo, int32_t hi) {
  const uint8_t m = in.take<uint8_t>();
  if (m < 232) return lo + in.take<uint16_t>() % (hi - lo + 1);
  return in.take<int16_t>();
}

bool detect_params_ok(const rvk_ball_detect_params& p) {
  return p.cns_min_contrast >= 0 && p.cns_min_contrast <= 255 && p.window_percent >= 0 &&
         p.window_percent <= 200 && p.max_half_window >= 0 && p.max_half_window <= 255 &&
         p.radius_percent >= 0 && p.radius_percent <= 90 && p.min_response >= 0 &&
         p.min_response <= 65536 && p.recheck_steps >= 0 && p.recheck_steps <= 8 &&
         p.reserved == 0 && p.brightness_bonus >= 0 && p.brightness_bonus <= 1000 &&
         std::isfinite(p.check_min_contrast);
}

bool candidate_ok(const rvk_ball_candidate& c) {
  const double M = RVK_BALL_FIT_MAX_COORD;
  return std::isfinite(c.cx) && std::isfinite(c.cy) && std::isfinite(c.radius) && c.radius > 0 &&
         std::fabs(c.cx) <= M && std::fabs(c.cy) <= M;
}

struct Detect {
  const Src& gray;
  int64_t gs;
  int32_t w, h;
  const rvk_ball_detect_params* pp;
  rvk_ball_detect_params e;
  int64_t need;

  rvk_ball_detect_result full(const rvk_ball_candidate& c) const {
    std::vector<uint8_t> scratch(static_cast<size_t>(need));
    rvk_ball_detect_result r;
    r.struct_size = sizeof r;
    CHECK(rvk_ball_detect(gray.p, gs, w, h, rvk_fuzz::patterned_table(), &c, pp, scratch.data(),
                          need, &r) == RVK_OK);
    CHECK(r.verdict >= 0 && r.verdict <= RVK_BALL_REJECT_WEAK_FIT && r.response >= 0 &&
          r.response <= 65535);
    if (r.verdict == RVK_BALL_REJECT_WEAK_FIT) {
      CHECK(r.response < e.min_response && r.check_index == -1 && r.threshold == -1 &&
            r.mean_dark == -1 && r.mean_bright == -1 && r.pattern == 0 && r.cx == 0 && r.cy == 0 &&
            r.checked_radius == 0);
    } else {
      CHECK(r.response >= e.min_response && r.check_index >= 0 &&
            r.check_index <= 5 * e.recheck_steps);
      if (r.verdict != RVK_BALL_ACCEPTED || r.check_index == 0)
        CHECK(r.check_index == 0 && r.cx == r.x16 / 16.0 && r.cy == r.y16 / 16.0 &&
              r.checked_radius == r.radius16 / 16.0);
      if (r.verdict == RVK_BALL_ACCEPTED) {
        int32_t found = 0;
        CHECK(rvk_ball_table_contains(rvk_fuzz::patterned_table(), r.pattern, &found) == RVK_OK &&
              found == 1);
      }
    }
    // The fit fields are rvk_ball_fit of the planned candidate on the CNS left in the scratch.
    rvk_ball_fit_candidate fc;
    CHECK(rvk_ball_detect_plan(&c, pp, &fc, nullptr) == RVK_OK);
    rvk_ball_fit_result f;
    f.struct_size = sizeof f;
    CHECK(rvk_ball_fit(scratch.data(), 2 * int64_t{w}, w, h, &fc, &f, nullptr, 0) == RVK_OK);
    CHECK(f.x == r.x && f.y == r.y && f.radius == r.radius && f.x16 == r.x16 && f.y16 == r.y16 &&
          f.radius16 == r.radius16 && f.response == r.response);
    return r;
  }
  // True if the scratch bytes changed lie in the (clipped) CNS rectangles of the candidates.
  bool scratch_only(const Claimed& s, const rvk_rect* rects, int32_t n) const {
    return s.g.only([&](size_t i) {
      if (static_cast<int64_t>(i) >= need) return false;
      const int64_t y = static_cast<int64_t>(i) / (2 * int64_t{w}),
                    x = static_cast<int64_t>(i) % (2 * int64_t{w}) / 2;
      for (int32_t k = 0; k < n; ++k)
        if (x >= rects[k].x && x < int64_t{rects[k].x} + rects[k].width && y >= rects[k].y &&
            y < int64_t{rects[k].y} + rects[k].height)
          return true;
      return false;
    });
  }
};

void fuzz_detect(Input& in) {
  const int32_t w = in.size(), h = in.size();
  const int64_t gs = in.stride(w);
  const uint8_t mode = in.take<uint8_t>();
  const Src gray(in, w, h, gs, 1, !(mode & 1), kMaxPlane / 8);
  const rvk_ball_detect_params def =
      check_default<rvk_ball_detect_params>(in, rvk_ball_detect_params_default);
  const uint8_t seed = in.take<uint8_t>();
  {  // rvk_ball_detect_scratch_bytes
    const int32_t sw = in.size(), sh = in.size();
    Guarded g(8, 0, seed);
    const int32_t st = rvk_ball_detect_scratch_bytes(sw, sh, reinterpret_cast<int64_t*>(g.ptr()));
    CHECK((st == RVK_OK) == (sw > 0 && sh > 0));
    if (st == RVK_OK) CHECK(g.only_range(0, 8) && read<int64_t>(g) == 2 * int64_t{sw} * sh);
    else CHECK(st == RVK_ERR_BAD_SIZE && g.untouched());
    CHECK(rvk_ball_detect_scratch_bytes(sw, sh, nullptr) == RVK_ERR_NULL_POINTER);
  }
  rvk_ball_detect_params p = def;
  const uint8_t pm = in.take<uint8_t>();
  if (pm & 1) {
    p.cns_min_contrast = field(in, 0, 255);
    p.window_percent = field(in, 0, 200);
    p.max_half_window = field(in, 0, 20);
    p.radius_percent = field(in, 0, 90);
    p.min_response = field(in, 0, 40000);
    p.recheck_steps = field(in, 0, 8);
    p.reserved = (in.take<uint8_t>() < 8) ? in.take<int8_t>() : 0;
    p.brightness_bonus = real_value(in, 4, 1.5);
    p.check_min_contrast = real_value(in, 1, 0.4);
  }
  if (pm & 2) p.struct_size = in.take<uint8_t>();
  const rvk_ball_detect_params* pp = (pm & 4) ? nullptr : &p;
  const rvk_ball_detect_params e = effective(def, pp);
  const bool params_ok =
      (!pp || params_size_ok<rvk_ball_detect_params>(p.struct_size)) && detect_params_ok(e);
  constexpr int kMax = 3;
  rvk_ball_candidate c[kMax];
  for (rvk_ball_candidate& x : c)
    x = {real_value(in, 200, w / 2), real_value(in, 200, h / 2), real_value(in, 15, 12)};
  const int32_t count = (pm & 8) ? in.take<int8_t>() : in.take<uint8_t>() % (kMax + 1);
  const int32_t n = count > kMax ? kMax : count;

  // rvk_ball_detect_plan, then bound each candidate's search.
  rvk_rect rects[kMax] = {};
  for (int k = 0; k < kMax; ++k) {
    const uint8_t om = in.take<uint8_t>();
    Guarded fit(sizeof(rvk_ball_fit_candidate), 0, seed ^ 5), rect(sizeof(rvk_rect), 0, seed ^ 6);
    const bool nf = om & 1, nr = om & 2;
    int32_t st = rvk_ball_detect_plan(
        &c[k], pp, nf ? nullptr : reinterpret_cast<rvk_ball_fit_candidate*>(fit.ptr()),
        nr ? nullptr : reinterpret_cast<rvk_rect*>(rect.ptr()));
    if (nf && nr) CHECK(st == RVK_ERR_NO_OUTPUT);
    else CHECK((st == RVK_OK) == (params_ok && candidate_ok(c[k])));
    if (st != RVK_OK) CHECK(fit.untouched() && rect.untouched());
    else
      CHECK(fit.only_range(0, nf ? 0 : sizeof(rvk_ball_fit_candidate)) &&
            rect.only_range(0, nr ? 0 : sizeof(rvk_rect)));
    rvk_ball_fit_candidate fc;
    rvk_rect r;
    if (rvk_ball_detect_plan(&c[k], pp, &fc, &r) != RVK_OK) continue;
    if (!nf) CHECK(std::memcmp(fit.ptr(), &fc, sizeof fc) == 0);
    if (!nr) CHECK(std::memcmp(rect.ptr(), &r, sizeof r) == 0);
    const int32_t reach = fc.half_window + 1 + fc.radius_max;
    CHECK(fit_valid(fc) && fc.half_window <= e.max_half_window &&
          fc.x == std::floor(c[k].cx + 0.5) && fc.y == std::floor(c[k].cy + 0.5) &&
          r.x == fc.x - reach && r.y == fc.y - reach && r.width == 2 * reach + 16 &&
          r.height == 2 * reach + 1);
    while (fit_cost(fc) > kBudget) {  // halve the radius guess until the search fits
      c[k].radius *= 0.5;
      CHECK(rvk_ball_detect_plan(&c[k], pp, &fc, &r) == RVK_OK);
    }
    rects[k] = r;
  }
  CHECK(rvk_ball_detect_plan(nullptr, pp, nullptr, nullptr) == RVK_ERR_NULL_POINTER);

  const int64_t need = w > 0 && h > 0 ? 2 * int64_t{w} * h : 0;
  const uint8_t sm = in.take<uint8_t>();
  const int64_t claim = Claimed::pick(in, sm, need);
  const bool null_s = sm >> 6 == 3;
  const int64_t cap = gray.real() ? need + 8 : 64;  // without a gray plane every call fails
  const size_t mis = (sm >> 2) % 16;
  const uint32_t rsize = pick_size<rvk_ball_detect_result>(in, mode & 2);
  const size_t esize = rsize < 4 ? 4 : rsize;
  const bool size_ok = result_size_ok(rsize, sizeof(rvk_ball_detect_result));
  const bool null_c = mode & 4, null_r = mode & 8;
  in.pick_isa();
  const Detect d{gray, gs, w, h, pp, e, need};
  rvk_ball_table* table = rvk_fuzz::patterned_table();

  {  // single
    Claimed s(null_s, claim, cap, 1, mis, seed ^ 7);
    Guarded res(esize, 0, seed ^ 8);
    std::memcpy(res.ptr(), &rsize, 4);
    res.snap();
    auto* r = reinterpret_cast<rvk_ball_detect_result*>(res.ptr());
    CHECK(rvk_ball_detect(gray.p, gs, w, h, nullptr, &c[0], pp, s.ptr(), claim, r) ==
          RVK_ERR_NULL_POINTER);
    const int32_t st =
        rvk_ball_detect(gray.p, gs, w, h, table, null_c ? nullptr : &c[0], pp, s.ptr(), claim, r);
    CHECK((st == RVK_OK) == (gray.real() && !null_c && !null_s && claim >= need && params_ok &&
                             candidate_ok(c[0]) && size_ok));
    if (st != RVK_OK) {
      CHECK(res.untouched() && s.g.untouched());
    } else {
      CHECK(res.only_range(4, rsize) && d.scratch_only(s, rects, 1));
      const rvk_ball_detect_result full = d.full(c[0]);
      CHECK(std::memcmp(res.ptr() + 4, reinterpret_cast<const uint8_t*>(&full) + 4, rsize - 4) ==
            0);
      on_other_isa([&] {
        const rvk_ball_detect_result o = d.full(c[0]);
        CHECK(std::memcmp(&o, &full, sizeof o) == 0);
      });
    }
  }

  Claimed s(null_s, claim, cap, 1, mis, seed ^ 9);
  Guarded batch(esize * (n > 0 ? n : 1), 0, seed ^ 10);
  std::memcpy(batch.ptr(), &rsize, 4);
  batch.snap();
  const int32_t st = rvk_ball_detect_batch(
      gray.p, gs, w, h, table, null_c ? nullptr : c, n, pp, s.ptr(), claim,
      null_r ? nullptr : reinterpret_cast<rvk_ball_detect_result*>(batch.ptr()));
  bool all = true;
  for (int32_t k = 0; k < n; ++k) all &= candidate_ok(c[k]);
  CHECK((st == RVK_OK) == (gray.real() && !null_s && claim >= need && params_ok && n >= 0 &&
                           (n == 0 || (!null_c && !null_r && size_ok && all))));
  if (st != RVK_OK) {
    CHECK(batch.untouched() && s.g.untouched());
    return;
  }
  CHECK(only_elements(batch, n, esize, rsize) && d.scratch_only(s, rects, n));
  for (int32_t k = 0; k < n && k < 2; ++k) {
    const rvk_ball_detect_result one = d.full(c[k]);
    CHECK(std::memcmp(batch.ptr() + k * esize + 4, reinterpret_cast<const uint8_t*>(&one) + 4,
                      rsize - 4) == 0);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Input in(data, size);
  switch (in.take<uint8_t>() % 4) {
    case 0: fuzz_circle_fit(in); break;
    case 1: fuzz_contour_fit(in); break;
    case 2: fuzz_camera_fit(in); break;
    default: fuzz_detect(in); break;
  }
  return 0;
}
