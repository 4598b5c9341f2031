// The bad-input matrix: every rvk_* entry point of rvk.h called with each class of bad argument
// (NULL per pointer, zero/negative/odd/huge sizes, overflowing products, short strides, overlap
// of inputs and outputs, bad enums, NaN/inf in floating parameters, out-of-range values, bad
// struct_size, damaged serialized data), checking the exact status the header documents and
// that no byte of any output, input or table changed (the documented exceptions, *written on
// RVK_ERR_BUFFER_TOO_SMALL of the save functions, are checked for their documented value).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "rvk/rvk.h"

namespace rvk_test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int W = 8, H = 4;

uint64_t fnv1a64(const uint8_t* p, size_t n) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}
uint32_t crc32(const uint8_t* p, size_t n) {
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
  }
  return ~c;
}
template <class T>
void put(std::vector<uint8_t>* v, size_t at, T x) {
  std::memcpy(v->data() + at, &x, sizeof x);
}

// Everything a call could touch: outputs live in `arena`; inputs, the ball table and the ISA
// restriction are snapshotted too.
struct Env {
  std::vector<uint8_t> yuyv = std::vector<uint8_t>(2 * W * H), gray = std::vector<uint8_t>(W * H);
  std::vector<uint8_t> arena = std::vector<uint8_t>(1 << 19, 0xA5);
  std::vector<uint8_t> hcl_table = std::vector<uint8_t>(512);  // bits 3/3/3
  std::vector<uint8_t> hcl_blob, ball_blob;
  std::vector<uint32_t> hist = std::vector<uint32_t>(256, 1);
  rvk_hcl_classes classes;
  rvk_ball_table* table = nullptr;
  rvk_ball_candidate cand{4, 2, 1};
  rvk_ball_candidate_3d cand3{0, 0, 1, 0.05};
  rvk_camera cam;
  rvk_ball_check_params bparams;
  rvk_cns_params cparams;
  rvk_split_params sparams;
  int64_t written = -7;
  std::vector<std::string> failures;

  Env() {
    for (size_t i = 0; i < yuyv.size(); ++i) yuyv[i] = static_cast<uint8_t>(i * 37 + 11);
    for (size_t i = 0; i < gray.size(); ++i) gray[i] = static_cast<uint8_t>(i * 53 + 3);
    classes.struct_size = sizeof classes;
    rvk_hcl_classes_default(&classes);
    rvk_hcl_table_build(nullptr, 3, 3, 3, 1, hcl_table.data(), 512);
    int64_t n = 0;
    rvk_hcl_table_save(nullptr, 3, 3, 3, hcl_table.data(), 512, nullptr, 0, &n);
    hcl_blob.resize(static_cast<size_t>(n));
    rvk_hcl_table_save(nullptr, 3, 3, 3, hcl_table.data(), 512, hcl_blob.data(), n, &n);
    rvk_ball_table_create(&table);
    for (uint32_t p : {1u, 77u, 0xFFFFFu}) rvk_ball_table_insert(table, p);
    ball_blob.resize(RVK_BALL_TABLE_BYTES);
    rvk_ball_table_save(table, ball_blob.data(), RVK_BALL_TABLE_BYTES, &n);
    std::memset(&cam, 0, sizeof cam);
    cam.struct_size = sizeof cam;
    cam.fx = cam.fy = 100;
    cam.cx = W / 2.0;
    cam.cy = H / 2.0;
    const double level[9] = {0, 0, 1, -1, 0, 0, 0, -1, 0};
    std::memcpy(cam.cam_to_upright, level, sizeof level);
    bparams.struct_size = sizeof bparams;
    rvk_ball_check_params_default(&bparams);
    cparams.struct_size = sizeof cparams;
    rvk_cns_params_default(&cparams);
    sparams.struct_size = sizeof sparams;
    rvk_split_params_default(&sparams);
  }
  ~Env() { rvk_ball_table_destroy(table); }
  uint8_t* out(size_t offset = 0) { return arena.data() + offset; }
  rvk_ball_check_result* result(size_t offset = 0) {
    auto* r = reinterpret_cast<rvk_ball_check_result*>(out(offset));
    return r;
  }
  // Snapshot, call, compare: records a failure for any changed byte.
  std::vector<uint8_t> table_state() {
    std::vector<uint8_t> s(RVK_BALL_PATTERN_COUNT / 8 + sizeof(rvk_ball_table_info));
    rvk_ball_table_bits(table, s.data(), RVK_BALL_PATTERN_COUNT / 8);
    rvk_ball_table_info info;
    info.struct_size = sizeof info;
    rvk_ball_table_info_get(table, &info);
    std::memcpy(s.data() + RVK_BALL_PATTERN_COUNT / 8, &info, sizeof info);
    return s;
  }
  int32_t run(const std::function<int32_t()>& call) {
    const auto a = arena, y = yuyv, g = gray, t = hcl_table, hb = hcl_blob, bb = ball_blob;
    const auto hs = hist;
    const auto ts = table_state();
    const int32_t isa = rvk_get_isa();
    const int32_t st = call();
    const char* what = a != arena ? "an output" : y != yuyv ? "the YUYV input" : g != gray ? "the gray input"
                       : t != hcl_table ? "the HCL table" : hb != hcl_blob || bb != ball_blob ? "a blob"
                       : hs != hist ? "the histogram" : ts != table_state() ? "the ball table"
                       : isa != rvk_get_isa() ? "the ISA restriction" : nullptr;
    if (what) failures.push_back(std::string(what) + " changed");
    return st;
  }
};

struct Case {
  const char* name;
  int32_t expected;
  std::function<int32_t(Env&)> call;
};

#define CASE(name, status, ...) \
  Case { name, status, [](Env& e) -> int32_t { __VA_ARGS__; } }
// The call under test, run with the snapshot check.
#define RUN(expr) return e.run([&]() -> int32_t { return (expr); })

void run_cases(const std::vector<Case>& cases) {
  for (const Case& c : cases) {
    Env e;
    const int32_t st = c.call(e);
    EXPECT_EQ(st, c.expected) << c.name << ": got " << rvk_status_string(st) << ", expected "
                              << rvk_status_string(c.expected);
    for (const std::string& f : e.failures) ADD_FAILURE() << c.name << ": " << f;
  }
}

constexpr int64_t kHuge = INT64_MAX / 2;

TEST(BadInputMatrix, CoreAndIsa) {
  EXPECT_STREQ(rvk_status_string(1), "unknown rvk status");
  EXPECT_STREQ(rvk_status_string(-18), "unknown rvk status");
  EXPECT_STREQ(rvk_status_string(INT32_MIN), "unknown rvk status");
  for (int32_t s = 0; s >= RVK_ERR_CANCELLED; --s) EXPECT_STRNE(rvk_status_string(s), "unknown rvk status");
  EXPECT_STREQ(rvk_isa_name(3), "unknown");
  EXPECT_STREQ(rvk_isa_name(-1), "unknown");
  EXPECT_STREQ(rvk_isa_name(32), "unknown");
  EXPECT_NE(rvk_version_string(), nullptr);
  EXPECT_EQ(rvk_abi_version(), RVK_ABI_VERSION);
  EXPECT_EQ(rvk_isas_supported() & ~rvk_isas_compiled(), 0u);
  EXPECT_NE(rvk_isas_supported() & RVK_ISA_PORTABLE, 0u);
  run_cases({
      CASE("set_isa 3 (two bits)", RVK_ERR_BAD_PARAM, RUN(rvk_set_isa(3))),
      CASE("set_isa -1", RVK_ERR_BAD_PARAM, RUN(rvk_set_isa(-1))),
      CASE("set_isa 32", RVK_ERR_BAD_PARAM, RUN(rvk_set_isa(32))),
      CASE("kernel_isas 0", RVK_ERR_BAD_PARAM, RUN(rvk_kernel_isas(0))),
      CASE("kernel_isas 10", RVK_ERR_BAD_PARAM, RUN(rvk_kernel_isas(10))),
      CASE("set_isa INT32_MIN", RVK_ERR_BAD_PARAM, RUN(rvk_set_isa(INT32_MIN))),
      CASE("selected_isa 0", RVK_ERR_BAD_PARAM, RUN(rvk_selected_isa(0))),
      CASE("selected_isa 10", RVK_ERR_BAD_PARAM, RUN(rvk_selected_isa(10))),
      CASE("selected_isa -1", RVK_ERR_BAD_PARAM, RUN(rvk_selected_isa(-1))),
  });
  // An ISA that is not supported here: refused, restriction unchanged.
  for (int32_t isa : {RVK_ISA_SSSE3, RVK_ISA_AVX2, RVK_ISA_NEON, RVK_ISA_AVX512}) {
    if (rvk_isas_supported() & static_cast<uint32_t>(isa)) continue;
    Env e;
    EXPECT_EQ(e.run([&] { return rvk_set_isa(isa); }), RVK_ERR_UNSUPPORTED_ISA) << rvk_isa_name(isa);
    EXPECT_TRUE(e.failures.empty());
  }
}

// The functions that fill a caller's struct read its struct_size: outside the rule of rvk.h they
// refuse and write nothing (the arena's own 0xA5A5A5A5 included).
TEST(BadInputMatrix, FillFunctions) {
#define FILL_CASES(label, T, CALL)                                                                 \
  CASE(label " size 0xA5A5A5A5", RVK_ERR_BAD_STRUCT_SIZE, RUN(CALL(reinterpret_cast<T*>(e.out())))), \
  CASE(label " size 0", RVK_ERR_BAD_STRUCT_SIZE, put(&e.arena, 0, uint32_t{0});                      \
       RUN(CALL(reinterpret_cast<T*>(e.out())))),                                                  \
  CASE(label " size 2", RVK_ERR_BAD_STRUCT_SIZE, put(&e.arena, 0, uint32_t{2});                      \
       RUN(CALL(reinterpret_cast<T*>(e.out())))),                                                  \
  CASE(label " size sizeof + 8", RVK_ERR_BAD_STRUCT_SIZE,                                           \
       put(&e.arena, 0, static_cast<uint32_t>(sizeof(T) + 8)); RUN(CALL(reinterpret_cast<T*>(e.out())))), \
  CASE(label " size 6", RVK_ERR_BAD_STRUCT_SIZE, put(&e.arena, 0, uint32_t{6});                      \
       RUN(CALL(reinterpret_cast<T*>(e.out()))))
#define GRID_PRESET(g) rvk_ball_grid_preset(RVK_BALL_GRID_BHUMAN2016, g)
#define INFO_GET(i) rvk_ball_table_info_get(e.table, i)
  run_cases({
      FILL_CASES("split_params_default", rvk_split_params, rvk_split_params_default),
      FILL_CASES("cns_params_default", rvk_cns_params, rvk_cns_params_default),
      FILL_CASES("hcl_classes_default", rvk_hcl_classes, rvk_hcl_classes_default),
      FILL_CASES("ball_check_params_default", rvk_ball_check_params, rvk_ball_check_params_default),
      FILL_CASES("ball_grid_preset", rvk_ball_grid, GRID_PRESET),
      FILL_CASES("ball_table_info_get", rvk_ball_table_info, INFO_GET),
      // doubles inside: a size that ends inside one; the classes: too small for the five defaults
      CASE("ball_check_params_default size 12", RVK_ERR_BAD_STRUCT_SIZE, put(&e.arena, 0, uint32_t{12});
           RUN(rvk_ball_check_params_default(reinterpret_cast<rvk_ball_check_params*>(e.out())))),
      CASE("hcl_classes_default 4 entries", RVK_ERR_BAD_STRUCT_SIZE,
           put(&e.arena, 0, static_cast<uint32_t>(offsetof(rvk_hcl_classes, classes) + 4 * sizeof(rvk_hcl_class)));
           RUN(rvk_hcl_classes_default(reinterpret_cast<rvk_hcl_classes*>(e.out())))),
      CASE("hcl_classes_default size 4", RVK_ERR_BAD_STRUCT_SIZE, put(&e.arena, 0, uint32_t{4});
           RUN(rvk_hcl_classes_default(reinterpret_cast<rvk_hcl_classes*>(e.out())))),
      CASE("grid_preset 0 before the size", RVK_ERR_BAD_PARAM, RUN(rvk_ball_grid_preset(0, reinterpret_cast<rvk_ball_grid*>(e.out())))),
  });
#undef INFO_GET
#undef GRID_PRESET
#undef FILL_CASES
}

TEST(BadInputMatrix, Split) {
#define SPLIT(src, ss, w, h, fmt, p, g, gs) rvk_yuv422_split(src, ss, w, h, fmt, p, g, gs, nullptr, 0, nullptr, 0, nullptr, 0)
  run_cases({
      CASE("params_default NULL", RVK_ERR_NULL_POINTER, RUN(rvk_split_params_default(nullptr))),
      CASE("NULL src", RVK_ERR_NULL_POINTER, RUN(SPLIT(nullptr, 2 * W, W, H, 1, nullptr, e.out(), W))),
      CASE("no output", RVK_ERR_NO_OUTPUT, RUN(SPLIT(e.yuyv.data(), 2 * W, W, H, 1, nullptr, nullptr, W))),
      CASE("zero width", RVK_ERR_BAD_SIZE, RUN(SPLIT(e.yuyv.data(), 2 * W, 0, H, 1, nullptr, e.out(), W))),
      CASE("negative height", RVK_ERR_BAD_SIZE, RUN(SPLIT(e.yuyv.data(), 2 * W, W, -1, 1, nullptr, e.out(), W))),
      CASE("odd width", RVK_ERR_ODD_WIDTH, RUN(SPLIT(e.yuyv.data(), 2 * W, W - 1, H, 1, nullptr, e.out(), W))),
      CASE("huge odd width", RVK_ERR_ODD_WIDTH, RUN(SPLIT(e.yuyv.data(), kHuge, INT32_MAX, H, 1, nullptr, e.out(), kHuge))),
      CASE("short src stride", RVK_ERR_STRIDE_TOO_SMALL, RUN(SPLIT(e.yuyv.data(), 2 * W - 1, W, H, 1, nullptr, e.out(), W))),
      CASE("negative stride", RVK_ERR_STRIDE_TOO_SMALL, RUN(SPLIT(e.yuyv.data(), -2 * W, W, H, 1, nullptr, e.out(), W))),
      CASE("short output stride", RVK_ERR_STRIDE_TOO_SMALL, RUN(SPLIT(e.yuyv.data(), 2 * W, W, H, 1, nullptr, e.out(), W - 1))),
      CASE("overflowing span", RVK_ERR_SIZE_OVERFLOW, RUN(SPLIT(e.yuyv.data(), kHuge, W, H, 1, nullptr, e.out(), W))),
      CASE("overflowing rows", RVK_ERR_SIZE_OVERFLOW, RUN(SPLIT(e.yuyv.data(), INT64_MAX / 1000, W, INT32_MAX, 1, nullptr, e.out(), W))),
      CASE("format 0", RVK_ERR_BAD_FORMAT, RUN(SPLIT(e.yuyv.data(), 2 * W, W, H, 0, nullptr, e.out(), W))),
      CASE("format -1", RVK_ERR_BAD_FORMAT, RUN(SPLIT(e.yuyv.data(), 2 * W, W, H, -1, nullptr, e.out(), W))),
      CASE("struct_size 6", RVK_ERR_BAD_STRUCT_SIZE, e.sparams.struct_size = 6; RUN(SPLIT(e.yuyv.data(), 2 * W, W, H, 1, &e.sparams, e.out(), W))),
      CASE("struct_size larger", RVK_ERR_BAD_STRUCT_SIZE, e.sparams.struct_size = sizeof e.sparams + 4; RUN(SPLIT(e.yuyv.data(), 2 * W, W, H, 1, &e.sparams, e.out(), W))),
      CASE("saturation 257", RVK_ERR_BAD_PARAM, e.sparams.max_non_color_saturation = 257; RUN(SPLIT(e.yuyv.data(), 2 * W, W, H, 1, &e.sparams, e.out(), W))),
      CASE("hue min -1", RVK_ERR_BAD_PARAM, e.sparams.field_hue_min = -1; RUN(SPLIT(e.yuyv.data(), 2 * W, W, H, 1, &e.sparams, e.out(), W))),
      CASE("output inside input", RVK_ERR_OVERLAP, RUN(SPLIT(e.yuyv.data(), 2 * W, W, H, 1, nullptr, e.yuyv.data() + 5, W))),
      CASE("two outputs overlap", RVK_ERR_OVERLAP, RUN(rvk_yuv422_split(e.yuyv.data(), 2 * W, W, H, 1, nullptr, e.out(), W, nullptr, 0, e.out(W * H - 1), W, nullptr, 0))),
  });
#undef SPLIT
}

TEST(BadInputMatrix, HclSizeAndBuild) {
  run_cases({
      CASE("classes_default NULL", RVK_ERR_NULL_POINTER, RUN(rvk_hcl_classes_default(nullptr))),
      CASE("size NULL", RVK_ERR_NULL_POINTER, RUN(rvk_hcl_table_size(3, 3, 3, nullptr))),
      CASE("size bits 0", RVK_ERR_BAD_PARAM, RUN(rvk_hcl_table_size(0, 3, 3, reinterpret_cast<int64_t*>(e.out())))),
      CASE("size bits 9", RVK_ERR_BAD_PARAM, RUN(rvk_hcl_table_size(3, 9, 3, reinterpret_cast<int64_t*>(e.out())))),
      CASE("size bits -1", RVK_ERR_BAD_PARAM, RUN(rvk_hcl_table_size(3, 3, -1, reinterpret_cast<int64_t*>(e.out())))),
      CASE("size bits INT32_MIN", RVK_ERR_BAD_PARAM, RUN(rvk_hcl_table_size(INT32_MIN, 8, 8, reinterpret_cast<int64_t*>(e.out())))),
      CASE("build NULL table", RVK_ERR_NULL_POINTER, RUN(rvk_hcl_table_build(nullptr, 3, 3, 3, 1, nullptr, 512))),
      CASE("build NULL table before bad bits", RVK_ERR_NULL_POINTER, RUN(rvk_hcl_table_build(nullptr, 0, 3, 3, 1, nullptr, 512))),
      CASE("build bits 0", RVK_ERR_BAD_PARAM, RUN(rvk_hcl_table_build(nullptr, 0, 3, 3, 1, e.out(), 512))),
      CASE("build bits 9", RVK_ERR_BAD_PARAM, RUN(rvk_hcl_table_build(nullptr, 9, 1, 1, 1, e.out(), 1 << 11))),
      CASE("build table one short", RVK_ERR_BUFFER_TOO_SMALL, RUN(rvk_hcl_table_build(nullptr, 3, 3, 3, 1, e.out(), 511))),
      CASE("build table_bytes negative", RVK_ERR_BUFFER_TOO_SMALL, RUN(rvk_hcl_table_build(nullptr, 3, 3, 3, 1, e.out(), -1))),
      CASE("build struct_size 0", RVK_ERR_BAD_STRUCT_SIZE, e.classes.struct_size = 0; RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
      CASE("build struct_size odd", RVK_ERR_BAD_STRUCT_SIZE, e.classes.struct_size = 37; RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
      CASE("build struct_size larger", RVK_ERR_BAD_STRUCT_SIZE, e.classes.struct_size = sizeof e.classes + 4; RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
      CASE("build struct_size short of count", RVK_ERR_BAD_STRUCT_SIZE, e.classes.struct_size = 8 + 4 * sizeof(rvk_hcl_class); RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
      CASE("build count -1", RVK_ERR_BAD_PARAM, e.classes.count = -1; RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
      CASE("build count 16", RVK_ERR_BAD_PARAM, e.classes.count = 16; RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
      CASE("build id 0", RVK_ERR_BAD_PARAM, e.classes.classes[2].id = 0; RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
      CASE("build id 16", RVK_ERR_BAD_PARAM, e.classes.classes[4].id = 16; RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
      CASE("build h_max 256", RVK_ERR_BAD_PARAM, e.classes.classes[0].h_max = 256; RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
      CASE("build h_min -1", RVK_ERR_BAD_PARAM, e.classes.classes[0].h_min = -1; RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
      CASE("build c_min > c_max", RVK_ERR_BAD_PARAM, e.classes.classes[1].c_min = 31; RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
      CASE("build l_min > l_max", RVK_ERR_BAD_PARAM, e.classes.classes[1].l_min = 61; RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
      CASE("build l_max 256", RVK_ERR_BAD_PARAM, e.classes.classes[3].l_max = 256; RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
      CASE("build threads -1", RVK_ERR_BAD_PARAM, RUN(rvk_hcl_table_build(nullptr, 3, 3, 3, -1, e.out(), 512))),
      CASE("build threads 65", RVK_ERR_BAD_PARAM, RUN(rvk_hcl_table_build(nullptr, 3, 3, 3, 65, e.out(), 512))),
      CASE("build classes inside the table", RVK_ERR_OVERLAP,
           reinterpret_cast<rvk_hcl_classes*>(e.out(64))->struct_size = sizeof(rvk_hcl_classes);
           rvk_hcl_classes_default(reinterpret_cast<rvk_hcl_classes*>(e.out(64)));
           RUN(rvk_hcl_table_build(reinterpret_cast<rvk_hcl_classes*>(e.out(64)), 6, 3, 3, 1, e.out(), 1 << 12))),
  });
}

TEST(BadInputMatrix, HclApplyAndPlanes) {
#define APPLY(src, ss, w, h, fmt, tab, tb, by, dst, ds) rvk_hcl_apply(src, ss, w, h, fmt, tab, tb, by, 3, 3, dst, ds)
#define PLANES(src, ss, w, h, fmt, a, as, b, bs) rvk_hcl_planes(src, ss, w, h, fmt, a, as, b, bs, nullptr, 0)
  run_cases({
      CASE("apply NULL src", RVK_ERR_NULL_POINTER, RUN(APPLY(nullptr, 2 * W, W, H, 1, e.hcl_table.data(), 512, 3, e.out(), W))),
      CASE("apply NULL table", RVK_ERR_NULL_POINTER, RUN(APPLY(e.yuyv.data(), 2 * W, W, H, 1, nullptr, 512, 3, e.out(), W))),
      CASE("apply NULL dst", RVK_ERR_NULL_POINTER, RUN(APPLY(e.yuyv.data(), 2 * W, W, H, 1, e.hcl_table.data(), 512, 3, nullptr, W))),
      CASE("apply zero width", RVK_ERR_BAD_SIZE, RUN(APPLY(e.yuyv.data(), 2 * W, 0, H, 1, e.hcl_table.data(), 512, 3, e.out(), W))),
      CASE("apply negative height", RVK_ERR_BAD_SIZE, RUN(APPLY(e.yuyv.data(), 2 * W, W, -4, 1, e.hcl_table.data(), 512, 3, e.out(), W))),
      CASE("apply odd width", RVK_ERR_ODD_WIDTH, RUN(APPLY(e.yuyv.data(), 2 * W, 7, H, 1, e.hcl_table.data(), 512, 3, e.out(), W))),
      CASE("apply short src stride", RVK_ERR_STRIDE_TOO_SMALL, RUN(APPLY(e.yuyv.data(), W, W, H, 1, e.hcl_table.data(), 512, 3, e.out(), W))),
      CASE("apply short dst stride", RVK_ERR_STRIDE_TOO_SMALL, RUN(APPLY(e.yuyv.data(), 2 * W, W, H, 1, e.hcl_table.data(), 512, 3, e.out(), W - 1))),
      CASE("apply overflow", RVK_ERR_SIZE_OVERFLOW, RUN(APPLY(e.yuyv.data(), kHuge, W, H, 1, e.hcl_table.data(), 512, 3, e.out(), W))),
      CASE("apply format 3", RVK_ERR_BAD_FORMAT, RUN(APPLY(e.yuyv.data(), 2 * W, W, H, 3, e.hcl_table.data(), 512, 3, e.out(), W))),
      CASE("apply bits 0", RVK_ERR_BAD_PARAM, RUN(APPLY(e.yuyv.data(), 2 * W, W, H, 1, e.hcl_table.data(), 512, 0, e.out(), W))),
      CASE("apply bits 9", RVK_ERR_BAD_PARAM, RUN(APPLY(e.yuyv.data(), 2 * W, W, H, 1, e.hcl_table.data(), 512, 9, e.out(), W))),
      CASE("apply table short", RVK_ERR_BUFFER_TOO_SMALL, RUN(APPLY(e.yuyv.data(), 2 * W, W, H, 1, e.hcl_table.data(), 511, 3, e.out(), W))),
      CASE("apply dst inside src", RVK_ERR_OVERLAP, RUN(APPLY(e.yuyv.data(), 2 * W, W, H, 1, e.hcl_table.data(), 512, 3, e.yuyv.data() + 3, W))),
      CASE("apply dst inside table", RVK_ERR_OVERLAP, RUN(APPLY(e.yuyv.data(), 2 * W, W, H, 1, e.hcl_table.data(), 512, 3, e.hcl_table.data() + 480, W))),
      CASE("planes NULL src", RVK_ERR_NULL_POINTER, RUN(PLANES(nullptr, 2 * W, W, H, 1, e.out(), W, nullptr, 0))),
      CASE("planes no output", RVK_ERR_NO_OUTPUT, RUN(PLANES(e.yuyv.data(), 2 * W, W, H, 1, nullptr, W, nullptr, 0))),
      CASE("planes zero height", RVK_ERR_BAD_SIZE, RUN(PLANES(e.yuyv.data(), 2 * W, W, 0, 1, e.out(), W, nullptr, 0))),
      CASE("planes negative width", RVK_ERR_BAD_SIZE, RUN(PLANES(e.yuyv.data(), 2 * W, -8, H, 1, e.out(), W, nullptr, 0))),
      CASE("planes odd width", RVK_ERR_ODD_WIDTH, RUN(PLANES(e.yuyv.data(), 2 * W, 5, H, 1, e.out(), W, nullptr, 0))),
      CASE("planes short stride", RVK_ERR_STRIDE_TOO_SMALL, RUN(PLANES(e.yuyv.data(), 2 * W, W, H, 1, e.out(), W, e.out(100), 3))),
      CASE("planes overflow", RVK_ERR_SIZE_OVERFLOW, RUN(PLANES(e.yuyv.data(), 2 * W, W, H, 1, e.out(), kHuge, nullptr, 0))),
      CASE("planes format 0", RVK_ERR_BAD_FORMAT, RUN(PLANES(e.yuyv.data(), 2 * W, W, H, 0, e.out(), W, nullptr, 0))),
      CASE("planes output inside input", RVK_ERR_OVERLAP, RUN(PLANES(e.yuyv.data(), 2 * W, W, H, 1, e.yuyv.data() + 30, W, nullptr, 0))),
      CASE("planes outputs overlap", RVK_ERR_OVERLAP, RUN(PLANES(e.yuyv.data(), 2 * W, W, H, 1, e.out(), W, e.out(31), W))),
  });
#undef APPLY
#undef PLANES
}

TEST(BadInputMatrix, HclSaveAndLoad) {
  // Damaged copies of a valid saved table (3/3/3, 640 bytes), with the CRC fixed where asked.
  static auto damaged = [](Env& e, size_t at, uint8_t value, bool fix_crc) {
    std::vector<uint8_t> b = e.hcl_blob;
    b[at] = value;
    if (fix_crc) put(&b, b.size() - 4, crc32(b.data(), b.size() - 4));
    return b;
  };
#define LOAD(buf, n) rvk_hcl_table_load(buf, n, reinterpret_cast<rvk_hcl_classes*>(e.out()), \
                                        reinterpret_cast<int32_t*>(e.out(1024)), reinterpret_cast<int32_t*>(e.out(1028)), \
                                        reinterpret_cast<int32_t*>(e.out(1032)), e.out(2048), 512)
#define SAVE(cls, by, tab, tb, buf, bb, wr) rvk_hcl_table_save(cls, by, 3, 3, tab, tb, buf, bb, wr)
  static constexpr int64_t blob = 128 + 512;
  run_cases({
      CASE("save NULL table", RVK_ERR_NULL_POINTER, RUN(SAVE(nullptr, 3, nullptr, 512, e.out(), blob, &e.written))),
      CASE("save NULL written", RVK_ERR_NULL_POINTER, RUN(SAVE(nullptr, 3, e.hcl_table.data(), 512, e.out(), blob, nullptr))),
      CASE("save bits 0", RVK_ERR_BAD_PARAM, RUN(SAVE(nullptr, 0, e.hcl_table.data(), 512, e.out(), blob, &e.written))),
      CASE("save table short", RVK_ERR_BUFFER_TOO_SMALL, RUN(SAVE(nullptr, 3, e.hcl_table.data(), 511, e.out(), blob, &e.written))),
      CASE("save struct_size 2", RVK_ERR_BAD_STRUCT_SIZE, e.classes.struct_size = 2; RUN(SAVE(&e.classes, 3, e.hcl_table.data(), 512, e.out(), blob, &e.written))),
      CASE("save class bound 300", RVK_ERR_BAD_PARAM, e.classes.classes[0].c_max = 300; RUN(SAVE(&e.classes, 3, e.hcl_table.data(), 512, e.out(), blob, &e.written))),
      CASE("save cell 16", RVK_ERR_BAD_PARAM, e.hcl_table[77] = 16; RUN(SAVE(nullptr, 3, e.hcl_table.data(), 512, e.out(), blob, &e.written))),
      CASE("save buf one short (writes *written)", RVK_ERR_BUFFER_TOO_SMALL,
           const int32_t st = e.run([&] { return SAVE(nullptr, 3, e.hcl_table.data(), 512, e.out(), blob - 1, &e.written); });
           if (e.written != blob) e.failures.push_back("*written is not the size needed"); return st),
      CASE("save buf overlaps table", RVK_ERR_OVERLAP, std::memcpy(e.out(), e.hcl_table.data(), 512);
           RUN(SAVE(nullptr, 3, e.out(), 512, e.out(100), blob, &e.written))),
      CASE("save buf overlaps classes", RVK_ERR_OVERLAP, std::memcpy(e.out(), &e.classes, sizeof e.classes);
           RUN(SAVE(reinterpret_cast<rvk_hcl_classes*>(e.out()), 3, e.hcl_table.data(), 512, e.out(8), blob, &e.written))),
      CASE("save buf overlaps written", RVK_ERR_OVERLAP, RUN(SAVE(nullptr, 3, e.hcl_table.data(), 512, e.out(), blob, reinterpret_cast<int64_t*>(e.out(16))))),
      CASE("load NULL buf", RVK_ERR_NULL_POINTER, RUN(LOAD(nullptr, blob))),
      CASE("load 0 bytes", RVK_ERR_CORRUPT_DATA, RUN(LOAD(e.hcl_blob.data(), 0))),
      CASE("load -1 bytes", RVK_ERR_CORRUPT_DATA, RUN(LOAD(e.hcl_blob.data(), -1))),
      CASE("load 3 bytes of the magic", RVK_ERR_CORRUPT_DATA, RUN(LOAD(e.hcl_blob.data(), 3))),
      CASE("load wrong magic", RVK_ERR_INCOMPATIBLE_DATA, const auto b = damaged(e, 2, 'x', true); RUN(LOAD(b.data(), blob))),
      CASE("load version 2", RVK_ERR_INCOMPATIBLE_DATA, const auto b = damaged(e, 6, 2, true); RUN(LOAD(b.data(), blob))),
      CASE("load truncated", RVK_ERR_CORRUPT_DATA, RUN(LOAD(e.hcl_blob.data(), blob - 1))),
      CASE("load header only", RVK_ERR_CORRUPT_DATA, RUN(LOAD(e.hcl_blob.data(), 100))),
      CASE("load trailing byte", RVK_ERR_CORRUPT_DATA, std::vector<uint8_t> b = e.hcl_blob; b.push_back(0); RUN(LOAD(b.data(), blob + 1))),
      CASE("load checksum", RVK_ERR_CORRUPT_DATA, const auto b = damaged(e, 300, 9, false); RUN(LOAD(b.data(), blob))),
      CASE("load bits 0", RVK_ERR_CORRUPT_DATA, const auto b = damaged(e, 8, 0, true); RUN(LOAD(b.data(), blob))),
      CASE("load bits changed", RVK_ERR_CORRUPT_DATA, const auto b = damaged(e, 8, 4, true); RUN(LOAD(b.data(), blob))),
      CASE("load cell count", RVK_ERR_CORRUPT_DATA, const auto b = damaged(e, 121, 9, true); RUN(LOAD(b.data(), blob))),
      CASE("load class count 16", RVK_ERR_CORRUPT_DATA, const auto b = damaged(e, 11, 16, true); RUN(LOAD(b.data(), blob))),
      CASE("load class id 0", RVK_ERR_CORRUPT_DATA, const auto b = damaged(e, 12, 0, true); RUN(LOAD(b.data(), blob))),
      CASE("load c_min > c_max", RVK_ERR_CORRUPT_DATA, const auto b = damaged(e, 15, 200, true); RUN(LOAD(b.data(), blob))),
      CASE("load unused class entry", RVK_ERR_CORRUPT_DATA, const auto b = damaged(e, 12 + 7 * 9, 1, true); RUN(LOAD(b.data(), blob))),
      CASE("load reserved byte", RVK_ERR_CORRUPT_DATA, const auto b = damaged(e, 118, 1, true); RUN(LOAD(b.data(), blob))),
      CASE("load cell 16", RVK_ERR_CORRUPT_DATA, const auto b = damaged(e, 124 + 5, 16, true); RUN(LOAD(b.data(), blob))),
      CASE("load classes struct_size", RVK_ERR_BAD_STRUCT_SIZE, put(&e.arena, 0, uint32_t{8}); RUN(LOAD(e.hcl_blob.data(), blob))),
      CASE("load table short", RVK_ERR_BUFFER_TOO_SMALL,
           RUN(rvk_hcl_table_load(e.hcl_blob.data(), blob, nullptr, nullptr, nullptr, nullptr, e.out(), 511))),
      CASE("load table overlaps buf", RVK_ERR_OVERLAP, std::memcpy(e.out(), e.hcl_blob.data(), blob);
           RUN(rvk_hcl_table_load(e.out(), blob, nullptr, nullptr, nullptr, nullptr, e.out(600), 512))),
      CASE("load bits_y overlaps buf", RVK_ERR_OVERLAP, std::memcpy(e.out(), e.hcl_blob.data(), blob);
           RUN(rvk_hcl_table_load(e.out(), blob, nullptr, reinterpret_cast<int32_t*>(e.out(636)), nullptr, nullptr, nullptr, 0))),
      CASE("load bits_y == bits_u", RVK_ERR_OVERLAP,
           RUN(rvk_hcl_table_load(e.hcl_blob.data(), blob, nullptr, reinterpret_cast<int32_t*>(e.out()), reinterpret_cast<int32_t*>(e.out()), nullptr, nullptr, 0))),
      CASE("load classes overlap table", RVK_ERR_OVERLAP, put(&e.arena, 0, uint32_t{sizeof(rvk_hcl_classes)});
           RUN(rvk_hcl_table_load(e.hcl_blob.data(), blob, reinterpret_cast<rvk_hcl_classes*>(e.out()), nullptr, nullptr, nullptr, e.out(64), 512))),
  });
#undef LOAD
#undef SAVE
}

TEST(BadInputMatrix, Cns) {
  static const rvk_rect r1{1, 1, 4, 2};
  run_cases({
      CASE("params_default NULL", RVK_ERR_NULL_POINTER, RUN(rvk_cns_params_default(nullptr))),
      CASE("NULL src", RVK_ERR_NULL_POINTER, RUN(rvk_cns(nullptr, W, W, H, nullptr, e.out(), 2 * W))),
      CASE("NULL dst", RVK_ERR_NULL_POINTER, RUN(rvk_cns(e.gray.data(), W, W, H, nullptr, nullptr, 2 * W))),
      CASE("zero width", RVK_ERR_BAD_SIZE, RUN(rvk_cns(e.gray.data(), W, 0, H, nullptr, e.out(), 2 * W))),
      CASE("negative height", RVK_ERR_BAD_SIZE, RUN(rvk_cns(e.gray.data(), W, W, INT32_MIN, nullptr, e.out(), 2 * W))),
      CASE("short src stride", RVK_ERR_STRIDE_TOO_SMALL, RUN(rvk_cns(e.gray.data(), W - 1, W, H, nullptr, e.out(), 2 * W))),
      CASE("short dst stride", RVK_ERR_STRIDE_TOO_SMALL, RUN(rvk_cns(e.gray.data(), W, W, H, nullptr, e.out(), 2 * W - 1))),
      CASE("negative dst stride", RVK_ERR_STRIDE_TOO_SMALL, RUN(rvk_cns(e.gray.data(), W, W, H, nullptr, e.out(), -2 * W))),
      CASE("huge width, stride too small", RVK_ERR_STRIDE_TOO_SMALL, RUN(rvk_cns(e.gray.data(), INT32_MAX, INT32_MAX, H, nullptr, e.out(), INT32_MAX))),
      CASE("overflow", RVK_ERR_SIZE_OVERFLOW, RUN(rvk_cns(e.gray.data(), kHuge, W, H, nullptr, e.out(), 2 * W))),
      CASE("dst overflow", RVK_ERR_SIZE_OVERFLOW, RUN(rvk_cns(e.gray.data(), W, W, INT32_MAX, nullptr, e.out(), INT64_MAX / 1000))),
      CASE("struct_size 0", RVK_ERR_BAD_STRUCT_SIZE, e.cparams.struct_size = 0; RUN(rvk_cns(e.gray.data(), W, W, H, &e.cparams, e.out(), 2 * W))),
      CASE("struct_size 5", RVK_ERR_BAD_STRUCT_SIZE, e.cparams.struct_size = 5; RUN(rvk_cns(e.gray.data(), W, W, H, &e.cparams, e.out(), 2 * W))),
      CASE("struct_size 12", RVK_ERR_BAD_STRUCT_SIZE, e.cparams.struct_size = 12; RUN(rvk_cns(e.gray.data(), W, W, H, &e.cparams, e.out(), 2 * W))),
      CASE("min_contrast -1", RVK_ERR_BAD_PARAM, e.cparams.min_contrast = -1; RUN(rvk_cns(e.gray.data(), W, W, H, &e.cparams, e.out(), 2 * W))),
      CASE("min_contrast 256", RVK_ERR_BAD_PARAM, e.cparams.min_contrast = 256; RUN(rvk_cns(e.gray.data(), W, W, H, &e.cparams, e.out(), 2 * W))),
      CASE("dst inside src", RVK_ERR_OVERLAP, RUN(rvk_cns(e.gray.data(), W, W, 1, nullptr, e.gray.data() + 4, 2 * W))),
      CASE("rois NULL src", RVK_ERR_NULL_POINTER, RUN(rvk_cns_rois(nullptr, W, W, H, nullptr, &r1, 1, e.out(), 2 * W))),
      CASE("rois NULL dst", RVK_ERR_NULL_POINTER, RUN(rvk_cns_rois(e.gray.data(), W, W, H, nullptr, &r1, 1, nullptr, 2 * W))),
      CASE("rois NULL rects", RVK_ERR_NULL_POINTER, RUN(rvk_cns_rois(e.gray.data(), W, W, H, nullptr, nullptr, 1, e.out(), 2 * W))),
      CASE("rois count 0, NULL rects (OK)", RVK_OK, RUN(rvk_cns_rois(e.gray.data(), W, W, H, nullptr, nullptr, 0, e.out(), 2 * W))),
      CASE("rois count -1", RVK_ERR_BAD_SIZE, RUN(rvk_cns_rois(e.gray.data(), W, W, H, nullptr, &r1, -1, e.out(), 2 * W))),
      CASE("rois zero width", RVK_ERR_BAD_SIZE, RUN(rvk_cns_rois(e.gray.data(), W, 0, H, nullptr, &r1, 1, e.out(), 2 * W))),
      CASE("rois short dst stride", RVK_ERR_STRIDE_TOO_SMALL, RUN(rvk_cns_rois(e.gray.data(), W, W, H, nullptr, &r1, 1, e.out(), W))),
      CASE("rois overflow", RVK_ERR_SIZE_OVERFLOW, RUN(rvk_cns_rois(e.gray.data(), kHuge, W, H, nullptr, &r1, 1, e.out(), 2 * W))),
      CASE("rois struct_size larger", RVK_ERR_BAD_STRUCT_SIZE, e.cparams.struct_size = 16; RUN(rvk_cns_rois(e.gray.data(), W, W, H, &e.cparams, &r1, 1, e.out(), 2 * W))),
      CASE("rois min_contrast 1000", RVK_ERR_BAD_PARAM, e.cparams.min_contrast = 1000; RUN(rvk_cns_rois(e.gray.data(), W, W, H, &e.cparams, &r1, 1, e.out(), 2 * W))),
      CASE("rois rect width -1", RVK_ERR_BAD_PARAM, const rvk_rect r[2] = {{0, 0, 2, 2}, {1, 1, -1, 2}};
           RUN(rvk_cns_rois(e.gray.data(), W, W, H, nullptr, r, 2, e.out(), 2 * W))),
      CASE("rois rect height INT32_MIN", RVK_ERR_BAD_PARAM, const rvk_rect r{0, 0, 2, INT32_MIN};
           RUN(rvk_cns_rois(e.gray.data(), W, W, H, nullptr, &r, 1, e.out(), 2 * W))),
      CASE("rois dst inside src", RVK_ERR_OVERLAP, RUN(rvk_cns_rois(e.gray.data(), W, W, 1, nullptr, &r1, 1, e.gray.data() + 1, 2 * W))),
      CASE("rois rects inside dst", RVK_ERR_OVERLAP, std::memcpy(e.out(40), &r1, sizeof r1);
           RUN(rvk_cns_rois(e.gray.data(), W, W, H, nullptr, reinterpret_cast<const rvk_rect*>(e.out(40)), 1, e.out(), 2 * W))),
  });
}

TEST(BadInputMatrix, HistogramAndOtsu) {
  static auto res = [](Env& e, uint32_t size = sizeof(rvk_otsu_result)) {
    put(&e.arena, 0, size);
    return reinterpret_cast<rvk_otsu_result*>(e.out());
  };
  static auto hist_out = [](Env& e) { return reinterpret_cast<uint32_t*>(e.out(4096)); };
  // Scratch for the *_with_scratch variants, inside the arena (at an odd offset: any alignment).
  static const int64_t kScratch = rvk_histogram_scratch_bytes();
  constexpr size_t kScratchAt = 200001;
  ASSERT_LE(kScratchAt + static_cast<size_t>(kScratch), size_t{1} << 19);
  static auto scratch = [](Env& e) { return static_cast<void*>(e.out(kScratchAt)); };
  run_cases({
      CASE("hist NULL src", RVK_ERR_NULL_POINTER, RUN(rvk_histogram(nullptr, W, W, H, nullptr, hist_out(e)))),
      CASE("hist NULL hist", RVK_ERR_NULL_POINTER, RUN(rvk_histogram(e.gray.data(), W, W, H, nullptr, nullptr))),
      CASE("hist zero width", RVK_ERR_BAD_SIZE, RUN(rvk_histogram(e.gray.data(), W, 0, H, nullptr, hist_out(e)))),
      CASE("hist negative height", RVK_ERR_BAD_SIZE, RUN(rvk_histogram(e.gray.data(), W, W, -1, nullptr, hist_out(e)))),
      CASE("hist short stride", RVK_ERR_STRIDE_TOO_SMALL, RUN(rvk_histogram(e.gray.data(), W - 1, W, H, nullptr, hist_out(e)))),
      CASE("hist overflow", RVK_ERR_SIZE_OVERFLOW, RUN(rvk_histogram(e.gray.data(), kHuge, W, H, nullptr, hist_out(e)))),
      CASE("hist region > UINT32_MAX pixels", RVK_ERR_SIZE_OVERFLOW, RUN(rvk_histogram(e.gray.data(), 65536, 65536, 65537, nullptr, hist_out(e)))),
      CASE("hist rect x -1", RVK_ERR_BAD_PARAM, const rvk_rect r{-1, 0, 2, 2}; RUN(rvk_histogram(e.gray.data(), W, W, H, &r, hist_out(e)))),
      CASE("hist rect beyond right", RVK_ERR_BAD_PARAM, const rvk_rect r{7, 0, 2, 2}; RUN(rvk_histogram(e.gray.data(), W, W, H, &r, hist_out(e)))),
      CASE("hist rect beyond bottom", RVK_ERR_BAD_PARAM, const rvk_rect r{0, 3, 2, 2}; RUN(rvk_histogram(e.gray.data(), W, W, H, &r, hist_out(e)))),
      CASE("hist rect width -1", RVK_ERR_BAD_PARAM, const rvk_rect r{2, 0, -1, 2}; RUN(rvk_histogram(e.gray.data(), W, W, H, &r, hist_out(e)))),
      CASE("hist rect x+w overflows int32", RVK_ERR_BAD_PARAM, const rvk_rect r{INT32_MAX, 0, INT32_MAX, 1}; RUN(rvk_histogram(e.gray.data(), W, W, H, &r, hist_out(e)))),
      CASE("hist overlaps plane", RVK_ERR_OVERLAP, std::memcpy(e.out(), e.gray.data(), e.gray.size());
           RUN(rvk_histogram(e.out(), W, W, H, nullptr, reinterpret_cast<uint32_t*>(e.out(16))))),
      CASE("otsu_hist NULL hist", RVK_ERR_NULL_POINTER, auto* rp = res(e); RUN(rvk_otsu_histogram(nullptr, rp))),
      CASE("otsu_hist NULL result", RVK_ERR_NULL_POINTER, RUN(rvk_otsu_histogram(e.hist.data(), nullptr))),
      CASE("otsu_hist sum > UINT32_MAX", RVK_ERR_SIZE_OVERFLOW, e.hist[0] = e.hist[255] = 0x80000000u; auto* rp = res(e); RUN(rvk_otsu_histogram(e.hist.data(), rp))),
      CASE("otsu_hist struct_size 0", RVK_ERR_BAD_STRUCT_SIZE, auto* rp = res(e, 0); RUN(rvk_otsu_histogram(e.hist.data(), rp))),
      CASE("otsu_hist struct_size 6", RVK_ERR_BAD_STRUCT_SIZE, auto* rp = res(e, 6); RUN(rvk_otsu_histogram(e.hist.data(), rp))),
      CASE("otsu_hist struct_size larger", RVK_ERR_BAD_STRUCT_SIZE, auto* rp = res(e, sizeof(rvk_otsu_result) + 8); RUN(rvk_otsu_histogram(e.hist.data(), rp))),
      CASE("otsu_hist result inside hist", RVK_ERR_OVERLAP, std::memcpy(e.out(), e.hist.data(), 1024); put(&e.arena, 512, uint32_t{sizeof(rvk_otsu_result)});
           RUN(rvk_otsu_histogram(reinterpret_cast<uint32_t*>(e.out()), reinterpret_cast<rvk_otsu_result*>(e.out(512))))),
      CASE("otsu_plane NULL src", RVK_ERR_NULL_POINTER, auto* rp = res(e); RUN(rvk_otsu_plane(nullptr, W, W, H, nullptr, rp))),
      CASE("otsu_plane NULL result", RVK_ERR_NULL_POINTER, RUN(rvk_otsu_plane(e.gray.data(), W, W, H, nullptr, nullptr))),
      CASE("otsu_plane zero height", RVK_ERR_BAD_SIZE, auto* rp = res(e); RUN(rvk_otsu_plane(e.gray.data(), W, W, 0, nullptr, rp))),
      CASE("otsu_plane short stride", RVK_ERR_STRIDE_TOO_SMALL, auto* rp = res(e); RUN(rvk_otsu_plane(e.gray.data(), 0, W, H, nullptr, rp))),
      CASE("otsu_plane overflow", RVK_ERR_SIZE_OVERFLOW, auto* rp = res(e); RUN(rvk_otsu_plane(e.gray.data(), kHuge, W, H, nullptr, rp))),
      CASE("otsu_plane rect outside", RVK_ERR_BAD_PARAM, const rvk_rect r{0, 0, W + 1, 1}; auto* rp = res(e); RUN(rvk_otsu_plane(e.gray.data(), W, W, H, &r, rp))),
      CASE("otsu_plane struct_size 2", RVK_ERR_BAD_STRUCT_SIZE, auto* rp = res(e, 2); RUN(rvk_otsu_plane(e.gray.data(), W, W, H, nullptr, rp))),
      CASE("otsu_plane result inside plane", RVK_ERR_OVERLAP, std::memcpy(e.out(), e.gray.data(), e.gray.size()); put(&e.arena, 8, uint32_t{sizeof(rvk_otsu_result)});
           RUN(rvk_otsu_plane(e.out(), W, W, H, nullptr, reinterpret_cast<rvk_otsu_result*>(e.out(8))))),
      // The scratch variants: rvk_histogram's / rvk_otsu_plane's errors first, then scratch
      // (in the arena, so an error must leave it untouched too).
      CASE("hist_scratch NULL src", RVK_ERR_NULL_POINTER, RUN(rvk_histogram_with_scratch(nullptr, W, W, H, nullptr, hist_out(e), scratch(e), kScratch))),
      CASE("hist_scratch NULL hist", RVK_ERR_NULL_POINTER, RUN(rvk_histogram_with_scratch(e.gray.data(), W, W, H, nullptr, nullptr, scratch(e), kScratch))),
      CASE("hist_scratch NULL scratch", RVK_ERR_NULL_POINTER, RUN(rvk_histogram_with_scratch(e.gray.data(), W, W, H, nullptr, hist_out(e), nullptr, kScratch))),
      CASE("hist_scratch zero width", RVK_ERR_BAD_SIZE, RUN(rvk_histogram_with_scratch(e.gray.data(), W, 0, H, nullptr, hist_out(e), scratch(e), kScratch))),
      CASE("hist_scratch short stride", RVK_ERR_STRIDE_TOO_SMALL, RUN(rvk_histogram_with_scratch(e.gray.data(), W - 1, W, H, nullptr, hist_out(e), scratch(e), kScratch))),
      CASE("hist_scratch overflow", RVK_ERR_SIZE_OVERFLOW, RUN(rvk_histogram_with_scratch(e.gray.data(), kHuge, W, H, nullptr, hist_out(e), scratch(e), kScratch))),
      CASE("hist_scratch rect beyond right", RVK_ERR_BAD_PARAM, const rvk_rect r{7, 0, 2, 2}; RUN(rvk_histogram_with_scratch(e.gray.data(), W, W, H, &r, hist_out(e), scratch(e), kScratch))),
      CASE("hist_scratch scratch too small", RVK_ERR_BUFFER_TOO_SMALL, RUN(rvk_histogram_with_scratch(e.gray.data(), W, W, H, nullptr, hist_out(e), scratch(e), kScratch - 1))),
      CASE("hist_scratch negative scratch size", RVK_ERR_BUFFER_TOO_SMALL, RUN(rvk_histogram_with_scratch(e.gray.data(), W, W, H, nullptr, hist_out(e), scratch(e), -1))),
      CASE("hist_scratch hist inside scratch", RVK_ERR_OVERLAP, RUN(rvk_histogram_with_scratch(e.gray.data(), W, W, H, nullptr, reinterpret_cast<uint32_t*>(e.out(kScratchAt + 4096)), scratch(e), kScratch))),
      CASE("hist_scratch plane inside scratch", RVK_ERR_OVERLAP, RUN(rvk_histogram_with_scratch(e.out(kScratchAt + 64), W, W, H, nullptr, hist_out(e), scratch(e), kScratch))),
      CASE("otsu_scratch NULL src", RVK_ERR_NULL_POINTER, auto* rp = res(e); RUN(rvk_otsu_plane_with_scratch(nullptr, W, W, H, nullptr, rp, scratch(e), kScratch))),
      CASE("otsu_scratch NULL result", RVK_ERR_NULL_POINTER, RUN(rvk_otsu_plane_with_scratch(e.gray.data(), W, W, H, nullptr, nullptr, scratch(e), kScratch))),
      CASE("otsu_scratch NULL scratch", RVK_ERR_NULL_POINTER, auto* rp = res(e); RUN(rvk_otsu_plane_with_scratch(e.gray.data(), W, W, H, nullptr, rp, nullptr, kScratch))),
      CASE("otsu_scratch zero height", RVK_ERR_BAD_SIZE, auto* rp = res(e); RUN(rvk_otsu_plane_with_scratch(e.gray.data(), W, W, 0, nullptr, rp, scratch(e), kScratch))),
      CASE("otsu_scratch struct_size 2", RVK_ERR_BAD_STRUCT_SIZE, auto* rp = res(e, 2); RUN(rvk_otsu_plane_with_scratch(e.gray.data(), W, W, H, nullptr, rp, scratch(e), kScratch))),
      CASE("otsu_scratch scratch too small", RVK_ERR_BUFFER_TOO_SMALL, auto* rp = res(e); RUN(rvk_otsu_plane_with_scratch(e.gray.data(), W, W, H, nullptr, rp, scratch(e), 0))),
      CASE("otsu_scratch result inside scratch", RVK_ERR_OVERLAP, put(&e.arena, kScratchAt + 128, uint32_t{sizeof(rvk_otsu_result)});
           RUN(rvk_otsu_plane_with_scratch(e.gray.data(), W, W, H, nullptr, reinterpret_cast<rvk_otsu_result*>(e.out(kScratchAt + 128)), scratch(e), kScratch))),
      CASE("otsu_samples NULL result", RVK_ERR_NULL_POINTER, RUN(rvk_otsu_samples(e.gray.data(), 20, nullptr))),
      CASE("otsu_samples NULL samples", RVK_ERR_NULL_POINTER, auto* rp = res(e); RUN(rvk_otsu_samples(nullptr, 20, rp))),
      CASE("otsu_samples count -1", RVK_ERR_BAD_SIZE, auto* rp = res(e); RUN(rvk_otsu_samples(e.gray.data(), -1, rp))),
      CASE("otsu_samples struct_size larger", RVK_ERR_BAD_STRUCT_SIZE, auto* rp = res(e, 1 << 20); RUN(rvk_otsu_samples(e.gray.data(), 20, rp))),
      CASE("otsu_samples result inside samples", RVK_ERR_OVERLAP, std::memcpy(e.out(), e.gray.data(), 20); put(&e.arena, 16, uint32_t{sizeof(rvk_otsu_result)});
           RUN(rvk_otsu_samples(e.out(), 20, reinterpret_cast<rvk_otsu_result*>(e.out(16))))),
  });
}

// A copy of the saved ball table with one field changed and (optionally) the checksum fixed.
void refix(std::vector<uint8_t>* b) {
  put(b, RVK_BALL_TABLE_BYTES - 8, fnv1a64(b->data(), RVK_BALL_TABLE_BYTES - 8));
}
template <class T>
std::vector<uint8_t> ball_damaged(const Env& e, size_t at, T value, bool fix = true) {
  std::vector<uint8_t> b = e.ball_blob;
  put(&b, at, value);
  if (fix) refix(&b);
  return b;
}

int32_t cancel_at_once(void*, double) { return 1; }

TEST(BadInputMatrix, BallTable) {
  static auto grid = [](Env&) {
    rvk_ball_grid g;
    std::memset(&g, 0, sizeof g);
    g.struct_size = sizeof g;
    g.a_min_deg = g.b_min_deg = g.c_min_deg = -4;
    g.a_max_deg = g.b_max_deg = g.c_max_deg = 4;
    g.a_step_deg = g.b_step_deg = g.c_step_deg = 4;
    return g;
  };
  static auto tex = [](Env& e) {
    rvk_ball_texture t{sizeof(rvk_ball_texture), W, H, 0, e.gray.data(), W};
    return t;
  };
#define GEN(texp, gridp, threads) rvk_ball_table_generate(e.table, texp, gridp, threads, nullptr, nullptr)
  static constexpr int64_t N = RVK_BALL_TABLE_BYTES;
  run_cases({
      CASE("sample_points NULL", RVK_ERR_NULL_POINTER, RUN(rvk_ball_sample_points(nullptr))),
      CASE("create NULL", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_create(nullptr))),
      CASE("destroy NULL (no-op)", RVK_OK, RUN((rvk_ball_table_destroy(nullptr), RVK_OK))),
      CASE("clear NULL", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_clear(nullptr))),
      CASE("insert NULL", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_insert(nullptr, 5))),
      CASE("insert 2^20", RVK_ERR_BAD_PARAM, RUN(rvk_ball_table_insert(e.table, 1u << 20))),
      CASE("insert UINT32_MAX", RVK_ERR_BAD_PARAM, RUN(rvk_ball_table_insert(e.table, UINT32_MAX))),
      CASE("count NULL table", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_count(nullptr, reinterpret_cast<uint32_t*>(e.out())))),
      CASE("count NULL count", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_count(e.table, nullptr))),
      CASE("contains NULL table", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_contains(nullptr, 1, reinterpret_cast<int32_t*>(e.out())))),
      CASE("contains NULL found", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_contains(e.table, 1, nullptr))),
      CASE("contains 2^20", RVK_ERR_BAD_PARAM, RUN(rvk_ball_table_contains(e.table, 1u << 20, reinterpret_cast<int32_t*>(e.out())))),
      CASE("batch NULL table", RVK_ERR_NULL_POINTER, const uint32_t p[2] = {1, 2}; RUN(rvk_ball_table_contains_batch(nullptr, p, 2, e.out()))),
      CASE("batch NULL patterns", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_contains_batch(e.table, nullptr, 2, e.out()))),
      CASE("batch NULL found", RVK_ERR_NULL_POINTER, const uint32_t p[2] = {1, 2}; RUN(rvk_ball_table_contains_batch(e.table, p, 2, nullptr))),
      CASE("batch count 0, NULLs (OK)", RVK_OK, RUN(rvk_ball_table_contains_batch(e.table, nullptr, 0, nullptr))),
      CASE("batch count -1", RVK_ERR_BAD_SIZE, const uint32_t p[2] = {1, 2}; RUN(rvk_ball_table_contains_batch(e.table, p, -1, e.out()))),
      CASE("batch a pattern >= 2^20", RVK_ERR_BAD_PARAM, const uint32_t p[3] = {1, 1u << 20, 2}; RUN(rvk_ball_table_contains_batch(e.table, p, 3, e.out()))),
      CASE("batch found overlaps patterns", RVK_ERR_OVERLAP, put(&e.arena, 0, uint32_t{1}); put(&e.arena, 4, uint32_t{77});
           RUN(rvk_ball_table_contains_batch(e.table, reinterpret_cast<const uint32_t*>(e.out()), 2, e.out(7)))),
      CASE("bits NULL table", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_bits(nullptr, e.out(), 131072))),
      CASE("bits NULL bits", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_bits(e.table, nullptr, 131072))),
      CASE("bits one short", RVK_ERR_BUFFER_TOO_SMALL, RUN(rvk_ball_table_bits(e.table, e.out(), 131071))),
      CASE("bits negative", RVK_ERR_BUFFER_TOO_SMALL, RUN(rvk_ball_table_bits(e.table, e.out(), -1))),
      CASE("info NULL table", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_info_get(nullptr, reinterpret_cast<rvk_ball_table_info*>(e.out())))),
      CASE("info NULL info", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_info_get(e.table, nullptr))),
      CASE("preset NULL", RVK_ERR_NULL_POINTER, RUN(rvk_ball_grid_preset(1, nullptr))),
      CASE("preset 0", RVK_ERR_BAD_PARAM, RUN(rvk_ball_grid_preset(0, reinterpret_cast<rvk_ball_grid*>(e.out())))),
      CASE("preset 3", RVK_ERR_BAD_PARAM, RUN(rvk_ball_grid_preset(3, reinterpret_cast<rvk_ball_grid*>(e.out())))),
      CASE("generate NULL table", RVK_ERR_NULL_POINTER, const auto g = grid(e); RUN(rvk_ball_table_generate(nullptr, nullptr, &g, 1, nullptr, nullptr))),
      CASE("generate grid struct_size 0", RVK_ERR_BAD_STRUCT_SIZE, auto g = grid(e); g.struct_size = 0; RUN(GEN(nullptr, &g, 1))),
      CASE("generate grid struct_size larger", RVK_ERR_BAD_STRUCT_SIZE, auto g = grid(e); g.struct_size += 8; RUN(GEN(nullptr, &g, 1))),
      CASE("generate grid struct_size 10", RVK_ERR_BAD_STRUCT_SIZE, auto g = grid(e); g.struct_size = 10; RUN(GEN(nullptr, &g, 1))),
      CASE("generate texture struct_size 3", RVK_ERR_BAD_STRUCT_SIZE, auto t = tex(e); t.struct_size = 3; const auto g = grid(e); RUN(GEN(&t, &g, 1))),
      CASE("generate texture larger", RVK_ERR_BAD_STRUCT_SIZE, auto t = tex(e); t.struct_size += 8; const auto g = grid(e); RUN(GEN(&t, &g, 1))),
      CASE("generate texture width 0", RVK_ERR_BAD_SIZE, auto t = tex(e); t.width = 0; const auto g = grid(e); RUN(GEN(&t, &g, 1))),
      CASE("generate texture height -1", RVK_ERR_BAD_SIZE, auto t = tex(e); t.height = -1; const auto g = grid(e); RUN(GEN(&t, &g, 1))),
      CASE("generate texture data NULL", RVK_ERR_NULL_POINTER, auto t = tex(e); t.data = nullptr; const auto g = grid(e); RUN(GEN(&t, &g, 1))),
      CASE("generate texture short stride", RVK_ERR_STRIDE_TOO_SMALL, auto t = tex(e); t.stride = W - 1; const auto g = grid(e); RUN(GEN(&t, &g, 1))),
      CASE("generate texture overflow", RVK_ERR_SIZE_OVERFLOW, auto t = tex(e); t.stride = kHuge; const auto g = grid(e); RUN(GEN(&t, &g, 1))),
      CASE("generate texture reserved", RVK_ERR_BAD_PARAM, auto t = tex(e); t.reserved = 1; const auto g = grid(e); RUN(GEN(&t, &g, 1))),
      CASE("generate threads -1", RVK_ERR_BAD_PARAM, const auto g = grid(e); RUN(GEN(nullptr, &g, -1))),
      CASE("generate threads 257", RVK_ERR_BAD_PARAM, const auto g = grid(e); RUN(GEN(nullptr, &g, 257))),
      CASE("generate a_min NaN", RVK_ERR_BAD_PARAM, auto g = grid(e); g.a_min_deg = kNaN; RUN(GEN(nullptr, &g, 1))),
      CASE("generate b_max inf", RVK_ERR_BAD_PARAM, auto g = grid(e); g.b_max_deg = kInf; RUN(GEN(nullptr, &g, 1))),
      CASE("generate c_step -inf", RVK_ERR_BAD_PARAM, auto g = grid(e); g.c_step_deg = -kInf; RUN(GEN(nullptr, &g, 1))),
      CASE("generate step 0", RVK_ERR_BAD_PARAM, auto g = grid(e); g.b_step_deg = 0; RUN(GEN(nullptr, &g, 1))),
      CASE("generate step NaN", RVK_ERR_BAD_PARAM, auto g = grid(e); g.a_step_deg = kNaN; RUN(GEN(nullptr, &g, 1))),
      CASE("generate min > max", RVK_ERR_BAD_PARAM, auto g = grid(e); g.c_min_deg = 5; RUN(GEN(nullptr, &g, 1))),
      CASE("generate |angle| > 3600", RVK_ERR_BAD_PARAM, auto g = grid(e); g.a_max_deg = 3601; RUN(GEN(nullptr, &g, 1))),
      CASE("generate n > 100000 per axis", RVK_ERR_BAD_PARAM, auto g = grid(e); g.a_min_deg = -3600; g.a_max_deg = 3600; g.a_step_deg = 0.07; RUN(GEN(nullptr, &g, 1))),
      CASE("generate total > 2^40", RVK_ERR_BAD_PARAM, auto g = grid(e);
           g.a_min_deg = g.b_min_deg = g.c_min_deg = -3600; g.a_max_deg = g.b_max_deg = g.c_max_deg = 3600;
           g.a_step_deg = g.b_step_deg = g.c_step_deg = 0.1; RUN(GEN(nullptr, &g, 1))),
      CASE("generate blur_count -1", RVK_ERR_BAD_PARAM, auto g = grid(e); g.blur_count = -1; RUN(GEN(nullptr, &g, 1))),
      CASE("generate blur_count 33", RVK_ERR_BAD_PARAM, auto g = grid(e); g.blur_count = 33; RUN(GEN(nullptr, &g, 1))),
      CASE("generate blur NaN", RVK_ERR_BAD_PARAM, auto g = grid(e); g.blur_count = 2; g.blur_db_deg[1] = kNaN; RUN(GEN(nullptr, &g, 1))),
      CASE("generate blur > 3600", RVK_ERR_BAD_PARAM, auto g = grid(e); g.blur_count = 1; g.blur_da_deg[0] = -4000; RUN(GEN(nullptr, &g, 1))),
      CASE("generate cancelled", RVK_ERR_CANCELLED, const auto g = grid(e);
           RUN(rvk_ball_table_generate(e.table, nullptr, &g, 1, cancel_at_once, nullptr))),
      CASE("save NULL table", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_save(nullptr, e.out(), N, &e.written))),
      CASE("save NULL written", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_save(e.table, e.out(), N, nullptr))),
      CASE("save buf one short (writes *written)", RVK_ERR_BUFFER_TOO_SMALL,
           const int32_t st = e.run([&] { return rvk_ball_table_save(e.table, e.out(), N - 1, &e.written); });
           if (e.written != N) e.failures.push_back("*written is not the size needed"); return st),
      CASE("save buf overlaps written", RVK_ERR_OVERLAP, RUN(rvk_ball_table_save(e.table, e.out(), N, reinterpret_cast<int64_t*>(e.out(N - 8))))),
      CASE("save buf is the table", RVK_ERR_OVERLAP, RUN(rvk_ball_table_save(e.table, reinterpret_cast<uint8_t*>(e.table), N, &e.written))),
      CASE("load NULL table", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_load(nullptr, e.ball_blob.data(), N))),
      CASE("load NULL buf", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_load(e.table, nullptr, N))),
      CASE("load -1 bytes", RVK_ERR_BAD_SIZE, RUN(rvk_ball_table_load(e.table, e.ball_blob.data(), -1))),
      CASE("load 0 bytes", RVK_ERR_CORRUPT_DATA, RUN(rvk_ball_table_load(e.table, e.ball_blob.data(), 0))),
      CASE("load 7 bytes", RVK_ERR_CORRUPT_DATA, RUN(rvk_ball_table_load(e.table, e.ball_blob.data(), 7))),
      CASE("load 8 bytes of another magic", RVK_ERR_INCOMPATIBLE_DATA, const auto b = ball_damaged(e, 0, uint8_t{'X'}); RUN(rvk_ball_table_load(e.table, b.data(), 8))),
      CASE("load 23 bytes, right magic", RVK_ERR_CORRUPT_DATA, RUN(rvk_ball_table_load(e.table, e.ball_blob.data(), 23))),
      CASE("load wrong magic", RVK_ERR_INCOMPATIBLE_DATA, const auto b = ball_damaged(e, 3, uint8_t{'x'}); RUN(rvk_ball_table_load(e.table, b.data(), N))),
      CASE("load version 2", RVK_ERR_INCOMPATIBLE_DATA, const auto b = ball_damaged(e, 8, uint32_t{2}); RUN(rvk_ball_table_load(e.table, b.data(), N))),
      CASE("load truncated", RVK_ERR_CORRUPT_DATA, RUN(rvk_ball_table_load(e.table, e.ball_blob.data(), N - 1))),
      CASE("load trailing byte", RVK_ERR_CORRUPT_DATA, auto b = e.ball_blob; b.push_back(0); RUN(rvk_ball_table_load(e.table, b.data(), N + 1))),
      CASE("load checksum", RVK_ERR_CORRUPT_DATA, const auto b = ball_damaged(e, 1000, uint8_t{0xFF}, false); RUN(rvk_ball_table_load(e.table, b.data(), N))),
      CASE("load header bytes", RVK_ERR_CORRUPT_DATA, const auto b = ball_damaged(e, 12, uint32_t{640}); RUN(rvk_ball_table_load(e.table, b.data(), N))),
      CASE("load sample count", RVK_ERR_INCOMPATIBLE_DATA, const auto b = ball_damaged(e, 16, uint32_t{21}); RUN(rvk_ball_table_load(e.table, b.data(), N))),
      CASE("load bit order", RVK_ERR_INCOMPATIBLE_DATA, const auto b = ball_damaged(e, 20, uint32_t{2}); RUN(rvk_ball_table_load(e.table, b.data(), N))),
      CASE("load sample hash", RVK_ERR_INCOMPATIBLE_DATA, const auto b = ball_damaged(e, 24, static_cast<uint8_t>(e.ball_blob[24] ^ 1)); RUN(rvk_ball_table_load(e.table, b.data(), N))),
      CASE("load pattern count", RVK_ERR_CORRUPT_DATA, const auto b = ball_damaged(e, 32, uint32_t{4}); RUN(rvk_ball_table_load(e.table, b.data(), N))),
      CASE("load pattern count vs set", RVK_ERR_CORRUPT_DATA, const auto b = ball_damaged(e, 700, uint8_t{0xFF}); RUN(rvk_ball_table_load(e.table, b.data(), N))),
      CASE("load surface 4", RVK_ERR_CORRUPT_DATA, const auto b = ball_damaged(e, 36, int32_t{4}); RUN(rvk_ball_table_load(e.table, b.data(), N))),
      CASE("load surface -1", RVK_ERR_CORRUPT_DATA, const auto b = ball_damaged(e, 36, int32_t{-1}); RUN(rvk_ball_table_load(e.table, b.data(), N))),
      CASE("load texture size without texture", RVK_ERR_CORRUPT_DATA,
           auto b = ball_damaged(e, 36, int32_t{RVK_BALL_SURFACE_PROCEDURAL}, false); put(&b, 40, int32_t{5}); refix(&b);
           RUN(rvk_ball_table_load(e.table, b.data(), N))),
      CASE("load texture surface, width 0", RVK_ERR_CORRUPT_DATA, const auto b = ball_damaged(e, 36, int32_t{RVK_BALL_SURFACE_TEXTURE}); RUN(rvk_ball_table_load(e.table, b.data(), N))),
      CASE("load blur count 33", RVK_ERR_CORRUPT_DATA, const auto b = ball_damaged(e, 56, int32_t{33}); RUN(rvk_ball_table_load(e.table, b.data(), N))),
      CASE("load reserved", RVK_ERR_CORRUPT_DATA, const auto b = ball_damaged(e, 60, uint32_t{1}); RUN(rvk_ball_table_load(e.table, b.data(), N))),
      CASE("load grid NaN", RVK_ERR_CORRUPT_DATA, const auto b = ball_damaged(e, 64 + 8 * 4, kNaN); RUN(rvk_ball_table_load(e.table, b.data(), N))),
      CASE("load blur inf", RVK_ERR_CORRUPT_DATA, const auto b = ball_damaged(e, 392 + 8 * 31, kInf); RUN(rvk_ball_table_load(e.table, b.data(), N))),
      CASE("load buf inside the table", RVK_ERR_OVERLAP, RUN(rvk_ball_table_load(e.table, reinterpret_cast<const uint8_t*>(e.table), 64))),
      CASE("save_file NULL table", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_save_file(nullptr, "x.rvkball"))),
      CASE("save_file NULL path", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_save_file(e.table, nullptr))),
      CASE("save_file unwritable", RVK_ERR_IO, RUN(rvk_ball_table_save_file(e.table, "/nonexistent-rvk-dir/t.rvkball"))),
      CASE("load_file NULL table", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_load_file(nullptr, "x.rvkball"))),
      CASE("load_file NULL path", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_load_file(e.table, nullptr))),
      CASE("load_file missing", RVK_ERR_IO, RUN(rvk_ball_table_load_file(e.table, "/nonexistent-rvk-dir/t.rvkball"))),
      CASE("load_file a directory", RVK_ERR_IO, RUN(rvk_ball_table_load_file(e.table, "/"))),
      CASE("load_file corrupt", RVK_ERR_CORRUPT_DATA,
           const std::string path = ::testing::TempDir() + "rvk_matrix_corrupt.rvkball";
           std::FILE* f = std::fopen(path.c_str(), "wb"); std::fwrite(e.ball_blob.data(), 1, N - 1, f); std::fclose(f);
           const int32_t st = e.run([&] { return rvk_ball_table_load_file(e.table, path.c_str()); });
           std::remove(path.c_str()); return st),
      CASE("load_file longer", RVK_ERR_CORRUPT_DATA,
           const std::string path = ::testing::TempDir() + "rvk_matrix_long.rvkball";
           std::FILE* f = std::fopen(path.c_str(), "wb"); std::fwrite(e.ball_blob.data(), 1, N, f); std::fputc(0, f); std::fclose(f);
           const int32_t st = e.run([&] { return rvk_ball_table_load_file(e.table, path.c_str()); });
           std::remove(path.c_str()); return st),
  });
#undef GEN
}

TEST(BadInputMatrix, BallCheck) {
  // Result arrays live in the arena with struct_size set (the one field the caller writes).
  static auto res = [](Env& e, uint32_t size = sizeof(rvk_ball_check_result), size_t at = 0) {
    put(&e.arena, at, size);
    return e.result(at);
  };
#define CHECK(gray, s, w, h, tab, cand, p, r) rvk_ball_check(gray, s, w, h, tab, cand, p, r)
#define CAM(cam, cand, p, r) rvk_ball_check_camera(e.gray.data(), W, W, H, e.table, cam, cand, p, r)
  run_cases({
      CASE("params_default NULL", RVK_ERR_NULL_POINTER, RUN(rvk_ball_check_params_default(nullptr))),
      CASE("NULL gray", RVK_ERR_NULL_POINTER, auto* rp = res(e); RUN(CHECK(nullptr, W, W, H, e.table, &e.cand, nullptr, rp))),
      CASE("NULL table", RVK_ERR_NULL_POINTER, auto* rp = res(e); RUN(CHECK(e.gray.data(), W, W, H, nullptr, &e.cand, nullptr, rp))),
      CASE("NULL candidate", RVK_ERR_NULL_POINTER, auto* rp = res(e); RUN(CHECK(e.gray.data(), W, W, H, e.table, nullptr, nullptr, rp))),
      CASE("NULL result", RVK_ERR_NULL_POINTER, RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, nullptr, nullptr))),
      CASE("zero width", RVK_ERR_BAD_SIZE, auto* rp = res(e); RUN(CHECK(e.gray.data(), W, 0, H, e.table, &e.cand, nullptr, rp))),
      CASE("negative height", RVK_ERR_BAD_SIZE, auto* rp = res(e); RUN(CHECK(e.gray.data(), W, W, -3, e.table, &e.cand, nullptr, rp))),
      CASE("short stride", RVK_ERR_STRIDE_TOO_SMALL, auto* rp = res(e); RUN(CHECK(e.gray.data(), W - 1, W, H, e.table, &e.cand, nullptr, rp))),
      CASE("negative stride", RVK_ERR_STRIDE_TOO_SMALL, auto* rp = res(e); RUN(CHECK(e.gray.data(), -W, W, H, e.table, &e.cand, nullptr, rp))),
      CASE("overflow", RVK_ERR_SIZE_OVERFLOW, auto* rp = res(e); RUN(CHECK(e.gray.data(), kHuge, W, H, e.table, &e.cand, nullptr, rp))),
      CASE("params struct_size 0", RVK_ERR_BAD_STRUCT_SIZE, e.bparams.struct_size = 0; auto* rp = res(e); RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, &e.bparams, rp))),
      CASE("params struct_size 7", RVK_ERR_BAD_STRUCT_SIZE, e.bparams.struct_size = 7; auto* rp = res(e); RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, &e.bparams, rp))),
      CASE("params struct_size larger", RVK_ERR_BAD_STRUCT_SIZE, e.bparams.struct_size = 32; auto* rp = res(e); RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, &e.bparams, rp))),
      CASE("result struct_size 0", RVK_ERR_BAD_STRUCT_SIZE, auto* rp = res(e, 0); RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, nullptr, rp))),
      CASE("result struct_size 10", RVK_ERR_BAD_STRUCT_SIZE, auto* rp = res(e, 10); RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, nullptr, rp))),
      CASE("result struct_size larger", RVK_ERR_BAD_STRUCT_SIZE, auto* rp = res(e, sizeof(rvk_ball_check_result) + 4); RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, nullptr, rp))),
      CASE("bonus -1", RVK_ERR_BAD_PARAM, e.bparams.brightness_bonus = -1; auto* rp = res(e); RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, &e.bparams, rp))),
      CASE("bonus 1000.5", RVK_ERR_BAD_PARAM, e.bparams.brightness_bonus = 1000.5; auto* rp = res(e); RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, &e.bparams, rp))),
      CASE("bonus NaN", RVK_ERR_BAD_PARAM, e.bparams.brightness_bonus = kNaN; auto* rp = res(e); RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, &e.bparams, rp))),
      CASE("bonus inf", RVK_ERR_BAD_PARAM, e.bparams.brightness_bonus = kInf; auto* rp = res(e); RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, &e.bparams, rp))),
      CASE("min_contrast NaN", RVK_ERR_BAD_PARAM, e.bparams.min_contrast = kNaN; auto* rp = res(e); RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, &e.bparams, rp))),
      CASE("min_contrast -inf", RVK_ERR_BAD_PARAM, e.bparams.min_contrast = -kInf; auto* rp = res(e); RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, &e.bparams, rp))),
      CASE("candidate cx NaN", RVK_ERR_BAD_PARAM, e.cand.cx = kNaN; auto* rp = res(e); RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, nullptr, rp))),
      CASE("candidate cy inf", RVK_ERR_BAD_PARAM, e.cand.cy = kInf; auto* rp = res(e); RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, nullptr, rp))),
      CASE("candidate radius 0", RVK_ERR_BAD_PARAM, e.cand.radius = 0; auto* rp = res(e); RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, nullptr, rp))),
      CASE("candidate radius -1", RVK_ERR_BAD_PARAM, e.cand.radius = -1; auto* rp = res(e); RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, nullptr, rp))),
      CASE("candidate radius NaN", RVK_ERR_BAD_PARAM, e.cand.radius = kNaN; auto* rp = res(e); RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, nullptr, rp))),
      CASE("result inside plane", RVK_ERR_OVERLAP, std::memcpy(e.out(), e.gray.data(), e.gray.size()); put(&e.arena, 16, uint32_t{sizeof(rvk_ball_check_result)});
           RUN(CHECK(e.out(), W, W, H, e.table, &e.cand, nullptr, e.result(16)))),
      CASE("result overlaps candidate", RVK_ERR_OVERLAP, std::memcpy(e.out(200), &e.cand, sizeof e.cand); res(e);
           RUN(CHECK(e.gray.data(), W, W, H, e.table, reinterpret_cast<const rvk_ball_candidate*>(e.out(200)), nullptr, e.result()))),
      CASE("result overlaps params", RVK_ERR_OVERLAP, std::memcpy(e.out(104), &e.bparams, sizeof e.bparams); res(e);
           RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, reinterpret_cast<const rvk_ball_check_params*>(e.out(104)), e.result()))),
      CASE("batch count -1", RVK_ERR_BAD_SIZE, auto* rp = res(e); RUN(rvk_ball_check_batch(e.gray.data(), W, W, H, e.table, &e.cand, -1, nullptr, rp))),
      CASE("batch count 0, NULLs (OK)", RVK_OK, RUN(rvk_ball_check_batch(e.gray.data(), W, W, H, e.table, nullptr, 0, nullptr, nullptr))),
      CASE("batch NULL candidates", RVK_ERR_NULL_POINTER, auto* rp = res(e); RUN(rvk_ball_check_batch(e.gray.data(), W, W, H, e.table, nullptr, 2, nullptr, rp))),
      CASE("batch NULL results", RVK_ERR_NULL_POINTER, RUN(rvk_ball_check_batch(e.gray.data(), W, W, H, e.table, &e.cand, 1, nullptr, nullptr))),
      CASE("batch NULL gray", RVK_ERR_NULL_POINTER, auto* rp = res(e); RUN(rvk_ball_check_batch(nullptr, W, W, H, e.table, &e.cand, 1, nullptr, rp))),
      CASE("batch zero width", RVK_ERR_BAD_SIZE, auto* rp = res(e); RUN(rvk_ball_check_batch(e.gray.data(), W, W, 0, e.table, &e.cand, 1, nullptr, rp))),
      CASE("batch result struct_size 2", RVK_ERR_BAD_STRUCT_SIZE, auto* rp = res(e, 2); RUN(rvk_ball_check_batch(e.gray.data(), W, W, H, e.table, &e.cand, 1, nullptr, rp))),
      CASE("batch third candidate bad", RVK_ERR_BAD_PARAM, rvk_ball_candidate c[3] = {e.cand, e.cand, e.cand}; c[2].radius = kNaN;
           auto* rp = res(e); RUN(rvk_ball_check_batch(e.gray.data(), W, W, H, e.table, c, 3, nullptr, rp))),
      CASE("batch results overlap candidates", RVK_ERR_OVERLAP, for (int k = 0; k < 3; ++k) std::memcpy(e.out(400 + 24 * k), &e.cand, sizeof e.cand); res(e);
           RUN(rvk_ball_check_batch(e.gray.data(), W, W, H, e.table, reinterpret_cast<const rvk_ball_candidate*>(e.out(400)), 3, nullptr, e.result()))),
      CASE("camera NULL camera", RVK_ERR_NULL_POINTER, auto* rp = res(e); RUN(CAM(nullptr, &e.cand3, nullptr, rp))),
      CASE("camera NULL candidate", RVK_ERR_NULL_POINTER, auto* rp = res(e); RUN(CAM(&e.cam, nullptr, nullptr, rp))),
      CASE("camera NULL result", RVK_ERR_NULL_POINTER, RUN(CAM(&e.cam, &e.cand3, nullptr, nullptr))),
      CASE("camera NULL table", RVK_ERR_NULL_POINTER, auto* rp = res(e); RUN(rvk_ball_check_camera(e.gray.data(), W, W, H, nullptr, &e.cam, &e.cand3, nullptr, rp))),
      CASE("camera short stride", RVK_ERR_STRIDE_TOO_SMALL, auto* rp = res(e); RUN(rvk_ball_check_camera(e.gray.data(), 1, W, H, e.table, &e.cam, &e.cand3, nullptr, rp))),
      CASE("camera struct_size smaller", RVK_ERR_BAD_STRUCT_SIZE, e.cam.struct_size = sizeof e.cam - 8; auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
      CASE("camera struct_size larger", RVK_ERR_BAD_STRUCT_SIZE, e.cam.struct_size = sizeof e.cam + 8; auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
      // struct sizes come before parameter values (rvk.h): a bad camera size wins over a bad bonus
      CASE("camera struct_size before params", RVK_ERR_BAD_STRUCT_SIZE, e.cam.struct_size = 8;
           e.bparams.brightness_bonus = -1; auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, &e.bparams, rp))),
      CASE("camera reserved", RVK_ERR_BAD_PARAM, e.cam.reserved = 1; auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
      CASE("camera fx 0", RVK_ERR_BAD_PARAM, e.cam.fx = 0; auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
      CASE("camera fy NaN", RVK_ERR_BAD_PARAM, e.cam.fy = kNaN; auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
      CASE("camera fx inf", RVK_ERR_BAD_PARAM, e.cam.fx = kInf; auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
      CASE("camera cx NaN", RVK_ERR_BAD_PARAM, e.cam.cx = kNaN; auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
      CASE("camera cy -inf", RVK_ERR_BAD_PARAM, e.cam.cy = -kInf; auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
      CASE("camera U NaN", RVK_ERR_BAD_PARAM, e.cam.cam_to_upright[4] = kNaN; auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
      CASE("camera U not a rotation", RVK_ERR_BAD_PARAM, e.cam.cam_to_upright[2] = 1.001; auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
      CASE("camera U a reflection", RVK_ERR_BAD_PARAM, e.cam.cam_to_upright[2] = -1; auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
      CASE("camera candidate z 0", RVK_ERR_BAD_PARAM, e.cand3.z = 0; auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
      CASE("camera candidate z -1", RVK_ERR_BAD_PARAM, e.cand3.z = -1; auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
      CASE("camera candidate x NaN", RVK_ERR_BAD_PARAM, e.cand3.x = kNaN; auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
      CASE("camera candidate radius 0", RVK_ERR_BAD_PARAM, e.cand3.radius = 0; auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
      CASE("camera candidate y inf", RVK_ERR_BAD_PARAM, e.cand3.y = kInf; auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
      CASE("camera bonus NaN", RVK_ERR_BAD_PARAM, e.bparams.brightness_bonus = kNaN; auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, &e.bparams, rp))),
      CASE("camera result overlaps camera", RVK_ERR_OVERLAP, std::memcpy(e.out(160), &e.cam, sizeof e.cam); res(e);
           RUN(CAM(reinterpret_cast<const rvk_camera*>(e.out(160)), &e.cand3, nullptr, e.result()))),
      CASE("camera_batch NULL camera", RVK_ERR_NULL_POINTER, auto* rp = res(e); RUN(rvk_ball_check_camera_batch(e.gray.data(), W, W, H, e.table, nullptr, &e.cand3, 1, nullptr, rp))),
      CASE("camera_batch count -1", RVK_ERR_BAD_SIZE, auto* rp = res(e); RUN(rvk_ball_check_camera_batch(e.gray.data(), W, W, H, e.table, &e.cam, &e.cand3, -1, nullptr, rp))),
      CASE("camera_batch count 0 (OK)", RVK_OK, RUN(rvk_ball_check_camera_batch(e.gray.data(), W, W, H, e.table, &e.cam, nullptr, 0, nullptr, nullptr))),
      CASE("camera_batch NULL results", RVK_ERR_NULL_POINTER, RUN(rvk_ball_check_camera_batch(e.gray.data(), W, W, H, e.table, &e.cam, &e.cand3, 1, nullptr, nullptr))),
      CASE("camera_batch second candidate bad", RVK_ERR_BAD_PARAM, rvk_ball_candidate_3d c[2] = {e.cand3, e.cand3}; c[1].z = -kInf;
           auto* rp = res(e); RUN(rvk_ball_check_camera_batch(e.gray.data(), W, W, H, e.table, &e.cam, c, 2, nullptr, rp))),
      CASE("camera_batch camera struct_size", RVK_ERR_BAD_STRUCT_SIZE, e.cam.struct_size = 4;
           auto* rp = res(e); RUN(rvk_ball_check_camera_batch(e.gray.data(), W, W, H, e.table, &e.cam, &e.cand3, 1, nullptr, rp))),
      CASE("camera_batch results overlap plane", RVK_ERR_OVERLAP, std::memcpy(e.out(), e.gray.data(), e.gray.size()); put(&e.arena, 4, uint32_t{sizeof(rvk_ball_check_result)});
           RUN(rvk_ball_check_camera_batch(e.out(), W, W, H, e.table, &e.cam, &e.cand3, 1, nullptr, e.result(4)))),
  });
#undef CHECK
#undef CAM
}

TEST(BadInputMatrix, DemoFrame) {
  run_cases({
      CASE("NULL dst", RVK_ERR_NULL_POINTER, RUN(rvk_render_demo_frame(16, 16, nullptr, 32))),
      CASE("width 14", RVK_ERR_BAD_SIZE, RUN(rvk_render_demo_frame(14, 16, e.out(), 32))),
      CASE("height 15", RVK_ERR_BAD_SIZE, RUN(rvk_render_demo_frame(16, 15, e.out(), 32))),
      CASE("negative width", RVK_ERR_BAD_SIZE, RUN(rvk_render_demo_frame(-16, 16, e.out(), 32))),
      CASE("odd width", RVK_ERR_ODD_WIDTH, RUN(rvk_render_demo_frame(17, 16, e.out(), 34))),
      CASE("short stride", RVK_ERR_STRIDE_TOO_SMALL, RUN(rvk_render_demo_frame(16, 16, e.out(), 31))),
      CASE("negative stride", RVK_ERR_STRIDE_TOO_SMALL, RUN(rvk_render_demo_frame(16, 16, e.out(), -32))),
      CASE("overflow", RVK_ERR_SIZE_OVERFLOW, RUN(rvk_render_demo_frame(16, 16, e.out(), kHuge))),
  });
}

}  // namespace
}  // namespace rvk_test
