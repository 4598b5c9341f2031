// The caller's floating-point environment (issue 16, item 5): every kernel family gives the same
// bytes under all four rounding modes and with flush-to-zero / denormals-are-zero set, and
// hands the caller's environment back unchanged.
#include <gtest/gtest.h>

#include <cfenv>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "rvk/rvk.h"
#include "tests/support/isa.h"

#if defined(__x86_64__) || defined(__i386__)
#include <xmmintrin.h>
#endif

namespace {

// Flush-to-zero (and denormals-are-zero on x86) on or off; returns the previous register value.
uint64_t set_ftz(bool on) {
#if defined(__x86_64__) || defined(__i386__)
  const uint32_t old = _mm_getcsr();
  _mm_setcsr(on ? (old | 0x8040u) : (old & ~0x8040u));
  return old;
#elif defined(__aarch64__)
  uint64_t fpcr = 0;
  __asm__ volatile("mrs %0, fpcr" : "=r"(fpcr));
  const uint64_t now = on ? (fpcr | (1ull << 24)) : (fpcr & ~(1ull << 24));
  __asm__ volatile("msr fpcr, %0" : : "r"(now));
  return fpcr;
#else
  (void)on;
  return 0;
#endif
}

uint64_t float_control() {
#if defined(__x86_64__) || defined(__i386__)
  uint16_t cw = 0;
  __asm__ volatile("fnstcw %0" : "=m"(cw));
  return _mm_getcsr() | static_cast<uint64_t>(cw) << 32;
#elif defined(__aarch64__)
  uint64_t fpcr = 0;
  __asm__ volatile("mrs %0, fpcr" : "=r"(fpcr));
  return fpcr;
#else
  return static_cast<uint64_t>(fegetround());
#endif
}

template <class T>
void append(std::vector<uint8_t>* out, const T* p, size_t n) {
  const uint8_t* b = reinterpret_cast<const uint8_t*>(p);
  out->insert(out->end(), b, b + n * sizeof(T));
}

constexpr int32_t kW = 320, kH = 240;

struct Inputs {
  std::vector<uint8_t> yuyv, gray;
  std::vector<rvk_ball_candidate> cands;
  std::vector<rvk_ball_candidate_3d> cands3;
  rvk_camera cam;
  std::vector<uint8_t> samples;  // 2000 lists of 20
  std::vector<uint32_t> hists;   // 200 histograms
  std::vector<uint8_t> texture;  // 64 x 32
  std::vector<uint8_t> saved;    // a saved generated table
};

Inputs make_inputs() {
  Inputs in;
  in.yuyv.resize(2 * kW * kH);
  EXPECT_EQ(rvk_render_demo_frame(kW, kH, in.yuyv.data(), 2 * kW), RVK_OK);
  in.gray.resize(kW * kH);
  for (size_t i = 0; i < in.gray.size(); ++i) in.gray[i] = in.yuyv[2 * i];
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> ux(-20.0, kW + 20.0), uy(-20.0, kH + 20.0), ur(1.0, 60.0),
      tx(-2.0, 2.0), ty(-1.0, 1.5), tz(0.3, 6.0), tr(0.04, 0.2);
  // 20 000 candidates of each model natively (the probe's count); fewer under emulation.
  for (int i = 0; i < (rvk_test::kEmulated ? 2000 : 20000); ++i) {
    rvk_ball_candidate c;
    c.cx = ux(rng);
    c.cy = uy(rng);
    c.radius = ur(rng);
    in.cands.push_back(c);
    rvk_ball_candidate_3d d;
    d.x = tx(rng);
    d.y = ty(rng);
    d.z = tz(rng);
    d.radius = tr(rng);
    in.cands3.push_back(d);
  }
  std::memset(&in.cam, 0, sizeof in.cam);
  in.cam.struct_size = sizeof in.cam;
  in.cam.fx = 280.5;
  in.cam.fy = 279.25;
  in.cam.cx = kW / 2.0 + 0.3;
  in.cam.cy = kH / 2.0 - 0.2;
  const double U[9] = {0, 0, 1, -1, 0, 0, 0, -1, 0};
  std::memcpy(in.cam.cam_to_upright, U, sizeof U);
  for (int i = 0; i < 2000 * 20; ++i) in.samples.push_back(static_cast<uint8_t>(rng() >> 56));
  for (int i = 0; i < 200 * 256; ++i) in.hists.push_back(static_cast<uint32_t>(rng() % 1000));
  for (int i = 0; i < 64 * 32; ++i) in.texture.push_back(static_cast<uint8_t>(rng() >> 56));
  return in;
}

const rvk_ball_grid& small_grid() {
  static const rvk_ball_grid g = [] {
    rvk_ball_grid r;
    r.struct_size = sizeof r;
    rvk_ball_grid_preset(RVK_BALL_GRID_BHUMAN2016, &r);
    r.a_step_deg = 7.3;
    r.b_step_deg = 9.1;
    r.c_step_deg = 3.7;
    r.blur_count = 4;
    return r;
  }();
  return g;
}

// Every family once; each output appended as bytes, by name.
std::vector<std::pair<std::string, std::vector<uint8_t>>> run_all(const Inputs& in) {
  std::vector<std::pair<std::string, std::vector<uint8_t>>> out;
  auto add = [&](const char* name) -> std::vector<uint8_t>& {
    out.emplace_back(name, std::vector<uint8_t>());
    return out.back().second;
  };
  {
    std::vector<uint8_t> g(kW * kH), c(kW * kH), s(kW * kH), h(kW * kH);
    EXPECT_EQ(rvk_yuv422_split(in.yuyv.data(), 2 * kW, kW, kH, RVK_FORMAT_YUYV, nullptr, g.data(),
                               kW, c.data(), kW, s.data(), kW, h.data(), kW),
              RVK_OK);
    auto& o = add("split");
    append(&o, g.data(), g.size());
    append(&o, c.data(), c.size());
    append(&o, s.data(), s.size());
    append(&o, h.data(), h.size());
  }
  {
    std::vector<uint8_t> d(2 * kW * kH);
    EXPECT_EQ(rvk_cns(in.gray.data(), kW, kW, kH, nullptr, d.data(), 2 * kW), RVK_OK);
    append(&add("cns"), d.data(), d.size());
  }
  {
    std::vector<uint8_t> table(1 << 18), cls(kW * kH), h(kW * kH), c(kW * kH), l(kW * kH);
    EXPECT_EQ(rvk_hcl_table_build(nullptr, 6, 6, 6, rvk_test::test_threads(2), table.data(),
                                  static_cast<int64_t>(table.size())),
              RVK_OK);
    EXPECT_EQ(rvk_hcl_apply(in.yuyv.data(), 2 * kW, kW, kH, RVK_FORMAT_YUYV, table.data(),
                            static_cast<int64_t>(table.size()), 6, 6, 6, cls.data(), kW),
              RVK_OK);
    EXPECT_EQ(rvk_hcl_planes(in.yuyv.data(), 2 * kW, kW, kH, RVK_FORMAT_YUYV, h.data(), kW,
                             c.data(), kW, l.data(), kW),
              RVK_OK);
    auto& o = add("hcl");
    append(&o, table.data(), table.size());
    append(&o, cls.data(), cls.size());
    append(&o, h.data(), h.size());
    append(&o, c.data(), c.size());
    append(&o, l.data(), l.size());
  }
  {
    auto& o = add("histogram+otsu");
    uint32_t hist[256];
    EXPECT_EQ(rvk_histogram(in.gray.data(), kW, kW, kH, nullptr, hist), RVK_OK);
    append(&o, hist, 256);
    rvk_otsu_result r;
    r.struct_size = sizeof r;
    EXPECT_EQ(rvk_otsu_plane(in.gray.data(), kW, kW, kH, nullptr, &r), RVK_OK);
    append(&o, &r, 1);
    std::vector<uint8_t> scratch(static_cast<size_t>(rvk_histogram_scratch_bytes()));
    EXPECT_EQ(rvk_otsu_plane_with_scratch(in.gray.data(), kW, kW, kH, nullptr, &r, scratch.data(),
                                          static_cast<int64_t>(scratch.size())),
              RVK_OK);
    append(&o, &r, 1);
    for (size_t k = 0; k < in.hists.size() / 256; ++k) {
      EXPECT_EQ(rvk_otsu_histogram(&in.hists[256 * k], &r), RVK_OK);
      append(&o, &r, 1);
    }
    for (size_t k = 0; k < in.samples.size() / 20; ++k) {
      EXPECT_EQ(rvk_otsu_samples(&in.samples[20 * k], 20, &r), RVK_OK);
      append(&o, &r, 1);
    }
  }
  rvk_ball_table* t = nullptr;
  EXPECT_EQ(rvk_ball_table_create(&t), RVK_OK);
  {
    auto& o = add("ball generate");
    std::vector<uint8_t> bits(RVK_BALL_PATTERN_COUNT / 8);
    EXPECT_EQ(rvk_ball_table_generate(t, nullptr, &small_grid(), rvk_test::test_threads(2), nullptr,
                                      nullptr),
              RVK_OK);
    EXPECT_EQ(rvk_ball_table_bits(t, bits.data(), static_cast<int64_t>(bits.size())), RVK_OK);
    append(&o, bits.data(), bits.size());
    const rvk_ball_texture tex = {sizeof(rvk_ball_texture), 64, 32, 0, in.texture.data(), 64};
    EXPECT_EQ(rvk_ball_table_generate(t, &tex, &small_grid(), rvk_test::test_threads(2), nullptr,
                                      nullptr),
              RVK_OK);
    EXPECT_EQ(rvk_ball_table_bits(t, bits.data(), static_cast<int64_t>(bits.size())), RVK_OK);
    append(&o, bits.data(), bits.size());
    std::vector<uint8_t> saved(RVK_BALL_TABLE_BYTES);
    int64_t n = 0;
    EXPECT_EQ(rvk_ball_table_save(t, saved.data(), RVK_BALL_TABLE_BYTES, &n), RVK_OK);
    append(&o, saved.data(), saved.size());
    EXPECT_EQ(rvk_ball_table_load(t, saved.data(), n), RVK_OK);
  }
  {
    std::vector<rvk_ball_check_result> r(in.cands.size());
    for (auto& e : r) e.struct_size = sizeof e;
    EXPECT_EQ(rvk_ball_check_batch(in.gray.data(), kW, kW, kH, t, in.cands.data(),
                                   static_cast<int32_t>(in.cands.size()), nullptr, r.data()),
              RVK_OK);
    append(&add("ball check (image model)"), r.data(), r.size());
    EXPECT_EQ(
        rvk_ball_check_camera_batch(in.gray.data(), kW, kW, kH, t, &in.cam, in.cands3.data(),
                                    static_cast<int32_t>(in.cands3.size()), nullptr, r.data()),
        RVK_OK);
    append(&add("ball check (camera model)"), r.data(), r.size());
  }
  rvk_ball_table_destroy(t);
  {
    std::vector<uint8_t> f(2 * 64 * 48);
    EXPECT_EQ(rvk_render_demo_frame(64, 48, f.data(), 128), RVK_OK);
    append(&add("demo frame"), f.data(), f.size());
  }
  return out;
}

// Number of differing records of `size` bytes (for the failure message).
size_t differing(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, size_t size) {
  if (a.size() != b.size()) return SIZE_MAX;
  size_t n = 0;
  for (size_t i = 0; i < a.size(); i += size)
    n += std::memcmp(&a[i], &b[i], std::min(size, a.size() - i)) != 0;
  return n;
}

TEST(FloatEnv, EveryFamilyIgnoresTheCallersRoundingModeAndFtz) {
  const Inputs in = make_inputs();
  const auto want = run_all(in);
  const int modes[4] = {FE_TONEAREST, FE_DOWNWARD, FE_UPWARD, FE_TOWARDZERO};
  const char* names[4] = {"to nearest", "downward", "upward", "towards zero"};
  for (int ftz = 0; ftz < 2; ++ftz)
    for (int m = 0; m < 4; ++m) {
      if (!ftz && m == 0) continue;
      const int saved_mode = fegetround();
      ASSERT_EQ(fesetround(modes[m]), 0);
      const uint64_t saved_ftz = set_ftz(ftz != 0);
      const uint64_t before = float_control();
      const auto got = run_all(in);
      const uint64_t after = float_control();
      const int mode_after = fegetround();
      (void)saved_ftz;
      set_ftz(false);
      fesetround(saved_mode);
      EXPECT_EQ(after, before) << "the caller's environment was not restored";
      EXPECT_EQ(mode_after, modes[m]);
      ASSERT_EQ(got.size(), want.size());
      for (size_t k = 0; k < want.size(); ++k) {
        const size_t rec = want[k].first.rfind("ball check", 0) == 0 ? sizeof(rvk_ball_check_result)
                           : want[k].first == "histogram+otsu"       ? sizeof(rvk_otsu_result)
                                                                     : 64;
        EXPECT_TRUE(got[k].second == want[k].second)
            << want[k].first << " under " << names[m] << (ftz ? " + FTZ/DAZ" : "") << ": "
            << differing(got[k].second, want[k].second, rec) << " records of " << rec
            << " bytes differ";
      }
    }
  EXPECT_EQ(fegetround(), FE_TONEAREST);
}

}  // namespace
