// The bad-input matrix machinery, shared by tests/bad_input_<family>_test.cc (suite
// BadInputMatrix): every rvk_* entry point of rvk.h called with each class of bad argument
// (NULL per pointer, zero/negative/odd/huge sizes, overflowing products, short strides, overlap
// of inputs and outputs, bad enums, NaN/inf in floating parameters, out-of-range values, bad
// struct_size, damaged serialized data), checking the exact status the header documents and
// that no byte of any output, input or table changed (the documented exceptions, *written on
// RVK_ERR_BUFFER_TOO_SMALL of the save functions, are checked for their documented value).
//
// A family's test lists its cases as CASE(name, expected status, statements ... RUN(call)) and
// hands them to run_cases: each case gets a fresh Env, RUN snapshots everything the call could
// touch, and any changed byte is a failure of that case.
#ifndef RVK_TESTS_SUPPORT_BAD_INPUT_H
#define RVK_TESTS_SUPPORT_BAD_INPUT_H

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "rvk/rvk.h"

namespace rvk_test {
namespace bad_input {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int W = 8, H = 4;

inline uint64_t fnv1a64(const uint8_t* p, size_t n) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}
inline uint32_t crc32(const uint8_t* p, size_t n) {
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
    const char* what = a != arena                          ? "an output"
                       : y != yuyv                         ? "the YUYV input"
                       : g != gray                         ? "the gray input"
                       : t != hcl_table                    ? "the HCL table"
                       : hb != hcl_blob || bb != ball_blob ? "a blob"
                       : hs != hist                        ? "the histogram"
                       : ts != table_state()               ? "the ball table"
                       : isa != rvk_get_isa()              ? "the ISA restriction"
                                                           : nullptr;
    if (what) failures.push_back(std::string(what) + " changed");
    return st;
  }
};

struct Case {
  const char* name;
  int32_t expected;
  std::function<int32_t(Env&)> call;
};

#define CASE(name, status, ...)                          \
  Case {                                                 \
    name, status, [](Env& e) -> int32_t { __VA_ARGS__; } \
  }
// The call under test, run with the snapshot check.
#define RUN(expr) return e.run([&]() -> int32_t { return (expr); })

inline void run_cases(const std::vector<Case>& cases) {
  for (const Case& c : cases) {
    Env e;
    const int32_t st = c.call(e);
    EXPECT_EQ(st, c.expected) << c.name << ": got " << rvk_status_string(st) << ", expected "
                              << rvk_status_string(c.expected);
    for (const std::string& f : e.failures) ADD_FAILURE() << c.name << ": " << f;
  }
}

constexpr int64_t kHuge = INT64_MAX / 2;

}  // namespace bad_input
}  // namespace rvk_test

#endif  // RVK_TESTS_SUPPORT_BAD_INPUT_H
