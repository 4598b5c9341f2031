// rvk_last_error_detail: which function, which argument, its value and the allowed range (or
// the path and errno text), per thread, cleared when a recording entry point starts.
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "rvk/rvk.h"

namespace {

std::string detail() { return rvk_last_error_detail(); }

TEST(ErrorDetail, SplitNamesArgumentValueAndRange) {
  std::vector<uint8_t> frame(64 * 8 * 2), gray(64 * 8);
  EXPECT_EQ(rvk_yuv422_split(frame.data(), 128, 63, 8, RVK_FORMAT_YUYV, nullptr, gray.data(), 64, nullptr, 0,
                             nullptr, 0, nullptr, 0),
            RVK_ERR_ODD_WIDTH);
  EXPECT_EQ(detail(), "rvk_yuv422_split: width = 63 is odd, allowed: even widths >= 2 (4:2:2 pixel pairs)");
  EXPECT_EQ(rvk_yuv422_split(frame.data(), 128, 64, 8, RVK_FORMAT_YUYV, nullptr, gray.data(), 60, nullptr, 0,
                             nullptr, 0, nullptr, 0),
            RVK_ERR_STRIDE_TOO_SMALL);
  EXPECT_EQ(detail(), "rvk_yuv422_split: gray_stride = 60, allowed >= width * 1 = 64 (one row of gray)");
  rvk_split_params p;
  p.struct_size = sizeof p;
  ASSERT_EQ(rvk_split_params_default(&p), RVK_OK);
  p.field_hue_max = 300;
  EXPECT_EQ(rvk_yuv422_split(frame.data(), 128, 64, 8, RVK_FORMAT_YUYV, &p, gray.data(), 64, nullptr, 0, nullptr,
                             0, nullptr, 0),
            RVK_ERR_BAD_PARAM);
  EXPECT_EQ(detail(), "rvk_yuv422_split: params->field_hue_max = 300, allowed 0 ... 255");
  EXPECT_EQ(rvk_yuv422_split(frame.data(), 128, 64, 8, 7, nullptr, gray.data(), 64, nullptr, 0, nullptr, 0,
                             nullptr, 0),
            RVK_ERR_BAD_FORMAT);
  EXPECT_NE(detail().find("format = 7"), std::string::npos);
  EXPECT_EQ(rvk_yuv422_split(frame.data(), 128, 64, 8, RVK_FORMAT_YUYV, nullptr, frame.data() + 8, 64, nullptr, 0,
                             nullptr, 0, nullptr, 0),
            RVK_ERR_OVERLAP);
  EXPECT_EQ(detail().rfind("rvk_yuv422_split: src (", 0), 0u) << detail();
  // A successful call of a recording entry point clears it.
  EXPECT_EQ(rvk_yuv422_split(frame.data(), 128, 64, 8, RVK_FORMAT_YUYV, nullptr, gray.data(), 64, nullptr, 0,
                             nullptr, 0, nullptr, 0),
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
  EXPECT_NE(detail().find("rvk_histogram: rect = {x 30, y 0, width 4, height 4}"), std::string::npos) << detail();
  int64_t bytes = 0;
  EXPECT_EQ(rvk_hcl_table_size(9, 8, 8, &bytes), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(detail(), "rvk_hcl_table_size: bits_y = 9, bits_u = 8, bits_v = 8, allowed 1 ... 8 each and a sum <= 24");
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
  EXPECT_EQ(detail(), "rvk_ball_table_load_file: cannot open \"/nonexistent-rvk-dir/t.rvkball\": No such file or directory");
  EXPECT_EQ(rvk_ball_table_save_file(t, "/nonexistent-rvk-dir/t.rvkball"), RVK_ERR_IO);
  // the temporary's name is unique (kernels/api/file_io.h); the detail names the target
  EXPECT_EQ(detail(), "rvk_ball_table_save_file: cannot create a temporary beside "
                      "\"/nonexistent-rvk-dir/t.rvkball\": No such file or directory");
  EXPECT_EQ(rvk_ball_table_load_file(t, "/"), RVK_ERR_IO);
  EXPECT_EQ(detail(), "rvk_ball_table_load_file: \"/\" is not a regular file");
  rvk_ball_table_destroy(t);
}

TEST(ErrorDetail, DefaultsFillers) {
  rvk_split_params p;
  p.struct_size = 6;  // ends inside a field
  EXPECT_EQ(rvk_split_params_default(&p), RVK_ERR_BAD_STRUCT_SIZE);
  EXPECT_EQ(detail(), "rvk_split_params_default: params->struct_size = 6, allowed 4 or a multiple of 4 up to 20 "
                      "(sizeof in this library)");
  EXPECT_EQ(rvk_cns_params_default(nullptr), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(detail(), "rvk_cns_params_default: params is NULL");
  rvk_ball_check_params b;
  b.struct_size = 12;  // not a multiple of 8 (the struct holds doubles)
  EXPECT_EQ(rvk_ball_check_params_default(&b), RVK_ERR_BAD_STRUCT_SIZE);
  EXPECT_NE(detail().find("params->struct_size = 12, allowed 4 or a multiple of 8"), std::string::npos) << detail();
}

TEST(ErrorDetail, SetIsa) {
  EXPECT_EQ(rvk_set_isa(3), RVK_ERR_BAD_PARAM);  // not an ISA bit
  EXPECT_EQ(detail().rfind("rvk_set_isa: isa = 3 (", 0), 0u) << detail();
  EXPECT_EQ(rvk_set_isa(RVK_ISA_AUTO), RVK_OK);
  EXPECT_EQ(detail(), "");
}

TEST(ErrorDetail, PerThread) {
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
