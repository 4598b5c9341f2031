// rvk_last_error_detail: which function, which argument, its value and the allowed range (or
// the path and errno text), per thread, cleared when a recording entry point starts.
#include <gtest/gtest.h>

#include <cstddef>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "rvk/rvk.h"
#include "tests/support/isa.h"

namespace {

std::string detail() { return rvk_last_error_detail(); }

TEST(ErrorDetail, SplitNamesArgumentValueAndRange) {
  std::vector<uint8_t> frame(64 * 8 * 2), gray(64 * 8);
  EXPECT_EQ(rvk_yuv422_split(frame.data(), 128, 63, 8, RVK_FORMAT_YUYV, nullptr, gray.data(), 64,
                             nullptr, 0, nullptr, 0, nullptr, 0),
            RVK_ERR_ODD_WIDTH);
  EXPECT_EQ(detail(),
            "rvk_yuv422_split: width = 63 is odd, allowed: even widths >= 2 (4:2:2 pixel pairs)");
  EXPECT_EQ(rvk_yuv422_split(frame.data(), 128, 64, 8, RVK_FORMAT_YUYV, nullptr, gray.data(), 60,
                             nullptr, 0, nullptr, 0, nullptr, 0),
            RVK_ERR_STRIDE_TOO_SMALL);
  EXPECT_EQ(detail(),
            "rvk_yuv422_split: gray_stride = 60, allowed >= width * 1 = 64 (one row of gray)");
  rvk_split_params p;
  p.struct_size = sizeof p;
  ASSERT_EQ(rvk_split_params_default(&p), RVK_OK);
  p.field_hue_max = 300;
  EXPECT_EQ(rvk_yuv422_split(frame.data(), 128, 64, 8, RVK_FORMAT_YUYV, &p, gray.data(), 64,
                             nullptr, 0, nullptr, 0, nullptr, 0),
            RVK_ERR_BAD_PARAM);
  EXPECT_EQ(detail(), "rvk_yuv422_split: params->field_hue_max = 300, allowed 0 ... 255");
  EXPECT_EQ(rvk_yuv422_split(frame.data(), 128, 64, 8, 7, nullptr, gray.data(), 64, nullptr, 0,
                             nullptr, 0, nullptr, 0),
            RVK_ERR_BAD_FORMAT);
  EXPECT_NE(detail().find("format = 7"), std::string::npos);
  EXPECT_EQ(rvk_yuv422_split(frame.data(), 128, 64, 8, RVK_FORMAT_YUYV, nullptr, frame.data() + 8,
                             64, nullptr, 0, nullptr, 0, nullptr, 0),
            RVK_ERR_OVERLAP);
  EXPECT_EQ(detail().rfind("rvk_yuv422_split: src (", 0), 0u) << detail();
  // A successful call of a recording entry point clears it.
  EXPECT_EQ(rvk_yuv422_split(frame.data(), 128, 64, 8, RVK_FORMAT_YUYV, nullptr, gray.data(), 64,
                             nullptr, 0, nullptr, 0, nullptr, 0),
            RVK_OK);
  EXPECT_EQ(detail(), "");
}

TEST(ErrorDetail, OtherFamilies) {
  std::vector<uint8_t> gray(32 * 8), grad(32 * 8 * 2);
  rvk_cns_params cp;
  cp.struct_size = sizeof cp;
  ASSERT_EQ(rvk_cns_params_default(&cp), RVK_OK);
  cp.min_contrast = 256;
  EXPECT_EQ(rvk_cns(gray.data(), 32, 32, 8, &cp, grad.data(), 64), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(detail(), "rvk_cns: params->min_contrast = 256, allowed 0 ... 255");
  uint32_t hist[256];
  const rvk_rect r = {30, 0, 4, 4};
  EXPECT_EQ(rvk_histogram(gray.data(), 32, 32, 8, &r, hist), RVK_ERR_BAD_PARAM);
  EXPECT_NE(detail().find("rvk_histogram: rect = {x 30, y 0, width 4, height 4}"),
            std::string::npos)
      << detail();
  int64_t bytes = 0;
  EXPECT_EQ(rvk_hcl_table_size(9, 8, 8, &bytes), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(detail(),
            "rvk_hcl_table_size: bits_y = 9, bits_u = 8, bits_v = 8, allowed 1 ... 8 each and a "
            "sum <= 24");
  rvk_ball_table* t = nullptr;
  ASSERT_EQ(rvk_ball_table_create(&t), RVK_OK);
  EXPECT_EQ(rvk_ball_table_generate(t, nullptr, nullptr, 999, nullptr, nullptr), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(detail(), "rvk_ball_table_generate: threads = 999, allowed 0 (all cores) ... 256");
  rvk_ball_check_params bp;
  bp.struct_size = sizeof bp;
  ASSERT_EQ(rvk_ball_check_params_default(&bp), RVK_OK);
  bp.brightness_bonus = -1;
  const rvk_ball_candidate cand = {16, 4, 3};
  rvk_ball_check_result res;
  res.struct_size = sizeof res;
  EXPECT_EQ(rvk_ball_check(gray.data(), 32, 32, 8, t, &cand, &bp, &res), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(detail(), "rvk_ball_check: params->brightness_bonus = -1, allowed 0 ... 1000");
  rvk_ball_table_destroy(t);
}

TEST(ErrorDetail, FileErrorsNameThePathAndErrno) {
  rvk_ball_table* t = nullptr;
  ASSERT_EQ(rvk_ball_table_create(&t), RVK_OK);
  EXPECT_EQ(rvk_ball_table_load_file(t, "/nonexistent-rvk-dir/t.rvkball"), RVK_ERR_IO);
  EXPECT_EQ(detail(),
            "rvk_ball_table_load_file: cannot open \"/nonexistent-rvk-dir/t.rvkball\": No such "
            "file or directory");
  EXPECT_EQ(rvk_ball_table_save_file(t, "/nonexistent-rvk-dir/t.rvkball"), RVK_ERR_IO);
  // the temporary's name is unique (kernels/api/file_io.h); the detail names the target
  EXPECT_EQ(detail(),
            "rvk_ball_table_save_file: cannot create a temporary beside "
            "\"/nonexistent-rvk-dir/t.rvkball\": No such file or directory");
  EXPECT_EQ(rvk_ball_table_load_file(t, "/"), RVK_ERR_IO);
  EXPECT_EQ(detail(), "rvk_ball_table_load_file: \"/\" is not a regular file");
  rvk_ball_table_destroy(t);
}

TEST(ErrorDetail, DefaultsFillers) {
  rvk_split_params p;
  p.struct_size = 6;  // ends inside a field
  EXPECT_EQ(rvk_split_params_default(&p), RVK_ERR_BAD_STRUCT_SIZE);
  EXPECT_EQ(
      detail(),
      "rvk_split_params_default: params->struct_size = 6, allowed 4 or a multiple of 4 up to 20 "
      "(sizeof in this library)");
  EXPECT_EQ(rvk_cns_params_default(nullptr), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(detail(), "rvk_cns_params_default: params is NULL");
  rvk_ball_check_params b;
  b.struct_size = 12;  // not a multiple of 8 (the struct holds doubles)
  EXPECT_EQ(rvk_ball_check_params_default(&b), RVK_ERR_BAD_STRUCT_SIZE);
  EXPECT_NE(detail().find("params->struct_size = 12, allowed 4 or a multiple of 8"),
            std::string::npos)
      << detail();
}

TEST(ErrorDetail, SetIsa) {
  EXPECT_EQ(rvk_set_isa(3), RVK_ERR_BAD_PARAM);  // not an ISA bit
  EXPECT_EQ(detail().rfind("rvk_set_isa: isa = 3 (", 0), 0u) << detail();
  EXPECT_EQ(rvk_set_isa(RVK_ISA_AUTO), RVK_OK);
  EXPECT_EQ(detail(), "");
}

TEST(ErrorDetail, BallTableCalls) {
  const std::string P = std::to_string((1u << 20) - 1);  // the last pattern
  EXPECT_EQ(rvk_ball_sample_points(nullptr), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(detail(), "rvk_ball_sample_points: xyz is NULL");
  EXPECT_EQ(rvk_ball_table_create(nullptr), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(detail(), "rvk_ball_table_create: out is NULL");
  EXPECT_EQ(rvk_ball_table_clear(nullptr), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(detail(), "rvk_ball_table_clear: table is NULL");
  rvk_ball_table* t = nullptr;
  ASSERT_EQ(rvk_ball_table_create(&t), RVK_OK);
  EXPECT_EQ(detail(), "");
  EXPECT_EQ(rvk_ball_table_insert(t, 1u << 20), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(detail(), "rvk_ball_table_insert: pattern = 1048576, allowed 0 ... " + P);
  EXPECT_EQ(rvk_ball_table_count(t, nullptr), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(detail(), "rvk_ball_table_count: count is NULL");
  int32_t found = 0;
  EXPECT_EQ(rvk_ball_table_contains(t, 0xFFFFFFFFu, &found), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(detail(), "rvk_ball_table_contains: pattern = 4294967295, allowed 0 ... " + P);
  const uint32_t pats[3] = {1, 2, 1u << 21};
  uint8_t hits[3];
  EXPECT_EQ(rvk_ball_table_contains_batch(t, pats, 3, hits), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(detail(), "rvk_ball_table_contains_batch: patterns[2] = 2097152, allowed 0 ... " + P);
  EXPECT_EQ(rvk_ball_table_contains_batch(t, pats, -1, hits), RVK_ERR_BAD_SIZE);
  EXPECT_EQ(detail(), "rvk_ball_table_contains_batch: count = -1, allowed >= 0");
  uint8_t bits[16];
  EXPECT_EQ(rvk_ball_table_bits(t, bits, sizeof bits), RVK_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(detail(), "rvk_ball_table_bits: bytes = 16, allowed >= 131072 (one bit per pattern)");
  rvk_ball_table_info info;
  info.struct_size = 6;
  EXPECT_EQ(rvk_ball_table_info_get(t, &info), RVK_ERR_BAD_STRUCT_SIZE);
  EXPECT_EQ(detail(),
            "rvk_ball_table_info_get: info->struct_size = 6, allowed 4 or a multiple of 8 up to " +
                std::to_string(sizeof(rvk_ball_table_info)) + " (sizeof in this library)");
  rvk_ball_grid grid;
  grid.struct_size = sizeof grid;
  EXPECT_EQ(rvk_ball_grid_preset(99, &grid), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(detail(),
            "rvk_ball_grid_preset: preset = 99, allowed RVK_BALL_GRID_FULL_1DEG (1) or "
            "RVK_BALL_GRID_BHUMAN2016 (2)");
  int64_t need = 0;
  ASSERT_EQ(rvk_ball_table_save(t, nullptr, 0, &need), RVK_OK);
  std::vector<uint8_t> buf(static_cast<size_t>(need));
  int64_t written = 0;
  EXPECT_EQ(rvk_ball_table_save(t, buf.data(), need - 1, &written), RVK_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(detail(), "rvk_ball_table_save: buf_bytes = " + std::to_string(need - 1) +
                          ", allowed >= " + std::to_string(need) + " (the table's size)");
  ASSERT_EQ(rvk_ball_table_save(t, buf.data(), need, &written), RVK_OK);
  EXPECT_EQ(detail(), "");
  std::vector<uint8_t> bad = buf;
  bad[700] ^= 1;  // a bit of the set: only the checksum notices
  EXPECT_EQ(rvk_ball_table_load(t, bad.data(), need), RVK_ERR_CORRUPT_DATA);
  EXPECT_EQ(detail(), "rvk_ball_table_load: buf: checksum mismatch");
  bad = buf;
  bad[8] = 3;
  EXPECT_EQ(rvk_ball_table_load(t, bad.data(), need), RVK_ERR_INCOMPATIBLE_DATA);
  EXPECT_EQ(detail(), "rvk_ball_table_load: buf: format version 3, this library reads 1");
  EXPECT_EQ(rvk_ball_table_load(t, buf.data(), need - 1), RVK_ERR_CORRUPT_DATA);
  EXPECT_EQ(detail(), "rvk_ball_table_load: buf: " + std::to_string(need - 1) +
                          " bytes, a table has exactly " + std::to_string(need));
  EXPECT_EQ(rvk_ball_table_load(t, buf.data(), need), RVK_OK);
  EXPECT_EQ(detail(), "");
  rvk_ball_table_destroy(t);
}

TEST(ErrorDetail, HclTableFormatAndDefaults) {
  std::vector<uint8_t> table(8, 0);
  table[3] = 16;
  int64_t written = 0;
  EXPECT_EQ(rvk_hcl_table_save(nullptr, 1, 1, 1, table.data(), 8, nullptr, 0, &written),
            RVK_ERR_BAD_PARAM);
  EXPECT_EQ(detail(), "rvk_hcl_table_save: table[3] = 16, allowed 0 ... 15 (class ids)");
  table[3] = 1;
  std::vector<uint8_t> buf(136);
  ASSERT_EQ(rvk_hcl_table_save(nullptr, 1, 1, 1, table.data(), 8, buf.data(), 136, &written),
            RVK_OK);
  ASSERT_EQ(written, 136);
  std::vector<uint8_t> bad = buf;
  bad[124] ^= 2;  // a cell: only the checksum notices
  int32_t by = 0, bu = 0, bv = 0;
  EXPECT_EQ(rvk_hcl_table_load(bad.data(), 136, nullptr, &by, &bu, &bv, nullptr, 0),
            RVK_ERR_CORRUPT_DATA);
  EXPECT_EQ(detail(), "rvk_hcl_table_load: buf: checksum mismatch");
  bad = buf;
  bad[6] = 3;
  EXPECT_EQ(rvk_hcl_table_load(bad.data(), 136, nullptr, &by, &bu, &bv, nullptr, 0),
            RVK_ERR_INCOMPATIBLE_DATA);
  EXPECT_EQ(detail(), "rvk_hcl_table_load: buf: format version 3, this library reads 1");
  EXPECT_EQ(rvk_hcl_table_load(buf.data(), 136, nullptr, &by, &bu, &bv, table.data(), 7),
            RVK_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(detail(),
            "rvk_hcl_table_load: table_bytes = 7, allowed >= 8 (the stored table's cells)");
  EXPECT_EQ(rvk_hcl_table_load(buf.data(), 136, nullptr, &by, &bu, &bv, table.data(), 8), RVK_OK);
  EXPECT_EQ(detail(), "");
  rvk_hcl_classes cs;
  cs.struct_size = 12;  // too small for the five default classes
  EXPECT_EQ(rvk_hcl_classes_default(&cs), RVK_ERR_BAD_STRUCT_SIZE);
  EXPECT_EQ(detail(),
            "rvk_hcl_classes_default: classes->struct_size = 12, allowed a multiple of 4 from " +
                std::to_string(offsetof(rvk_hcl_classes, classes) + 5 * sizeof(rvk_hcl_class)) +
                " (the 5 default classes) up to " + std::to_string(sizeof(rvk_hcl_classes)));
}

TEST(ErrorDetail, DemoFrameAndSelectedIsa) {
  std::vector<uint8_t> frame(32 * 2 * 16);
  EXPECT_EQ(rvk_render_demo_frame(8, 16, frame.data(), 64), RVK_ERR_BAD_SIZE);
  EXPECT_EQ(detail(), "rvk_render_demo_frame: width = 8, height = 16, allowed: both >= 16");
  EXPECT_EQ(rvk_render_demo_frame(32, 16, frame.data(), 60), RVK_ERR_STRIDE_TOO_SMALL);
  EXPECT_EQ(detail(),
            "rvk_render_demo_frame: dst_stride = 60, allowed >= width * 2 = 64 (one row of dst)");
  EXPECT_EQ(rvk_render_demo_frame(32, 16, frame.data(), 64), RVK_OK);
  EXPECT_EQ(detail(), "");
  EXPECT_EQ(rvk_selected_isa(0), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(
      detail(),
      "rvk_selected_isa: kernel = 0, allowed RVK_KERNEL_SPLIT (1) ... RVK_KERNEL_BALL_FIT (9)");
  EXPECT_GT(rvk_selected_isa(RVK_KERNEL_CNS), 0);
  EXPECT_EQ(detail(), "");
}

TEST(ErrorDetail, BallFitAndDetect) {
  std::vector<uint8_t> cns(32 * 2 * 16), gray(32 * 16), scratch(2 * 32 * 16);
  rvk_ball_fit_candidate fc = {16, 8, 3, 600, 2};  // radius_max above 512
  int64_t n = 0;
  EXPECT_EQ(rvk_ball_fit_grid_count(&fc, &n), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(
      detail(),
      "rvk_ball_fit_grid_count: *candidate = {x 16, y 8, radius 3 ... 600, half_window 2}, allowed "
      "x, y -16777216 ... 16777216, radius_min 2 ... radius_max <= 512, half_window 0 ... 255");
  fc.radius_max = 4;
  rvk_ball_fit_result fr;
  fr.struct_size = 2;
  EXPECT_EQ(rvk_ball_fit(cns.data(), 64, 32, 16, &fc, &fr, nullptr, 0), RVK_ERR_BAD_STRUCT_SIZE);
  EXPECT_EQ(detail(),
            "rvk_ball_fit: result->struct_size = 2, allowed a multiple of 4 from 4 up to " +
                std::to_string(sizeof(rvk_ball_fit_result)));
  fr.struct_size = sizeof fr;
  EXPECT_EQ(rvk_ball_fit_batch(cns.data(), 63, 32, 16, &fc, 1, &fr), RVK_ERR_STRIDE_TOO_SMALL);
  EXPECT_EQ(detail(),
            "rvk_ball_fit_batch: cns_stride = 63, allowed >= width * 2 = 64 (one row of cns)");
  const int16_t offs[2] = {0, 0};
  const int8_t norms[2] = {100, 100};
  EXPECT_EQ(rvk_contour_fit(cns.data(), 64, 32, 16, offs, norms, 1, 16, 8, 2, &fr, nullptr, 0),
            RVK_ERR_BAD_PARAM);
  EXPECT_EQ(detail(), "rvk_contour_fit: normals[0] = (100, 100), allowed |x| + |y| <= 128");
  EXPECT_EQ(rvk_ball_fit_camera_params_default(nullptr), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(detail(), "rvk_ball_fit_camera_params_default: params is NULL");
  rvk_camera cam;
  cam.struct_size = 8;
  const rvk_ball_candidate_3d c3 = {0, 0, 2, 0.05};
  EXPECT_EQ(rvk_ball_fit_camera(cns.data(), 64, 32, 16, &cam, &c3, nullptr, &fr, nullptr, 0),
            RVK_ERR_BAD_STRUCT_SIZE);
  EXPECT_EQ(detail(),
            "rvk_ball_fit_camera: camera->struct_size = 8, allowed exactly sizeof(rvk_camera) = " +
                std::to_string(sizeof(rvk_camera)));
  EXPECT_EQ(rvk_ball_detect_params_default(nullptr), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(detail(), "rvk_ball_detect_params_default: params is NULL");
  const rvk_ball_candidate bc = {16, 8, 4};
  EXPECT_EQ(rvk_ball_detect_plan(&bc, nullptr, nullptr, nullptr), RVK_ERR_NO_OUTPUT);
  EXPECT_EQ(detail(), "rvk_ball_detect_plan: every output (fit, rect) is NULL: give at least one");
  EXPECT_EQ(rvk_ball_detect_scratch_bytes(0, 16, &n), RVK_ERR_BAD_SIZE);
  EXPECT_EQ(detail(), "rvk_ball_detect_scratch_bytes: width = 0, height = 16, allowed: both >= 1");
  rvk_ball_table* t = nullptr;
  ASSERT_EQ(rvk_ball_table_create(&t), RVK_OK);
  rvk_ball_detect_result dr;
  dr.struct_size = sizeof dr;
  EXPECT_EQ(rvk_ball_detect(gray.data(), 32, 32, 16, t, &bc, nullptr, scratch.data(), 100, &dr),
            RVK_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(detail(), "rvk_ball_detect: scratch_bytes = 100, allowed >= 2 * width * height = 1024");
  EXPECT_EQ(rvk_ball_detect_batch(gray.data(), 32, 32, 16, t, &bc, -2, nullptr, scratch.data(),
                                  1024, &dr),
            RVK_ERR_BAD_SIZE);
  EXPECT_EQ(detail(), "rvk_ball_detect_batch: count = -2, allowed >= 0");
  EXPECT_EQ(rvk_ball_detect(gray.data(), 32, 32, 16, t, &bc, nullptr, scratch.data(), 1024, &dr),
            RVK_OK);
  rvk_ball_check_result cr;
  cr.struct_size = 2;
  EXPECT_EQ(rvk_ball_check(gray.data(), 32, 32, 16, t, &bc, nullptr, &cr), RVK_ERR_BAD_STRUCT_SIZE);
  EXPECT_EQ(detail(),
            "rvk_ball_check: result->struct_size = 2, allowed a multiple of 4 from 4 up to " +
                std::to_string(sizeof(rvk_ball_check_result)));
  rvk_ball_table_destroy(t);
}

// One bad call of each function that records details: the status is an error and the detail
// begins with that function's name.
TEST(ErrorDetail, EveryFunctionNamesItself) {
  rvk_ball_table* t = nullptr;
  ASSERT_EQ(rvk_ball_table_create(&t), RVK_OK);
  uint8_t b[64] = {0};
  int64_t i64 = 0;
  int32_t i32 = 0;
  uint32_t u32 = 0;
  rvk_ball_grid grid;
  grid.struct_size = 2;
  rvk_ball_table_info info;
  info.struct_size = 2;
  rvk_hcl_classes cs;
  cs.struct_size = 2;
  rvk_ball_fit_candidate fc = {0, 0, 2, 2, 0};
  rvk_ball_fit_result fr;
  fr.struct_size = sizeof fr;
  const int16_t offs[2] = {0, 0};
  const int8_t norms[2] = {1, 0};
  const std::vector<std::pair<std::string, std::function<int32_t()>>> calls = {
      {"rvk_ball_sample_points", [] { return rvk_ball_sample_points(nullptr); }},
      {"rvk_ball_table_create", [] { return rvk_ball_table_create(nullptr); }},
      {"rvk_ball_table_clear", [] { return rvk_ball_table_clear(nullptr); }},
      {"rvk_ball_table_insert", [&] { return rvk_ball_table_insert(t, 1u << 20); }},
      {"rvk_ball_table_count", [&] { return rvk_ball_table_count(nullptr, &u32); }},
      {"rvk_ball_table_contains", [&] { return rvk_ball_table_contains(t, 0, nullptr); }},
      {"rvk_ball_table_contains_batch",
       [&] { return rvk_ball_table_contains_batch(nullptr, &u32, 1, b); }},
      {"rvk_ball_table_bits", [&] { return rvk_ball_table_bits(t, b, sizeof b); }},
      {"rvk_ball_table_info_get", [&] { return rvk_ball_table_info_get(t, &info); }},
      {"rvk_ball_grid_preset",
       [&] { return rvk_ball_grid_preset(RVK_BALL_GRID_FULL_1DEG, &grid); }},
      {"rvk_ball_table_generate",
       [&] { return rvk_ball_table_generate(t, nullptr, &grid, 1, nullptr, nullptr); }},
      {"rvk_ball_table_save", [&] { return rvk_ball_table_save(t, b, sizeof b, nullptr); }},
      {"rvk_ball_table_load", [&] { return rvk_ball_table_load(t, b, sizeof b); }},
      {"rvk_ball_table_save_file", [&] { return rvk_ball_table_save_file(t, nullptr); }},
      {"rvk_ball_table_load_file", [&] { return rvk_ball_table_load_file(nullptr, "x"); }},
      {"rvk_hcl_classes_default", [&] { return rvk_hcl_classes_default(&cs); }},
      {"rvk_hcl_table_size", [&] { return rvk_hcl_table_size(0, 1, 1, &i64); }},
      {"rvk_hcl_table_build", [&] { return rvk_hcl_table_build(nullptr, 1, 1, 1, 0, b, 4); }},
      {"rvk_hcl_table_save",
       [&] { return rvk_hcl_table_save(nullptr, 1, 1, 9, b, 8, nullptr, 0, &i64); }},
      {"rvk_hcl_table_load",
       [&] {
         return rvk_hcl_table_load(b, sizeof b, nullptr, &i32, nullptr, nullptr, nullptr, 0);
       }},
      {"rvk_render_demo_frame", [&] { return rvk_render_demo_frame(17, 16, b, 64); }},
      {"rvk_selected_isa", [] { return rvk_selected_isa(-1); }},
      {"rvk_set_isa", [] { return rvk_set_isa(-5); }},
      {"rvk_ball_fit_grid_count", [&] { return rvk_ball_fit_grid_count(&fc, nullptr); }},
      {"rvk_ball_fit", [&] { return rvk_ball_fit(b, 4, 2, 2, &fc, nullptr, nullptr, 0); }},
      {"rvk_ball_fit_batch", [&] { return rvk_ball_fit_batch(b, 4, 2, 2, &fc, -1, nullptr); }},
      {"rvk_contour_fit",
       [&] { return rvk_contour_fit(b, 4, 2, 2, offs, norms, 0, 0, 0, 0, &fr, nullptr, 0); }},
      {"rvk_ball_fit_camera_params_default",
       [] { return rvk_ball_fit_camera_params_default(nullptr); }},
      {"rvk_ball_fit_camera",
       [&] { return rvk_ball_fit_camera(b, 4, 2, 2, nullptr, nullptr, nullptr, &fr, nullptr, 0); }},
      {"rvk_ball_detect_params_default", [] { return rvk_ball_detect_params_default(nullptr); }},
      {"rvk_ball_detect_plan",
       [&] { return rvk_ball_detect_plan(nullptr, nullptr, &fc, nullptr); }},
      {"rvk_ball_detect_scratch_bytes", [&] { return rvk_ball_detect_scratch_bytes(4, -1, &i64); }},
      {"rvk_ball_detect",
       [&] { return rvk_ball_detect(b, 4, 4, 4, t, nullptr, nullptr, b, 64, nullptr); }},
      {"rvk_ball_detect_batch",
       [&] {
         return rvk_ball_detect_batch(b, 4, 4, 4, nullptr, nullptr, 0, nullptr, b, 64, nullptr);
       }},
  };
  for (const auto& c : calls) {
    const int32_t st = c.second();
    EXPECT_LT(st, 0) << c.first;
    EXPECT_EQ(detail().rfind(c.first + ": ", 0), 0u) << c.first << ": " << detail();
    EXPECT_GT(detail().size(), c.first.size() + 2) << c.first;
  }
  rvk_ball_table_destroy(t);
}

TEST(ErrorDetail, PerThread) {
  if (rvk_test::kEmulated)
    GTEST_SKIP() << "no threads under emulation (qemu-aarch64 hangs in pthread_create)";
  std::vector<uint8_t> gray(16 * 4), grad(16 * 4 * 2);
  EXPECT_EQ(rvk_cns(gray.data(), 16, 16, 0, nullptr, grad.data(), 32), RVK_ERR_BAD_SIZE);
  const std::string mine = detail();
  EXPECT_EQ(mine, "rvk_cns: width = 16, height = 0, allowed: both >= 1");
  std::string theirs;
  std::thread th([&] {
    theirs = detail();  // a new thread starts with none
    EXPECT_EQ(rvk_cns(gray.data(), 8, 16, 4, nullptr, grad.data(), 32), RVK_ERR_STRIDE_TOO_SMALL);
  });
  th.join();
  EXPECT_EQ(theirs, "");
  EXPECT_EQ(detail(), mine);  // untouched by the other thread's failure
}

}  // namespace
