// HCL entry points: argument validation in the documented order, no write on error, the
// default class set, table sizes, ISA introspection, struct_size rules.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <vector>

#include "rvk/rvk.h"
#include "tests/hcl_test_reference.h"

namespace rvk_test {
namespace {

TEST(HclApi, TableSize) {
  int64_t n = -1;
  EXPECT_EQ(rvk_hcl_table_size(8, 8, 8, &n), RVK_OK);
  EXPECT_EQ(n, 1 << 24);
  EXPECT_EQ(rvk_hcl_table_size(1, 1, 1, &n), RVK_OK);
  EXPECT_EQ(n, 8);
  EXPECT_EQ(rvk_hcl_table_size(3, 7, 2, &n), RVK_OK);
  EXPECT_EQ(n, 4096);
  n = -1;
  static const int kBad[][3] = {{0, 8, 8}, {9, 1, 1}, {8, -1, 8}, {8, 8, 9}};
  for (const int* b : kBad) EXPECT_EQ(rvk_hcl_table_size(b[0], b[1], b[2], &n), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(n, -1);
  EXPECT_EQ(rvk_hcl_table_size(8, 8, 8, nullptr), RVK_ERR_NULL_POINTER);
}

TEST(HclApi, DefaultClasses) {
  rvk_hcl_classes cs;
  cs.struct_size = sizeof cs;
  ASSERT_EQ(rvk_hcl_classes_default(&cs), RVK_OK);
  EXPECT_EQ(cs.struct_size, sizeof cs);
  EXPECT_EQ(cs.count, 5);
  EXPECT_EQ(cs.classes[0].id, RVK_HCL_CLASS_WHITE);
  EXPECT_EQ(cs.classes[2].id, RVK_HCL_CLASS_FIELD);
  EXPECT_EQ(rvk_hcl_classes_default(nullptr), RVK_ERR_NULL_POINTER);
  // Pure colours land where their names say.
  auto cls = [&](int r, int g, int b) { return hcl_ref::classify(cs, hcl_ref::hcl(r, g, b)); };
  EXPECT_EQ(cls(255, 255, 255), RVK_HCL_CLASS_WHITE);
  EXPECT_EQ(cls(10, 10, 12), RVK_HCL_CLASS_BLACK);
  EXPECT_EQ(cls(40, 140, 50), RVK_HCL_CLASS_FIELD);
  EXPECT_EQ(cls(255, 120, 0), RVK_HCL_CLASS_ORANGE);
  EXPECT_EQ(cls(230, 220, 20), RVK_HCL_CLASS_YELLOW);
  // NULL class set = the default one.
  std::vector<uint8_t> a(1 << 12), b(1 << 12);
  ASSERT_EQ(rvk_hcl_table_build(nullptr, 4, 4, 4, 1, a.data(), a.size()), RVK_OK);
  ASSERT_EQ(rvk_hcl_table_build(&cs, 4, 4, 4, 1, b.data(), b.size()), RVK_OK);
  EXPECT_TRUE(a == b);
}

TEST(HclApi, BuildErrors) {
  rvk_hcl_classes cs;
  cs.struct_size = sizeof cs;
  rvk_hcl_classes_default(&cs);
  std::vector<uint8_t> t(4096, 0x77);
  auto build = [&](const rvk_hcl_classes* c, int by, int bu, int bv, int threads, int64_t n) {
    return rvk_hcl_table_build(c, by, bu, bv, threads, t.data(), n);
  };
  EXPECT_EQ(rvk_hcl_table_build(&cs, 4, 4, 4, 1, nullptr, 4096), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(build(&cs, 0, 4, 4, 1, 4096), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(build(&cs, 8, 8, 9, 1, 4096), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(build(&cs, 4, 4, 4, 1, 4095), RVK_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(build(&cs, 4, 4, 4, -1, 4096), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(build(&cs, 4, 4, 4, 65, 4096), RVK_ERR_BAD_PARAM);
  rvk_hcl_classes bad = cs;
  bad.struct_size = 6;
  EXPECT_EQ(build(&bad, 4, 4, 4, 1, 4096), RVK_ERR_BAD_STRUCT_SIZE);
  bad.struct_size = sizeof bad + 4;
  EXPECT_EQ(build(&bad, 4, 4, 4, 1, 4096), RVK_ERR_BAD_STRUCT_SIZE);
  bad.struct_size = offsetof(rvk_hcl_classes, classes) + 4 * sizeof(rvk_hcl_class);  // 5 needed
  EXPECT_EQ(build(&bad, 4, 4, 4, 1, 4096), RVK_ERR_BAD_STRUCT_SIZE);
  bad = cs;
  bad.count = 16;
  EXPECT_EQ(build(&bad, 4, 4, 4, 1, 4096), RVK_ERR_BAD_PARAM);
  bad.count = -1;
  EXPECT_EQ(build(&bad, 4, 4, 4, 1, 4096), RVK_ERR_BAD_PARAM);
  const int fields = 7;
  for (int f = 0; f < fields; ++f) {
    for (int value : {-1, 256, 0, 16}) {
      bad = cs;
      int32_t* p = &bad.classes[1].id + f;
      *p = value;
      const rvk_hcl_class& c = bad.classes[1];
      const bool ok = c.id >= 1 && c.id <= 15 && c.h_min >= 0 && c.h_min <= 255 && c.h_max >= 0 &&
                      c.h_max <= 255 && c.c_min >= 0 && c.c_min <= c.c_max && c.c_max <= 255 &&
                      c.l_min >= 0 && c.l_min <= c.l_max && c.l_max <= 255;
      EXPECT_EQ(build(&bad, 4, 4, 4, 1, 4096), ok ? RVK_OK : RVK_ERR_BAD_PARAM)
          << f << " " << value;
    }
  }
  std::vector<uint8_t> before = t;
  bad = cs;
  bad.classes[0].c_min = 31;  // > c_max 30
  EXPECT_EQ(build(&bad, 4, 4, 4, 1, 4096), RVK_ERR_BAD_PARAM);
  EXPECT_TRUE(t == before);  // no write on error
  // An older, shorter struct with only the classes it counts is accepted.
  rvk_hcl_classes small = cs;
  small.count = 2;
  small.struct_size = offsetof(rvk_hcl_classes, classes) + 2 * sizeof(rvk_hcl_class);
  EXPECT_EQ(build(&small, 4, 4, 4, 1, 4096), RVK_OK);
  // The class set inside the table buffer.
  std::vector<uint8_t> big(8192);
  std::memcpy(big.data() + 100, &cs, sizeof cs);
  EXPECT_EQ(rvk_hcl_table_build(reinterpret_cast<const rvk_hcl_classes*>(big.data() + 100), 4, 4, 4,
                                1, big.data(), 4096),
            RVK_ERR_OVERLAP);
}

TEST(HclApi, ApplyAndPlanesErrors) {
  std::vector<uint8_t> t(4096, 3), src(2 * 8 * 4, 128), dst(8 * 4, 0x77), before = dst;
  auto apply = [&](const uint8_t* s, int64_t ss, int w, int h, int fmt, const uint8_t* tab,
                   int64_t tn, int by, uint8_t* d, int64_t ds) {
    return rvk_hcl_apply(s, ss, w, h, fmt, tab, tn, by, 4, 4, d, ds);
  };
  const int Y = RVK_FORMAT_YUYV;
  EXPECT_EQ(apply(nullptr, 16, 8, 4, Y, t.data(), 4096, 4, dst.data(), 8), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(apply(src.data(), 16, 8, 4, Y, nullptr, 4096, 4, dst.data(), 8), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(apply(src.data(), 16, 8, 4, Y, t.data(), 4096, 4, nullptr, 8), RVK_ERR_NULL_POINTER);
  EXPECT_EQ(apply(src.data(), 16, 0, 4, Y, t.data(), 4096, 4, dst.data(), 8), RVK_ERR_BAD_SIZE);
  EXPECT_EQ(apply(src.data(), 16, 8, -1, Y, t.data(), 4096, 4, dst.data(), 8), RVK_ERR_BAD_SIZE);
  EXPECT_EQ(apply(src.data(), 16, 7, 4, Y, t.data(), 4096, 4, dst.data(), 8), RVK_ERR_ODD_WIDTH);
  EXPECT_EQ(apply(src.data(), 15, 8, 4, Y, t.data(), 4096, 4, dst.data(), 8),
            RVK_ERR_STRIDE_TOO_SMALL);
  EXPECT_EQ(apply(src.data(), 16, 8, 4, Y, t.data(), 4096, 4, dst.data(), 7),
            RVK_ERR_STRIDE_TOO_SMALL);
  EXPECT_EQ(apply(src.data(), INT64_MAX / 2, 8, 4, Y, t.data(), 4096, 4, dst.data(), 8),
            RVK_ERR_SIZE_OVERFLOW);
  EXPECT_EQ(apply(src.data(), 16, 8, 4, 3, t.data(), 4096, 4, dst.data(), 8), RVK_ERR_BAD_FORMAT);
  EXPECT_EQ(apply(src.data(), 16, 8, 4, Y, t.data(), 4096, 0, dst.data(), 8), RVK_ERR_BAD_PARAM);
  EXPECT_EQ(apply(src.data(), 16, 8, 4, Y, t.data(), 4095, 4, dst.data(), 8),
            RVK_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(apply(src.data(), 16, 8, 4, Y, t.data(), 4096, 4, src.data() + 8, 8), RVK_ERR_OVERLAP);
  EXPECT_EQ(apply(src.data(), 16, 8, 4, Y, t.data(), 4096, 4, t.data() + 100, 8), RVK_ERR_OVERLAP);
  EXPECT_TRUE(dst == before);
  EXPECT_EQ(apply(src.data(), 16, 8, 4, Y, t.data(), 4096, 4, dst.data(), 8), RVK_OK);
  EXPECT_EQ(dst, std::vector<uint8_t>(dst.size(), 3));

  std::vector<uint8_t> h(32, 0x77), c(32, 0x77), l(32, 0x77);
  EXPECT_EQ(rvk_hcl_planes(nullptr, 16, 8, 4, Y, h.data(), 8, c.data(), 8, l.data(), 8),
            RVK_ERR_NULL_POINTER);
  EXPECT_EQ(rvk_hcl_planes(src.data(), 16, 8, 4, Y, nullptr, 8, nullptr, 8, nullptr, 8),
            RVK_ERR_NO_OUTPUT);
  EXPECT_EQ(rvk_hcl_planes(src.data(), 16, 8, 0, Y, h.data(), 8, nullptr, 8, nullptr, 8),
            RVK_ERR_BAD_SIZE);
  EXPECT_EQ(rvk_hcl_planes(src.data(), 16, 5, 4, Y, h.data(), 8, nullptr, 8, nullptr, 8),
            RVK_ERR_ODD_WIDTH);
  EXPECT_EQ(rvk_hcl_planes(src.data(), 16, 8, 4, Y, h.data(), 8, c.data(), 7, nullptr, 8),
            RVK_ERR_STRIDE_TOO_SMALL);
  EXPECT_EQ(rvk_hcl_planes(src.data(), 16, 8, 4, 0, h.data(), 8, nullptr, 8, nullptr, 8),
            RVK_ERR_BAD_FORMAT);
  EXPECT_EQ(rvk_hcl_planes(src.data(), 16, 8, 4, Y, h.data(), 8, h.data() + 4, 8, nullptr, 8),
            RVK_ERR_OVERLAP);
  EXPECT_EQ(h, std::vector<uint8_t>(32, 0x77));
  // Grey input (U = V = 128, Y = 128): H = C = 0, L = 128; only the given planes are written.
  EXPECT_EQ(
      rvk_hcl_planes(src.data(), 16, 8, 4, RVK_FORMAT_UYVY, nullptr, 8, c.data(), 8, l.data(), 8),
      RVK_OK);
  EXPECT_EQ(c, std::vector<uint8_t>(32, 0));
  EXPECT_EQ(l, std::vector<uint8_t>(32, 128));
  EXPECT_EQ(h, std::vector<uint8_t>(32, 0x77));
}

TEST(HclApi, SelectedIsa) {
  const uint32_t supported = rvk_isas_supported();
  for (int k : {RVK_KERNEL_HCL_BUILD, RVK_KERNEL_HCL_APPLY, RVK_KERNEL_HCL_PLANES}) {
    const int32_t isa = rvk_selected_isa(k);
    EXPECT_GT(isa, 0);
    EXPECT_TRUE(supported & static_cast<uint32_t>(isa));
  }
  EXPECT_EQ(rvk_selected_isa(RVK_KERNEL_HCL_PLANES), RVK_ISA_PORTABLE);
  if (rvk_get_isa() == RVK_ISA_AUTO) {  // the widest x86 path the CPU has
    const int32_t widest = (supported & RVK_ISA_AVX512) ? RVK_ISA_AVX512
                           : (supported & RVK_ISA_AVX2) ? RVK_ISA_AVX2
                                                        : 0;
    if (widest != 0) {
      EXPECT_EQ(rvk_selected_isa(RVK_KERNEL_HCL_BUILD), widest);
      EXPECT_EQ(rvk_selected_isa(RVK_KERNEL_HCL_APPLY), widest);
    }
  }
}

}  // namespace
}  // namespace rvk_test
