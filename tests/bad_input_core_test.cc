// The bad-input matrix (tests/support/bad_input.h) of the core entry points: status and ISA
// functions, the functions that fill a caller's struct (every family's *_default, the grid preset,
// the table info) and the demo frame.
#include "tests/support/bad_input.h"

namespace rvk_test {
namespace {

using namespace bad_input;  // the matrix vocabulary: Env, Case, run_cases, W, H, kHuge, ...

TEST(BadInputMatrix, CoreAndIsa) {
  EXPECT_STREQ(rvk_status_string(1), "unknown rvk status");
  EXPECT_STREQ(rvk_status_string(-18), "unknown rvk status");
  EXPECT_STREQ(rvk_status_string(INT32_MIN), "unknown rvk status");
  for (int32_t s = 0; s >= RVK_ERR_CANCELLED; --s)
    EXPECT_STRNE(rvk_status_string(s), "unknown rvk status");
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
    EXPECT_EQ(e.run([&] { return rvk_set_isa(isa); }), RVK_ERR_UNSUPPORTED_ISA)
        << rvk_isa_name(isa);
    EXPECT_TRUE(e.failures.empty());
  }
}

// The functions that fill a caller's struct read its struct_size: outside the rule of rvk.h they
// refuse and write nothing (the arena's own 0xA5A5A5A5 included).
TEST(BadInputMatrix, FillFunctions) {
#define FILL_CASES(label, T, CALL)                                                  \
  CASE(label " size 0xA5A5A5A5", RVK_ERR_BAD_STRUCT_SIZE,                           \
       RUN(CALL(reinterpret_cast<T*>(e.out())))),                                   \
      CASE(label " size 0", RVK_ERR_BAD_STRUCT_SIZE, put(&e.arena, 0, uint32_t{0}); \
           RUN(CALL(reinterpret_cast<T*>(e.out())))),                               \
      CASE(label " size 2", RVK_ERR_BAD_STRUCT_SIZE, put(&e.arena, 0, uint32_t{2}); \
           RUN(CALL(reinterpret_cast<T*>(e.out())))),                               \
      CASE(label " size sizeof + 8", RVK_ERR_BAD_STRUCT_SIZE,                       \
           put(&e.arena, 0, static_cast<uint32_t>(sizeof(T) + 8));                  \
           RUN(CALL(reinterpret_cast<T*>(e.out())))),                               \
      CASE(label " size 6", RVK_ERR_BAD_STRUCT_SIZE, put(&e.arena, 0, uint32_t{6}); \
           RUN(CALL(reinterpret_cast<T*>(e.out()))))
#define GRID_PRESET(g) rvk_ball_grid_preset(RVK_BALL_GRID_BHUMAN2016, g)
#define INFO_GET(i) rvk_ball_table_info_get(e.table, i)
  run_cases({
    FILL_CASES("split_params_default", rvk_split_params, rvk_split_params_default),
        FILL_CASES("cns_params_default", rvk_cns_params, rvk_cns_params_default),
        FILL_CASES("hcl_classes_default", rvk_hcl_classes, rvk_hcl_classes_default),
        FILL_CASES("ball_check_params_default", rvk_ball_check_params,
                   rvk_ball_check_params_default),
        FILL_CASES("ball_grid_preset", rvk_ball_grid, GRID_PRESET),
        FILL_CASES("ball_table_info_get", rvk_ball_table_info, INFO_GET),
        // doubles inside: a size that ends inside one; the classes: too small for the five defaults
        CASE("ball_check_params_default size 12", RVK_ERR_BAD_STRUCT_SIZE,
             put(&e.arena, 0, uint32_t{12});
             RUN(rvk_ball_check_params_default(reinterpret_cast<rvk_ball_check_params*>(e.out())))),
        CASE("hcl_classes_default 4 entries", RVK_ERR_BAD_STRUCT_SIZE,
             put(&e.arena, 0,
                 static_cast<uint32_t>(offsetof(rvk_hcl_classes, classes) +
                                       4 * sizeof(rvk_hcl_class)));
             RUN(rvk_hcl_classes_default(reinterpret_cast<rvk_hcl_classes*>(e.out())))),
        CASE("hcl_classes_default size 4", RVK_ERR_BAD_STRUCT_SIZE, put(&e.arena, 0, uint32_t{4});
             RUN(rvk_hcl_classes_default(reinterpret_cast<rvk_hcl_classes*>(e.out())))),
        CASE("grid_preset 0 before the size", RVK_ERR_BAD_PARAM,
             RUN(rvk_ball_grid_preset(0, reinterpret_cast<rvk_ball_grid*>(e.out())))),
  });
#undef INFO_GET
#undef GRID_PRESET
#undef FILL_CASES
}

TEST(BadInputMatrix, DemoFrame) {
  run_cases({
      CASE("NULL dst", RVK_ERR_NULL_POINTER, RUN(rvk_render_demo_frame(16, 16, nullptr, 32))),
      CASE("width 14", RVK_ERR_BAD_SIZE, RUN(rvk_render_demo_frame(14, 16, e.out(), 32))),
      CASE("height 15", RVK_ERR_BAD_SIZE, RUN(rvk_render_demo_frame(16, 15, e.out(), 32))),
      CASE("negative width", RVK_ERR_BAD_SIZE, RUN(rvk_render_demo_frame(-16, 16, e.out(), 32))),
      CASE("odd width", RVK_ERR_ODD_WIDTH, RUN(rvk_render_demo_frame(17, 16, e.out(), 34))),
      CASE("short stride", RVK_ERR_STRIDE_TOO_SMALL,
           RUN(rvk_render_demo_frame(16, 16, e.out(), 31))),
      CASE("negative stride", RVK_ERR_STRIDE_TOO_SMALL,
           RUN(rvk_render_demo_frame(16, 16, e.out(), -32))),
      CASE("overflow", RVK_ERR_SIZE_OVERFLOW, RUN(rvk_render_demo_frame(16, 16, e.out(), kHuge))),
  });
}

}  // namespace
}  // namespace rvk_test
