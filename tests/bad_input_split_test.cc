// The bad-input matrix (tests/support/bad_input.h) of split: rvk_split_params_default and
// rvk_yuv422_split.
#include "tests/support/bad_input.h"

namespace rvk_test {
namespace {

using namespace bad_input;  // the matrix vocabulary: Env, Case, run_cases, W, H, kHuge, ...

TEST(BadInputMatrix, Split) {
#define SPLIT(src, ss, w, h, fmt, p, g, gs) \
  rvk_yuv422_split(src, ss, w, h, fmt, p, g, gs, nullptr, 0, nullptr, 0, nullptr, 0)
  run_cases({
    CASE("params_default NULL", RVK_ERR_NULL_POINTER, RUN(rvk_split_params_default(nullptr))),
        CASE("NULL src", RVK_ERR_NULL_POINTER,
             RUN(SPLIT(nullptr, 2 * W, W, H, 1, nullptr, e.out(), W))),
        CASE("no output", RVK_ERR_NO_OUTPUT,
             RUN(SPLIT(e.yuyv.data(), 2 * W, W, H, 1, nullptr, nullptr, W))),
        CASE("zero width", RVK_ERR_BAD_SIZE,
             RUN(SPLIT(e.yuyv.data(), 2 * W, 0, H, 1, nullptr, e.out(), W))),
        CASE("negative height", RVK_ERR_BAD_SIZE,
             RUN(SPLIT(e.yuyv.data(), 2 * W, W, -1, 1, nullptr, e.out(), W))),
        CASE("odd width", RVK_ERR_ODD_WIDTH,
             RUN(SPLIT(e.yuyv.data(), 2 * W, W - 1, H, 1, nullptr, e.out(), W))),
        CASE("huge odd width", RVK_ERR_ODD_WIDTH,
             RUN(SPLIT(e.yuyv.data(), kHuge, INT32_MAX, H, 1, nullptr, e.out(), kHuge))),
        CASE("short src stride", RVK_ERR_STRIDE_TOO_SMALL,
             RUN(SPLIT(e.yuyv.data(), 2 * W - 1, W, H, 1, nullptr, e.out(), W))),
        CASE("negative stride", RVK_ERR_STRIDE_TOO_SMALL,
             RUN(SPLIT(e.yuyv.data(), -2 * W, W, H, 1, nullptr, e.out(), W))),
        CASE("short output stride", RVK_ERR_STRIDE_TOO_SMALL,
             RUN(SPLIT(e.yuyv.data(), 2 * W, W, H, 1, nullptr, e.out(), W - 1))),
        CASE("overflowing span", RVK_ERR_SIZE_OVERFLOW,
             RUN(SPLIT(e.yuyv.data(), kHuge, W, H, 1, nullptr, e.out(), W))),
        CASE("overflowing rows", RVK_ERR_SIZE_OVERFLOW,
             RUN(SPLIT(e.yuyv.data(), INT64_MAX / 1000, W, INT32_MAX, 1, nullptr, e.out(), W))),
        CASE("format 0", RVK_ERR_BAD_FORMAT,
             RUN(SPLIT(e.yuyv.data(), 2 * W, W, H, 0, nullptr, e.out(), W))),
        CASE("format -1", RVK_ERR_BAD_FORMAT,
             RUN(SPLIT(e.yuyv.data(), 2 * W, W, H, -1, nullptr, e.out(), W))),
        CASE("struct_size 6", RVK_ERR_BAD_STRUCT_SIZE, e.sparams.struct_size = 6;
             RUN(SPLIT(e.yuyv.data(), 2 * W, W, H, 1, &e.sparams, e.out(), W))),
        CASE("struct_size larger", RVK_ERR_BAD_STRUCT_SIZE,
             e.sparams.struct_size = sizeof e.sparams + 4;
             RUN(SPLIT(e.yuyv.data(), 2 * W, W, H, 1, &e.sparams, e.out(), W))),
        CASE("saturation 257", RVK_ERR_BAD_PARAM, e.sparams.max_non_color_saturation = 257;
             RUN(SPLIT(e.yuyv.data(), 2 * W, W, H, 1, &e.sparams, e.out(), W))),
        CASE("hue min -1", RVK_ERR_BAD_PARAM, e.sparams.field_hue_min = -1;
             RUN(SPLIT(e.yuyv.data(), 2 * W, W, H, 1, &e.sparams, e.out(), W))),
        CASE("output inside input", RVK_ERR_OVERLAP,
             RUN(SPLIT(e.yuyv.data(), 2 * W, W, H, 1, nullptr, e.yuyv.data() + 5, W))),
        CASE("two outputs overlap", RVK_ERR_OVERLAP,
             RUN(rvk_yuv422_split(e.yuyv.data(), 2 * W, W, H, 1, nullptr, e.out(), W, nullptr, 0,
                                  e.out(W * H - 1), W, nullptr, 0))),
  });
#undef SPLIT
}

}  // namespace
}  // namespace rvk_test
