// The bad-input matrix (tests/support/bad_input.h) of CNS: rvk_cns_params_default, rvk_cns and
// rvk_cns_rois.
#include "tests/support/bad_input.h"

namespace rvk_test {
namespace {

using namespace bad_input;  // the matrix vocabulary: Env, Case, run_cases, W, H, kHuge, ...

TEST(BadInputMatrix, Cns) {
  static const rvk_rect r1{1, 1, 4, 2};
  run_cases({
    CASE("params_default NULL", RVK_ERR_NULL_POINTER, RUN(rvk_cns_params_default(nullptr))),
        CASE("NULL src", RVK_ERR_NULL_POINTER,
             RUN(rvk_cns(nullptr, W, W, H, nullptr, e.out(), 2 * W))),
        CASE("NULL dst", RVK_ERR_NULL_POINTER,
             RUN(rvk_cns(e.gray.data(), W, W, H, nullptr, nullptr, 2 * W))),
        CASE("zero width", RVK_ERR_BAD_SIZE,
             RUN(rvk_cns(e.gray.data(), W, 0, H, nullptr, e.out(), 2 * W))),
        CASE("negative height", RVK_ERR_BAD_SIZE,
             RUN(rvk_cns(e.gray.data(), W, W, INT32_MIN, nullptr, e.out(), 2 * W))),
        CASE("short src stride", RVK_ERR_STRIDE_TOO_SMALL,
             RUN(rvk_cns(e.gray.data(), W - 1, W, H, nullptr, e.out(), 2 * W))),
        CASE("short dst stride", RVK_ERR_STRIDE_TOO_SMALL,
             RUN(rvk_cns(e.gray.data(), W, W, H, nullptr, e.out(), 2 * W - 1))),
        CASE("negative dst stride", RVK_ERR_STRIDE_TOO_SMALL,
             RUN(rvk_cns(e.gray.data(), W, W, H, nullptr, e.out(), -2 * W))),
        CASE("huge width, stride too small", RVK_ERR_STRIDE_TOO_SMALL,
             RUN(rvk_cns(e.gray.data(), INT32_MAX, INT32_MAX, H, nullptr, e.out(), INT32_MAX))),
        CASE("overflow", RVK_ERR_SIZE_OVERFLOW,
             RUN(rvk_cns(e.gray.data(), kHuge, W, H, nullptr, e.out(), 2 * W))),
        CASE("dst overflow", RVK_ERR_SIZE_OVERFLOW,
             RUN(rvk_cns(e.gray.data(), W, W, INT32_MAX, nullptr, e.out(), INT64_MAX / 1000))),
        CASE("struct_size 0", RVK_ERR_BAD_STRUCT_SIZE, e.cparams.struct_size = 0;
             RUN(rvk_cns(e.gray.data(), W, W, H, &e.cparams, e.out(), 2 * W))),
        CASE("struct_size 5", RVK_ERR_BAD_STRUCT_SIZE, e.cparams.struct_size = 5;
             RUN(rvk_cns(e.gray.data(), W, W, H, &e.cparams, e.out(), 2 * W))),
        CASE("struct_size 12", RVK_ERR_BAD_STRUCT_SIZE, e.cparams.struct_size = 12;
             RUN(rvk_cns(e.gray.data(), W, W, H, &e.cparams, e.out(), 2 * W))),
        CASE("min_contrast -1", RVK_ERR_BAD_PARAM, e.cparams.min_contrast = -1;
             RUN(rvk_cns(e.gray.data(), W, W, H, &e.cparams, e.out(), 2 * W))),
        CASE("min_contrast 256", RVK_ERR_BAD_PARAM, e.cparams.min_contrast = 256;
             RUN(rvk_cns(e.gray.data(), W, W, H, &e.cparams, e.out(), 2 * W))),
        CASE("dst inside src", RVK_ERR_OVERLAP,
             RUN(rvk_cns(e.gray.data(), W, W, 1, nullptr, e.gray.data() + 4, 2 * W))),
        CASE("rois NULL src", RVK_ERR_NULL_POINTER,
             RUN(rvk_cns_rois(nullptr, W, W, H, nullptr, &r1, 1, e.out(), 2 * W))),
        CASE("rois NULL dst", RVK_ERR_NULL_POINTER,
             RUN(rvk_cns_rois(e.gray.data(), W, W, H, nullptr, &r1, 1, nullptr, 2 * W))),
        CASE("rois NULL rects", RVK_ERR_NULL_POINTER,
             RUN(rvk_cns_rois(e.gray.data(), W, W, H, nullptr, nullptr, 1, e.out(), 2 * W))),
        CASE("rois count 0, NULL rects (OK)", RVK_OK,
             RUN(rvk_cns_rois(e.gray.data(), W, W, H, nullptr, nullptr, 0, e.out(), 2 * W))),
        CASE("rois count -1", RVK_ERR_BAD_SIZE,
             RUN(rvk_cns_rois(e.gray.data(), W, W, H, nullptr, &r1, -1, e.out(), 2 * W))),
        CASE("rois zero width", RVK_ERR_BAD_SIZE,
             RUN(rvk_cns_rois(e.gray.data(), W, 0, H, nullptr, &r1, 1, e.out(), 2 * W))),
        CASE("rois short dst stride", RVK_ERR_STRIDE_TOO_SMALL,
             RUN(rvk_cns_rois(e.gray.data(), W, W, H, nullptr, &r1, 1, e.out(), W))),
        CASE("rois overflow", RVK_ERR_SIZE_OVERFLOW,
             RUN(rvk_cns_rois(e.gray.data(), kHuge, W, H, nullptr, &r1, 1, e.out(), 2 * W))),
        CASE("rois struct_size larger", RVK_ERR_BAD_STRUCT_SIZE, e.cparams.struct_size = 16;
             RUN(rvk_cns_rois(e.gray.data(), W, W, H, &e.cparams, &r1, 1, e.out(), 2 * W))),
        CASE("rois min_contrast 1000", RVK_ERR_BAD_PARAM, e.cparams.min_contrast = 1000;
             RUN(rvk_cns_rois(e.gray.data(), W, W, H, &e.cparams, &r1, 1, e.out(), 2 * W))),
        CASE("rois rect width -1", RVK_ERR_BAD_PARAM,
             const rvk_rect r[2] = {{0, 0, 2, 2}, {1, 1, -1, 2}};
             RUN(rvk_cns_rois(e.gray.data(), W, W, H, nullptr, r, 2, e.out(), 2 * W))),
        CASE("rois rect height INT32_MIN", RVK_ERR_BAD_PARAM, const rvk_rect r{0, 0, 2, INT32_MIN};
             RUN(rvk_cns_rois(e.gray.data(), W, W, H, nullptr, &r, 1, e.out(), 2 * W))),
        CASE("rois dst inside src", RVK_ERR_OVERLAP,
             RUN(rvk_cns_rois(e.gray.data(), W, W, 1, nullptr, &r1, 1, e.gray.data() + 1, 2 * W))),
        CASE("rois rects inside dst", RVK_ERR_OVERLAP, std::memcpy(e.out(40), &r1, sizeof r1);
             RUN(rvk_cns_rois(e.gray.data(), W, W, H, nullptr,
                              reinterpret_cast<const rvk_rect*>(e.out(40)), 1, e.out(), 2 * W))),
  });
}

}  // namespace
}  // namespace rvk_test
