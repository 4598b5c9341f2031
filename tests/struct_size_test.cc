// The struct_size rule of rvk.h for every struct that has one. Parameter structs: every older,
// smaller size at a field boundary is accepted and gets the defaults for the fields it lacks
// (the call equals one with a full struct holding those defaults); a larger struct, a size that
// is not a multiple of 4, and 0 are refused with RVK_ERR_BAD_STRUCT_SIZE. Result structs: the
// library writes exactly what the header says for each older size (and nothing beyond it: the
// caller's buffers are exactly struct_size bytes, surrounded by sentinels).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <vector>

#include "rvk/rvk.h"

namespace rvk_test {
namespace {

// A caller's buffer of exactly n bytes holding the first n bytes of `full`, with sentinel bytes
// before and after it (a write beyond n changes a sentinel).
struct Older {
  std::vector<uint8_t> mem;
  size_t n;
  static constexpr size_t kPad = 64;
  template <class T>
  Older(const T& full, size_t bytes) : mem(bytes + 2 * kPad, 0xC3), n(bytes) {
    const auto* bytes_of_full = reinterpret_cast<const uint8_t*>(&full);
    std::copy(bytes_of_full, bytes_of_full + (bytes < sizeof full ? bytes : sizeof full),
              mem.begin() + kPad);
    const uint32_t s = static_cast<uint32_t>(bytes);
    std::memcpy(mem.data() + kPad, &s, 4);
  }
  // n bytes of 0xC3 (struct_size written by the caller).
  struct Blank {};
  Older(Blank, size_t bytes) : mem(bytes + 2 * kPad, 0xC3), n(bytes) {}
  template <class T>
  const T* as() const {
    return reinterpret_cast<const T*>(mem.data() + kPad);
  }
  template <class T>
  T* as() {
    return reinterpret_cast<T*>(mem.data() + kPad);
  }
  bool sentinels_intact() const {
    for (size_t i = 0; i < kPad; ++i)
      if (mem[i] != 0xC3 || mem[kPad + n + i] != 0xC3) return false;
    return true;
  }
};

std::vector<uint8_t> pattern(size_t n, uint32_t seed) {
  std::vector<uint8_t> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = static_cast<uint8_t>((i * 2654435761u + seed) >> 13);
  return v;
}

// Sizes that must be refused for a struct of `full` bytes (besides BAD sizes specific to one).
std::vector<uint32_t> refused_sizes(size_t full) {
  std::vector<uint32_t> v = {0,
                             1,
                             2,
                             3,
                             5,
                             static_cast<uint32_t>(full) + 4,
                             static_cast<uint32_t>(full) + 8,
                             static_cast<uint32_t>(full) + 1,
                             0x80000000u,
                             0xFFFFFFFCu,
                             0xFFFFFFFFu};
  for (uint32_t s = 4; s < full; s += 4) v.push_back(s + 2);
  return v;
}

// ---- rvk_split_params --------------------------------------------------------------------

constexpr int SW = 64, SH = 6;

std::vector<uint8_t> split(const void* params) {
  static const std::vector<uint8_t> src = pattern(2 * SW * SH, 7);
  std::vector<uint8_t> cls(SW * SH, 0);
  const int32_t st = rvk_yuv422_split(src.data(), 2 * SW, SW, SH, RVK_FORMAT_YUYV,
                                      static_cast<const rvk_split_params*>(params), nullptr, 0,
                                      cls.data(), SW, nullptr, 0, nullptr, 0);
  EXPECT_EQ(st, RVK_OK);
  return cls;
}

TEST(StructSize, SplitParams) {
  rvk_split_params user, defaults;
  defaults.struct_size = sizeof defaults;
  rvk_split_params_default(&defaults);
  user = defaults;
  user.max_non_color_saturation = 12;
  user.black_white_delimiter = 170;
  user.field_hue_min = 20;
  user.field_hue_max = 120;
  ASSERT_NE(split(&user), split(&defaults)) << "test image does not depend on the parameters";
  const size_t fields[] = {offsetof(rvk_split_params, max_non_color_saturation),
                           offsetof(rvk_split_params, black_white_delimiter),
                           offsetof(rvk_split_params, field_hue_min),
                           offsetof(rvk_split_params, field_hue_max), sizeof(rvk_split_params)};
  for (size_t size : fields) {
    Older older(user, size);
    rvk_split_params expect = defaults;
    std::memcpy(&expect, &user, size);
    EXPECT_EQ(split(older.as<void>()), split(&expect)) << "struct_size " << size;
    EXPECT_TRUE(older.sentinels_intact());
  }
  std::vector<uint8_t> src(2 * SW * SH), cls(SW * SH, 0x5A);
  for (uint32_t bad : refused_sizes(sizeof user)) {
    rvk_split_params p = user;
    p.struct_size = bad;
    EXPECT_EQ(rvk_yuv422_split(src.data(), 2 * SW, SW, SH, 1, &p, nullptr, 0, cls.data(), SW,
                               nullptr, 0, nullptr, 0),
              RVK_ERR_BAD_STRUCT_SIZE)
        << bad;
  }
  EXPECT_EQ(cls, std::vector<uint8_t>(SW * SH, 0x5A));
}

// ---- rvk_cns_params ----------------------------------------------------------------------

TEST(StructSize, CnsParams) {
  const std::vector<uint8_t> src = pattern(SW * SH, 3);
  auto run = [&](const void* p, bool rois) {
    std::vector<uint8_t> dst(2 * SW * SH, 0);
    const rvk_rect r{0, 0, SW, SH};
    const auto* cp = static_cast<const rvk_cns_params*>(p);
    EXPECT_EQ(rois ? rvk_cns_rois(src.data(), SW, SW, SH, cp, &r, 1, dst.data(), 2 * SW)
                   : rvk_cns(src.data(), SW, SW, SH, cp, dst.data(), 2 * SW),
              RVK_OK);
    return dst;
  };
  rvk_cns_params user, defaults;
  defaults.struct_size = sizeof defaults;
  rvk_cns_params_default(&defaults);
  user = defaults;
  user.min_contrast = 90;
  for (bool rois : {false, true}) {
    ASSERT_NE(run(&user, rois), run(&defaults, rois));
    Older older4(user, 4), older8(user, 8);
    EXPECT_EQ(run(older4.as<void>(), rois), run(&defaults, rois));
    EXPECT_EQ(run(older8.as<void>(), rois), run(&user, rois));
    EXPECT_TRUE(older4.sentinels_intact() && older8.sentinels_intact());
    std::vector<uint8_t> dst(2 * SW * SH, 0x5A);
    const rvk_rect r{0, 0, SW, SH};
    for (uint32_t bad : refused_sizes(sizeof user)) {
      rvk_cns_params p = user;
      p.struct_size = bad;
      EXPECT_EQ(rois ? rvk_cns_rois(src.data(), SW, SW, SH, &p, &r, 1, dst.data(), 2 * SW)
                     : rvk_cns(src.data(), SW, SW, SH, &p, dst.data(), 2 * SW),
                RVK_ERR_BAD_STRUCT_SIZE)
          << bad;
    }
    EXPECT_EQ(dst, std::vector<uint8_t>(2 * SW * SH, 0x5A));
  }
}

// ---- rvk_hcl_classes (input rule: at least offsetof(classes) + count entries) ---------------

TEST(StructSize, HclClasses) {
  rvk_hcl_classes cs;
  cs.struct_size = sizeof cs;
  rvk_hcl_classes_default(&cs);
  cs.count = 3;
  const size_t head = offsetof(rvk_hcl_classes, classes);
  std::vector<uint8_t> full(64), t(64);
  ASSERT_EQ(rvk_hcl_table_build(&cs, 2, 2, 2, 1, full.data(), 64), RVK_OK);
  // Exactly head + count entries, in an exactly sized buffer: accepted, same table; also every
  // larger entry boundary.
  for (size_t k = 3; k <= RVK_HCL_MAX_CLASSES; ++k) {
    Older older(cs, head + k * sizeof(rvk_hcl_class));
    std::fill(t.begin(), t.end(), 0xEE);
    EXPECT_EQ(rvk_hcl_table_build(older.as<rvk_hcl_classes>(), 2, 2, 2, 1, t.data(), 64), RVK_OK)
        << k;
    EXPECT_EQ(t, full) << k;
    std::vector<uint8_t> saved(128 + 64), ref(128 + 64);
    int64_t w = 0;
    EXPECT_EQ(rvk_hcl_table_save(older.as<rvk_hcl_classes>(), 2, 2, 2, t.data(), 64, saved.data(),
                                 192, &w),
              RVK_OK);
    EXPECT_EQ(rvk_hcl_table_save(&cs, 2, 2, 2, t.data(), 64, ref.data(), 192, &w), RVK_OK);
    EXPECT_EQ(saved, ref);
    EXPECT_TRUE(older.sentinels_intact());
  }
  // Fewer entries than count, odd sizes, below the header, larger than the struct: refused.
  std::fill(t.begin(), t.end(), 0xEE);
  for (uint32_t bad : {0u, 4u, 7u, static_cast<uint32_t>(head + 2 * sizeof(rvk_hcl_class)),
                       static_cast<uint32_t>(head + 3 * sizeof(rvk_hcl_class) - 4),
                       static_cast<uint32_t>(head + 3 * sizeof(rvk_hcl_class) + 2),
                       static_cast<uint32_t>(sizeof cs + 4), 0xFFFFFFFCu}) {
    rvk_hcl_classes c = cs;
    c.struct_size = bad;
    EXPECT_EQ(rvk_hcl_table_build(&c, 2, 2, 2, 1, t.data(), 64), RVK_ERR_BAD_STRUCT_SIZE) << bad;
  }
  EXPECT_EQ(t, std::vector<uint8_t>(64, 0xEE));
  // count 0 needs only the header.
  rvk_hcl_classes none = cs;
  none.count = 0;
  Older older(none, head);
  EXPECT_EQ(rvk_hcl_table_build(older.as<rvk_hcl_classes>(), 2, 2, 2, 1, t.data(), 64), RVK_OK);
  EXPECT_EQ(t, std::vector<uint8_t>(64, 0));
  // As an output of rvk_hcl_table_load: exactly sizeof, anything else refused and untouched.
  std::vector<uint8_t> blob(192);
  int64_t w = 0;
  ASSERT_EQ(rvk_hcl_table_save(&cs, 2, 2, 2, full.data(), 64, blob.data(), 192, &w), RVK_OK);
  for (uint32_t size :
       {static_cast<uint32_t>(head + 3 * sizeof(rvk_hcl_class)),
        static_cast<uint32_t>(sizeof cs - 4), static_cast<uint32_t>(sizeof cs + 4), 0u}) {
    rvk_hcl_classes out;
    std::memset(&out, 0x77, sizeof out);
    out.struct_size = size;
    rvk_hcl_classes before = out;
    EXPECT_EQ(rvk_hcl_table_load(blob.data(), 192, &out, nullptr, nullptr, nullptr, nullptr, 0),
              RVK_ERR_BAD_STRUCT_SIZE);
    EXPECT_EQ(std::memcmp(&out, &before, sizeof out), 0);
  }
}

// ---- rvk_otsu_result (output) ------------------------------------------------------------

TEST(StructSize, OtsuResult) {
  const std::vector<uint8_t> samples = {10, 10, 10, 200, 200, 90, 30, 250, 5, 5, 5, 160};
  rvk_otsu_result full;
  std::memset(&full, 0, sizeof full);
  full.struct_size = sizeof full;
  ASSERT_EQ(rvk_otsu_samples(samples.data(), static_cast<int32_t>(samples.size()), &full), RVK_OK);
  ASSERT_EQ(full.found, 1);
  struct Field {
    size_t begin, end;
  };
  const Field fields[] = {
      {offsetof(rvk_otsu_result, found), offsetof(rvk_otsu_result, found) + 4},
      {offsetof(rvk_otsu_result, threshold), offsetof(rvk_otsu_result, threshold) + 4},
      {offsetof(rvk_otsu_result, count_dark), offsetof(rvk_otsu_result, count_dark) + 4},
      {offsetof(rvk_otsu_result, count_bright), offsetof(rvk_otsu_result, count_bright) + 4},
      {offsetof(rvk_otsu_result, mean_dark), offsetof(rvk_otsu_result, mean_dark) + 8},
      {offsetof(rvk_otsu_result, mean_bright), offsetof(rvk_otsu_result, mean_bright) + 8}};
  uint32_t hist[256] = {0};
  for (uint8_t s : samples) ++hist[s];
  std::vector<uint8_t> plane(samples);
  for (uint32_t size = 4; size <= sizeof full; size += 4) {
    for (int fn = 0; fn < 3; ++fn) {
      rvk_otsu_result sentinel;
      std::memset(&sentinel, 0xC3, sizeof sentinel);
      Older older(sentinel, size);
      auto* r = older.as<rvk_otsu_result>();
      const int32_t st =
          fn == 0   ? rvk_otsu_samples(samples.data(), static_cast<int32_t>(samples.size()), r)
          : fn == 1 ? rvk_otsu_histogram(hist, r)
                    : rvk_otsu_plane(plane.data(), static_cast<int64_t>(plane.size()),
                                     static_cast<int32_t>(plane.size()), 1, nullptr, r);
      ASSERT_EQ(st, RVK_OK) << size;
      const uint8_t* got = older.mem.data() + Older::kPad;
      const uint8_t* want = reinterpret_cast<const uint8_t*>(&full);
      uint32_t got_size;
      std::memcpy(&got_size, got, 4);
      EXPECT_EQ(got_size, size) << "struct_size itself was written";
      // Fields wholly inside: the full values; the bytes after the last of them (a field only
      // partly inside): untouched. (Padding between two written fields may be written.)
      size_t end = 4;
      for (const Field& f : fields)
        if (f.end <= size) {
          EXPECT_EQ(std::memcmp(got + f.begin, want + f.begin, f.end - f.begin), 0)
              << size << " field at " << f.begin;
          end = f.end;
        }
      for (size_t i = end; i < size; ++i)
        EXPECT_EQ(got[i], 0xC3) << "size " << size << ": byte " << i << " written";
      EXPECT_TRUE(older.sentinels_intact()) << size;
    }
  }
  for (uint32_t bad : refused_sizes(sizeof full)) {
    rvk_otsu_result r;
    std::memset(&r, 0xC3, sizeof r);
    r.struct_size = bad;
    const rvk_otsu_result before = r;
    EXPECT_EQ(rvk_otsu_samples(samples.data(), 12, &r), RVK_ERR_BAD_STRUCT_SIZE) << bad;
    EXPECT_EQ(rvk_otsu_histogram(hist, &r), RVK_ERR_BAD_STRUCT_SIZE) << bad;
    EXPECT_EQ(rvk_otsu_plane(plane.data(), 12, 12, 1, nullptr, &r), RVK_ERR_BAD_STRUCT_SIZE) << bad;
    EXPECT_EQ(std::memcmp(&r, &before, sizeof r), 0);
  }
}

// ---- rvk_ball_check_params (input) and rvk_ball_check_result (output) --------------------

constexpr int BW = 64, BH = 64;

struct BallFixture {
  rvk_ball_table* table = nullptr;
  std::vector<uint8_t> gray = std::vector<uint8_t>(BW * BH);
  rvk_ball_candidate cand[3] = {{32, 30, 20}, {20, 24, 12}, {40, 36, 10}};
  BallFixture() {
    rvk_ball_table_create(&table);
    // A dark/bright checkerboard of 5-pixel cells: Otsu finds a split, contrast is moderate.
    for (int y = 0; y < BH; ++y)
      for (int x = 0; x < BW; ++x) gray[y * BW + x] = ((x / 5 + y / 5) & 1) ? 200 : 20;
    // Put the patterns the candidates see with the default parameters into the table.
    for (const rvk_ball_candidate& c : cand) {
      rvk_ball_check_result r;
      std::memset(&r, 0, sizeof r);
      r.struct_size = sizeof r;
      rvk_ball_check(gray.data(), BW, BW, BH, table, &c, nullptr, &r);
      if (r.threshold >= 0) rvk_ball_table_insert(table, r.pattern);
    }
  }
  ~BallFixture() { rvk_ball_table_destroy(table); }
  rvk_ball_check_result check(const void* params, int k = 0) const {
    rvk_ball_check_result r;
    std::memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    EXPECT_EQ(rvk_ball_check(gray.data(), BW, BW, BH, table, &cand[k],
                             static_cast<const rvk_ball_check_params*>(params), &r),
              RVK_OK);
    return r;
  }
};

bool same(const rvk_ball_check_result& a, const rvk_ball_check_result& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(StructSize, BallCheckParams) {
  BallFixture f;
  rvk_ball_check_params defaults{}, user{};
  defaults.struct_size = sizeof defaults;
  rvk_ball_check_params_default(&defaults);
  user = defaults;
  user.brightness_bonus = 0.25;
  user.min_contrast = 0.05;
  ASSERT_FALSE(same(f.check(&user), f.check(&defaults)));
  // Field boundaries: after struct_size (+ its padding), after brightness_bonus, the whole.
  for (size_t size :
       {size_t{4}, offsetof(rvk_ball_check_params, brightness_bonus),
        offsetof(rvk_ball_check_params, min_contrast), sizeof(rvk_ball_check_params)}) {
    Older older(user, size);
    rvk_ball_check_params expect = defaults;
    std::memcpy(reinterpret_cast<uint8_t*>(&expect) + 4,
                reinterpret_cast<const uint8_t*>(&user) + 4, size - 4);
    for (int k = 0; k < 3; ++k)
      EXPECT_TRUE(same(f.check(older.as<void>(), k), f.check(&expect, k))) << size;
    EXPECT_TRUE(older.sentinels_intact());
  }
  rvk_ball_check_result r;
  std::memset(&r, 0xC3, sizeof r);
  r.struct_size = sizeof r;
  const rvk_ball_check_result before = r;
  for (uint32_t bad : refused_sizes(sizeof user)) {
    rvk_ball_check_params p = user;
    p.struct_size = bad;
    EXPECT_EQ(rvk_ball_check(f.gray.data(), BW, BW, BH, f.table, &f.cand[0], &p, &r),
              RVK_ERR_BAD_STRUCT_SIZE)
        << bad;
  }
  EXPECT_TRUE(same(r, before));
}

TEST(StructSize, BallCheckResult) {
  BallFixture f;
  rvk_ball_check_result full[3];
  for (int k = 0; k < 3; ++k) full[k] = f.check(nullptr, k);
  ASSERT_EQ(full[0].verdict, RVK_BALL_ACCEPTED);
  rvk_camera cam;
  std::memset(&cam, 0, sizeof cam);
  cam.struct_size = sizeof cam;
  cam.fx = cam.fy = 80;
  cam.cx = cam.cy = 32;
  const double level[9] = {0, 0, 1, -1, 0, 0, 0, -1, 0};
  std::memcpy(cam.cam_to_upright, level, sizeof level);
  const rvk_ball_candidate_3d c3[3] = {{0, 0, 1, 0.2}, {0.1, -0.05, 1.2, 0.1}, {-0.1, 0.1, 2, 0.3}};
  rvk_ball_check_result full3[3];
  std::memset(full3, 0, sizeof full3);
  for (rvk_ball_check_result& r : full3) r.struct_size = sizeof r;
  ASSERT_EQ(
      rvk_ball_check_camera_batch(f.gray.data(), BW, BW, BH, f.table, &cam, c3, 3, nullptr, full3),
      RVK_OK);
  const size_t S = sizeof(rvk_ball_check_result);
  for (uint32_t size = 4; size <= S; size += 4) {
    for (int model = 0; model < 2; ++model) {
      // A batch of 3 elements of `size` bytes each, exactly sized, then one single call.
      Older batch(Older::Blank{}, 3 * size);
      std::memcpy(batch.mem.data() + Older::kPad, &size, 4);
      auto* results = batch.as<rvk_ball_check_result>();
      const int32_t st = model == 0
                             ? rvk_ball_check_batch(f.gray.data(), BW, BW, BH, f.table, f.cand, 3,
                                                    nullptr, results)
                             : rvk_ball_check_camera_batch(f.gray.data(), BW, BW, BH, f.table, &cam,
                                                           c3, 3, nullptr, results);
      ASSERT_EQ(st, RVK_OK) << size;
      const rvk_ball_check_result* want = model == 0 ? full : full3;
      for (int k = 0; k < 3; ++k) {
        const uint8_t* got = batch.mem.data() + Older::kPad + k * size;
        uint32_t stored;
        std::memcpy(&stored, got, 4);
        EXPECT_EQ(stored, k == 0 ? size : 0xC3C3C3C3u)
            << "struct_size of element " << k << " written";
        EXPECT_EQ(std::memcmp(got + 4, reinterpret_cast<const uint8_t*>(&want[k]) + 4, size - 4), 0)
            << "size " << size << " element " << k;
      }
      EXPECT_TRUE(batch.sentinels_intact()) << size;
      rvk_ball_check_result one;
      std::memset(&one, 0xC3, sizeof one);
      Older single(one, size);
      auto* r = single.as<rvk_ball_check_result>();
      ASSERT_EQ(
          model == 0
              ? rvk_ball_check(f.gray.data(), BW, BW, BH, f.table, &f.cand[1], nullptr, r)
              : rvk_ball_check_camera(f.gray.data(), BW, BW, BH, f.table, &cam, &c3[1], nullptr, r),
          RVK_OK);
      EXPECT_EQ(std::memcmp(single.mem.data() + Older::kPad + 4,
                            reinterpret_cast<const uint8_t*>(&want[1]) + 4, size - 4),
                0);
      EXPECT_TRUE(single.sentinels_intact()) << size;
    }
  }
  for (uint32_t bad : refused_sizes(S)) {
    rvk_ball_check_result r;
    std::memset(&r, 0xC3, sizeof r);
    r.struct_size = bad;
    const rvk_ball_check_result before = r;
    EXPECT_EQ(rvk_ball_check(f.gray.data(), BW, BW, BH, f.table, &f.cand[0], nullptr, &r),
              RVK_ERR_BAD_STRUCT_SIZE)
        << bad;
    EXPECT_EQ(rvk_ball_check_camera(f.gray.data(), BW, BW, BH, f.table, &cam, &c3[0], nullptr, &r),
              RVK_ERR_BAD_STRUCT_SIZE)
        << bad;
    EXPECT_TRUE(same(r, before));
  }
}

// ---- rvk_camera: every field required, exactly sizeof ----------------------------------------

TEST(StructSize, CameraExactSizeOnly) {
  BallFixture f;
  rvk_camera cam;
  std::memset(&cam, 0, sizeof cam);
  cam.fx = cam.fy = 80;
  cam.cx = cam.cy = 32;
  const double level[9] = {0, 0, 1, -1, 0, 0, 0, -1, 0};
  std::memcpy(cam.cam_to_upright, level, sizeof level);
  const rvk_ball_candidate_3d c{0, 0, 1, 0.2};
  rvk_ball_check_result r;
  std::memset(&r, 0, sizeof r);
  r.struct_size = sizeof r;
  cam.struct_size = sizeof cam;
  EXPECT_EQ(rvk_ball_check_camera(f.gray.data(), BW, BW, BH, f.table, &cam, &c, nullptr, &r),
            RVK_OK);
  std::vector<uint32_t> bad = refused_sizes(sizeof cam);
  for (uint32_t s = 4; s < sizeof cam; s += 4) bad.push_back(s);
  for (uint32_t s : bad) {
    cam.struct_size = s;
    EXPECT_EQ(rvk_ball_check_camera(f.gray.data(), BW, BW, BH, f.table, &cam, &c, nullptr, &r),
              RVK_ERR_BAD_STRUCT_SIZE)
        << s;
  }
}

// ---- rvk_ball_grid and rvk_ball_texture (inputs of rvk_ball_table_generate) ----------------

struct Generated {
  std::vector<uint8_t> bits;
  rvk_ball_table_info info;
  int32_t status;
};

Generated generate(const rvk_ball_texture* tex, const void* grid) {
  Generated g;
  rvk_ball_table* t = nullptr;
  rvk_ball_table_create(&t);
  g.status =
      rvk_ball_table_generate(t, tex, static_cast<const rvk_ball_grid*>(grid), 1, nullptr, nullptr);
  g.bits.resize(RVK_BALL_PATTERN_COUNT / 8);
  rvk_ball_table_bits(t, g.bits.data(), static_cast<int64_t>(g.bits.size()));
  std::memset(&g.info, 0, sizeof g.info);
  g.info.struct_size = sizeof g.info;
  rvk_ball_table_info_get(t, &g.info);
  rvk_ball_table_destroy(t);
  return g;
}

int32_t cancel(void*, double) { return 1; }

TEST(StructSize, BallGrid) {
  rvk_ball_grid preset, user;
  preset.struct_size = sizeof preset;
  ASSERT_EQ(rvk_ball_grid_preset(RVK_BALL_GRID_FULL_1DEG, &preset),
            RVK_OK);  // the documented default
  // A grid that stays cheap whatever suffix of it takes the defaults (-180 ... 179 step 1):
  // a single a value, b from 177, c from 170.
  user = preset;
  user.blur_count = 0;  // below the blur lists: no blur (cheap with default axes)
  user.a_min_deg = 178;
  user.a_max_deg = 178;
  user.a_step_deg = 7;
  user.b_min_deg = 177;
  user.b_max_deg = 178;
  user.b_step_deg = 3;
  user.c_min_deg = 170;
  user.c_max_deg = 170;
  user.c_step_deg = 9;
  for (int k = 0; k < RVK_BALL_MAX_BLUR; ++k) {
    user.blur_da_deg[k] = 1 + k;
    user.blur_db_deg[k] = -2 - k;
  }
  const size_t a_min = offsetof(rvk_ball_grid, a_min_deg);
  const size_t blur = offsetof(rvk_ball_grid, blur_da_deg);
  for (size_t size = a_min + 8; size <= sizeof user; size += 8) {
    if (size >= blur) user.blur_count = RVK_BALL_MAX_BLUR;  // every blur entry counts
    Older older(user, size);
    rvk_ball_grid expect = preset;
    std::memcpy(reinterpret_cast<uint8_t*>(&expect) + 4,
                reinterpret_cast<const uint8_t*>(&user) + 4, size - 4);
    const Generated a = generate(nullptr, older.as<void>()), b = generate(nullptr, &expect);
    ASSERT_EQ(a.status, RVK_OK) << size;
    EXPECT_EQ(a.bits, b.bits) << size;
    EXPECT_EQ(std::memcmp(&a.info, &b.info, sizeof a.info), 0)
        << "recorded grid differs, size " << size;
    EXPECT_TRUE(older.sentinels_intact());
  }
  // Sizes 4, 8 and a_min + 8 leave a (and b, c) at the full 1-degree preset, 46 million
  // rotations: only checked to be accepted (cancelled at once instead of refused).
  for (size_t size : {size_t{4}, size_t{8}, a_min}) {
    Older older(user, size);
    rvk_ball_table* t = nullptr;
    rvk_ball_table_create(&t);
    EXPECT_EQ(rvk_ball_table_generate(t, nullptr, older.as<rvk_ball_grid>(), 1, cancel, nullptr),
              RVK_ERR_CANCELLED)
        << size;
    rvk_ball_table_destroy(t);
  }
  for (uint32_t bad : refused_sizes(sizeof user)) {
    rvk_ball_grid g = user;
    g.struct_size = bad;
    EXPECT_EQ(generate(nullptr, &g).status, RVK_ERR_BAD_STRUCT_SIZE) << bad;
  }
}

TEST(StructSize, BallTexture) {
  // rvk_ball_texture has no usable defaults (its pointer and sizes): only the full struct is
  // accepted; every older size is refused as a bad struct_size before anything is read.
  const std::vector<uint8_t> texels = pattern(8 * 4, 9);
  const rvk_ball_texture tex{sizeof(rvk_ball_texture), 8, 4, 0, texels.data(), 8};
  rvk_ball_grid g;
  g.struct_size = sizeof g;
  rvk_ball_grid_preset(RVK_BALL_GRID_FULL_1DEG, &g);
  g.a_min_deg = g.a_max_deg = g.b_min_deg = g.b_max_deg = g.c_min_deg = g.c_max_deg = 0;
  EXPECT_EQ(generate(&tex, &g).status, RVK_OK);
  for (size_t size :
       {size_t{4}, offsetof(rvk_ball_texture, height), offsetof(rvk_ball_texture, reserved),
        offsetof(rvk_ball_texture, data), offsetof(rvk_ball_texture, stride)}) {
    Older older(tex, size);
    EXPECT_EQ(generate(older.as<rvk_ball_texture>(), &g).status, RVK_ERR_BAD_STRUCT_SIZE) << size;
    EXPECT_TRUE(older.sentinels_intact());
  }
  for (uint32_t bad : refused_sizes(sizeof tex)) {
    rvk_ball_texture t = tex;
    t.struct_size = bad;
    EXPECT_EQ(generate(&t, &g).status, RVK_ERR_BAD_STRUCT_SIZE) << bad;
  }
}

// ---- structs the library fills: sized by the caller ----------------------------------------

// Every valid struct_size below sizeof gets exactly the bytes [4, size) of the whole struct (as
// a sizeof call gives them), bytes beyond are untouched and struct_size is not written.
template <class T, class Fill>
void check_sized_fill(const char* name, Fill fill, uint32_t min_size = 4) {
  T whole;
  std::memset(&whole, 0x5A, sizeof whole);
  whole.struct_size = sizeof whole;
  ASSERT_EQ(fill(&whole), RVK_OK) << name;
  EXPECT_EQ(whole.struct_size, sizeof whole) << name;
  for (uint32_t size = min_size; size <= sizeof(T); size += 4) {
    if (size != 4 && size % alignof(T) != 0) continue;
    alignas(T) unsigned char buf[sizeof(T) + 16];
    std::memset(buf, 0xC3, sizeof buf);
    std::memcpy(buf, &size, sizeof size);
    ASSERT_EQ(fill(reinterpret_cast<T*>(buf)), RVK_OK) << name << " size " << size;
    uint32_t kept = 0;
    std::memcpy(&kept, buf, sizeof kept);
    EXPECT_EQ(kept, size) << name;
    EXPECT_EQ(std::memcmp(buf + 4, reinterpret_cast<const unsigned char*>(&whole) + 4, size - 4), 0)
        << name << " size " << size;
    for (size_t k = size; k < sizeof buf; ++k)
      ASSERT_EQ(buf[k], 0xC3) << name << " size " << size << ": byte " << k << " written";
  }
}

TEST(StructSize, FillFunctionsStayInsideTheCallersStruct) {
  check_sized_fill<rvk_split_params>(
      "split", [](rvk_split_params* p) { return rvk_split_params_default(p); });
  check_sized_fill<rvk_cns_params>("cns",
                                   [](rvk_cns_params* p) { return rvk_cns_params_default(p); });
  check_sized_fill<rvk_ball_check_params>(
      "ball_check", [](rvk_ball_check_params* p) { return rvk_ball_check_params_default(p); });
  check_sized_fill<rvk_hcl_classes>(
      "hcl_classes", [](rvk_hcl_classes* p) { return rvk_hcl_classes_default(p); },
      static_cast<uint32_t>(offsetof(rvk_hcl_classes, classes) + 5 * sizeof(rvk_hcl_class)));
  for (int32_t preset : {RVK_BALL_GRID_FULL_1DEG, RVK_BALL_GRID_BHUMAN2016})
    check_sized_fill<rvk_ball_grid>(
        "grid", [preset](rvk_ball_grid* g) { return rvk_ball_grid_preset(preset, g); });
  rvk_ball_table* t = nullptr;
  ASSERT_EQ(rvk_ball_table_create(&t), RVK_OK);
  rvk_ball_table_insert(t, 12345);
  check_sized_fill<rvk_ball_table_info>(
      "info", [t](rvk_ball_table_info* i) { return rvk_ball_table_info_get(t, i); });
  rvk_ball_table_info info;
  info.struct_size = sizeof info;
  ASSERT_EQ(rvk_ball_table_info_get(t, &info), RVK_OK);
  EXPECT_EQ(info.surface, RVK_BALL_SURFACE_EDITED);
  EXPECT_EQ(info.pattern_count, 1u);
  EXPECT_EQ(info.grid.blur_count, 0);
  rvk_ball_table_destroy(t);
  // The documented defaults, independently of the library's own constants.
  rvk_cns_params c = {sizeof c, -1};
  ASSERT_EQ(rvk_cns_params_default(&c), RVK_OK);
  EXPECT_EQ(c.min_contrast, 10);
  rvk_ball_check_params b = {sizeof b, 0, 0};
  ASSERT_EQ(rvk_ball_check_params_default(&b), RVK_OK);
  EXPECT_EQ(b.brightness_bonus, 1.5);
  EXPECT_EQ(b.min_contrast, 0.4);
}

}  // namespace
}  // namespace rvk_test
