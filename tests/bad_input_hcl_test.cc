// The bad-input matrix (tests/support/bad_input.h) of HCL: table size, build, apply, planes, save
// and load.
#include "tests/support/bad_input.h"

namespace rvk_test {
namespace {

using namespace bad_input;  // the matrix vocabulary: Env, Case, run_cases, W, H, kHuge, ...

TEST(BadInputMatrix, HclSizeAndBuild) {
  run_cases({
    CASE("classes_default NULL", RVK_ERR_NULL_POINTER, RUN(rvk_hcl_classes_default(nullptr))),
        CASE("size NULL", RVK_ERR_NULL_POINTER, RUN(rvk_hcl_table_size(3, 3, 3, nullptr))),
        CASE("size bits 0", RVK_ERR_BAD_PARAM,
             RUN(rvk_hcl_table_size(0, 3, 3, reinterpret_cast<int64_t*>(e.out())))),
        CASE("size bits 9", RVK_ERR_BAD_PARAM,
             RUN(rvk_hcl_table_size(3, 9, 3, reinterpret_cast<int64_t*>(e.out())))),
        CASE("size bits -1", RVK_ERR_BAD_PARAM,
             RUN(rvk_hcl_table_size(3, 3, -1, reinterpret_cast<int64_t*>(e.out())))),
        CASE("size bits INT32_MIN", RVK_ERR_BAD_PARAM,
             RUN(rvk_hcl_table_size(INT32_MIN, 8, 8, reinterpret_cast<int64_t*>(e.out())))),
        CASE("build NULL table", RVK_ERR_NULL_POINTER,
             RUN(rvk_hcl_table_build(nullptr, 3, 3, 3, 1, nullptr, 512))),
        CASE("build NULL table before bad bits", RVK_ERR_NULL_POINTER,
             RUN(rvk_hcl_table_build(nullptr, 0, 3, 3, 1, nullptr, 512))),
        CASE("build bits 0", RVK_ERR_BAD_PARAM,
             RUN(rvk_hcl_table_build(nullptr, 0, 3, 3, 1, e.out(), 512))),
        CASE("build bits 9", RVK_ERR_BAD_PARAM,
             RUN(rvk_hcl_table_build(nullptr, 9, 1, 1, 1, e.out(), 1 << 11))),
        CASE("build table one short", RVK_ERR_BUFFER_TOO_SMALL,
             RUN(rvk_hcl_table_build(nullptr, 3, 3, 3, 1, e.out(), 511))),
        CASE("build table_bytes negative", RVK_ERR_BUFFER_TOO_SMALL,
             RUN(rvk_hcl_table_build(nullptr, 3, 3, 3, 1, e.out(), -1))),
        CASE("build struct_size 0", RVK_ERR_BAD_STRUCT_SIZE, e.classes.struct_size = 0;
             RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
        CASE("build struct_size odd", RVK_ERR_BAD_STRUCT_SIZE, e.classes.struct_size = 37;
             RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
        CASE("build struct_size larger", RVK_ERR_BAD_STRUCT_SIZE,
             e.classes.struct_size = sizeof e.classes + 4;
             RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
        CASE("build struct_size short of count", RVK_ERR_BAD_STRUCT_SIZE,
             e.classes.struct_size = 8 + 4 * sizeof(rvk_hcl_class);
             RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
        CASE("build count -1", RVK_ERR_BAD_PARAM, e.classes.count = -1;
             RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
        CASE("build count 16", RVK_ERR_BAD_PARAM, e.classes.count = 16;
             RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
        CASE("build id 0", RVK_ERR_BAD_PARAM, e.classes.classes[2].id = 0;
             RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
        CASE("build id 16", RVK_ERR_BAD_PARAM, e.classes.classes[4].id = 16;
             RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
        CASE("build h_max 256", RVK_ERR_BAD_PARAM, e.classes.classes[0].h_max = 256;
             RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
        CASE("build h_min -1", RVK_ERR_BAD_PARAM, e.classes.classes[0].h_min = -1;
             RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
        CASE("build c_min > c_max", RVK_ERR_BAD_PARAM, e.classes.classes[1].c_min = 31;
             RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
        CASE("build l_min > l_max", RVK_ERR_BAD_PARAM, e.classes.classes[1].l_min = 61;
             RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
        CASE("build l_max 256", RVK_ERR_BAD_PARAM, e.classes.classes[3].l_max = 256;
             RUN(rvk_hcl_table_build(&e.classes, 3, 3, 3, 1, e.out(), 512))),
        CASE("build threads -1", RVK_ERR_BAD_PARAM,
             RUN(rvk_hcl_table_build(nullptr, 3, 3, 3, -1, e.out(), 512))),
        CASE("build threads 65", RVK_ERR_BAD_PARAM,
             RUN(rvk_hcl_table_build(nullptr, 3, 3, 3, 65, e.out(), 512))),
        CASE("build classes inside the table", RVK_ERR_OVERLAP,
             reinterpret_cast<rvk_hcl_classes*>(e.out(64))->struct_size = sizeof(rvk_hcl_classes);
             rvk_hcl_classes_default(reinterpret_cast<rvk_hcl_classes*>(e.out(64)));
             RUN(rvk_hcl_table_build(reinterpret_cast<rvk_hcl_classes*>(e.out(64)), 6, 3, 3, 1,
                                     e.out(), 1 << 12))),
  });
}

TEST(BadInputMatrix, HclApplyAndPlanes) {
#define APPLY(src, ss, w, h, fmt, tab, tb, by, dst, ds) \
  rvk_hcl_apply(src, ss, w, h, fmt, tab, tb, by, 3, 3, dst, ds)
#define PLANES(src, ss, w, h, fmt, a, as, b, bs) \
  rvk_hcl_planes(src, ss, w, h, fmt, a, as, b, bs, nullptr, 0)
  run_cases({
      CASE("apply NULL src", RVK_ERR_NULL_POINTER,
           RUN(APPLY(nullptr, 2 * W, W, H, 1, e.hcl_table.data(), 512, 3, e.out(), W))),
      CASE("apply NULL table", RVK_ERR_NULL_POINTER,
           RUN(APPLY(e.yuyv.data(), 2 * W, W, H, 1, nullptr, 512, 3, e.out(), W))),
      CASE("apply NULL dst", RVK_ERR_NULL_POINTER,
           RUN(APPLY(e.yuyv.data(), 2 * W, W, H, 1, e.hcl_table.data(), 512, 3, nullptr, W))),
      CASE("apply zero width", RVK_ERR_BAD_SIZE,
           RUN(APPLY(e.yuyv.data(), 2 * W, 0, H, 1, e.hcl_table.data(), 512, 3, e.out(), W))),
      CASE("apply negative height", RVK_ERR_BAD_SIZE,
           RUN(APPLY(e.yuyv.data(), 2 * W, W, -4, 1, e.hcl_table.data(), 512, 3, e.out(), W))),
      CASE("apply odd width", RVK_ERR_ODD_WIDTH,
           RUN(APPLY(e.yuyv.data(), 2 * W, 7, H, 1, e.hcl_table.data(), 512, 3, e.out(), W))),
      CASE("apply short src stride", RVK_ERR_STRIDE_TOO_SMALL,
           RUN(APPLY(e.yuyv.data(), W, W, H, 1, e.hcl_table.data(), 512, 3, e.out(), W))),
      CASE("apply short dst stride", RVK_ERR_STRIDE_TOO_SMALL,
           RUN(APPLY(e.yuyv.data(), 2 * W, W, H, 1, e.hcl_table.data(), 512, 3, e.out(), W - 1))),
      CASE("apply overflow", RVK_ERR_SIZE_OVERFLOW,
           RUN(APPLY(e.yuyv.data(), kHuge, W, H, 1, e.hcl_table.data(), 512, 3, e.out(), W))),
      CASE("apply format 3", RVK_ERR_BAD_FORMAT,
           RUN(APPLY(e.yuyv.data(), 2 * W, W, H, 3, e.hcl_table.data(), 512, 3, e.out(), W))),
      CASE("apply bits 0", RVK_ERR_BAD_PARAM,
           RUN(APPLY(e.yuyv.data(), 2 * W, W, H, 1, e.hcl_table.data(), 512, 0, e.out(), W))),
      CASE("apply bits 9", RVK_ERR_BAD_PARAM,
           RUN(APPLY(e.yuyv.data(), 2 * W, W, H, 1, e.hcl_table.data(), 512, 9, e.out(), W))),
      CASE("apply table short", RVK_ERR_BUFFER_TOO_SMALL,
           RUN(APPLY(e.yuyv.data(), 2 * W, W, H, 1, e.hcl_table.data(), 511, 3, e.out(), W))),
      CASE("apply dst inside src", RVK_ERR_OVERLAP,
           RUN(APPLY(e.yuyv.data(), 2 * W, W, H, 1, e.hcl_table.data(), 512, 3, e.yuyv.data() + 3,
                     W))),
      CASE("apply dst inside table", RVK_ERR_OVERLAP,
           RUN(APPLY(e.yuyv.data(), 2 * W, W, H, 1, e.hcl_table.data(), 512, 3,
                     e.hcl_table.data() + 480, W))),
      CASE("planes NULL src", RVK_ERR_NULL_POINTER,
           RUN(PLANES(nullptr, 2 * W, W, H, 1, e.out(), W, nullptr, 0))),
      CASE("planes no output", RVK_ERR_NO_OUTPUT,
           RUN(PLANES(e.yuyv.data(), 2 * W, W, H, 1, nullptr, W, nullptr, 0))),
      CASE("planes zero height", RVK_ERR_BAD_SIZE,
           RUN(PLANES(e.yuyv.data(), 2 * W, W, 0, 1, e.out(), W, nullptr, 0))),
      CASE("planes negative width", RVK_ERR_BAD_SIZE,
           RUN(PLANES(e.yuyv.data(), 2 * W, -8, H, 1, e.out(), W, nullptr, 0))),
      CASE("planes odd width", RVK_ERR_ODD_WIDTH,
           RUN(PLANES(e.yuyv.data(), 2 * W, 5, H, 1, e.out(), W, nullptr, 0))),
      CASE("planes short stride", RVK_ERR_STRIDE_TOO_SMALL,
           RUN(PLANES(e.yuyv.data(), 2 * W, W, H, 1, e.out(), W, e.out(100), 3))),
      CASE("planes overflow", RVK_ERR_SIZE_OVERFLOW,
           RUN(PLANES(e.yuyv.data(), 2 * W, W, H, 1, e.out(), kHuge, nullptr, 0))),
      CASE("planes format 0", RVK_ERR_BAD_FORMAT,
           RUN(PLANES(e.yuyv.data(), 2 * W, W, H, 0, e.out(), W, nullptr, 0))),
      CASE("planes output inside input", RVK_ERR_OVERLAP,
           RUN(PLANES(e.yuyv.data(), 2 * W, W, H, 1, e.yuyv.data() + 30, W, nullptr, 0))),
      CASE("planes outputs overlap", RVK_ERR_OVERLAP,
           RUN(PLANES(e.yuyv.data(), 2 * W, W, H, 1, e.out(), W, e.out(31), W))),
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
#define LOAD(buf, n)                                                      \
  rvk_hcl_table_load(buf, n, reinterpret_cast<rvk_hcl_classes*>(e.out()), \
                     reinterpret_cast<int32_t*>(e.out(1024)),             \
                     reinterpret_cast<int32_t*>(e.out(1028)),             \
                     reinterpret_cast<int32_t*>(e.out(1032)), e.out(2048), 512)
#define SAVE(cls, by, tab, tb, buf, bb, wr) rvk_hcl_table_save(cls, by, 3, 3, tab, tb, buf, bb, wr)
  static constexpr int64_t blob = 128 + 512;
  run_cases({
    CASE("save NULL table", RVK_ERR_NULL_POINTER,
         RUN(SAVE(nullptr, 3, nullptr, 512, e.out(), blob, &e.written))),
        CASE("save NULL written", RVK_ERR_NULL_POINTER,
             RUN(SAVE(nullptr, 3, e.hcl_table.data(), 512, e.out(), blob, nullptr))),
        CASE("save bits 0", RVK_ERR_BAD_PARAM,
             RUN(SAVE(nullptr, 0, e.hcl_table.data(), 512, e.out(), blob, &e.written))),
        CASE("save table short", RVK_ERR_BUFFER_TOO_SMALL,
             RUN(SAVE(nullptr, 3, e.hcl_table.data(), 511, e.out(), blob, &e.written))),
        CASE("save struct_size 2", RVK_ERR_BAD_STRUCT_SIZE, e.classes.struct_size = 2;
             RUN(SAVE(&e.classes, 3, e.hcl_table.data(), 512, e.out(), blob, &e.written))),
        CASE("save class bound 300", RVK_ERR_BAD_PARAM, e.classes.classes[0].c_max = 300;
             RUN(SAVE(&e.classes, 3, e.hcl_table.data(), 512, e.out(), blob, &e.written))),
        CASE("save cell 16", RVK_ERR_BAD_PARAM, e.hcl_table[77] = 16;
             RUN(SAVE(nullptr, 3, e.hcl_table.data(), 512, e.out(), blob, &e.written))),
        CASE("save buf one short (writes *written)", RVK_ERR_BUFFER_TOO_SMALL,
             const int32_t st = e.run([&] {
               return SAVE(nullptr, 3, e.hcl_table.data(), 512, e.out(), blob - 1, &e.written);
             });
             if (e.written != blob) e.failures.push_back("*written is not the size needed");
             return st),
        CASE("save buf overlaps table", RVK_ERR_OVERLAP,
             std::memcpy(e.out(), e.hcl_table.data(), 512);
             RUN(SAVE(nullptr, 3, e.out(), 512, e.out(100), blob, &e.written))),
        CASE("save buf overlaps classes", RVK_ERR_OVERLAP,
             std::memcpy(e.out(), &e.classes, sizeof e.classes);
             RUN(SAVE(reinterpret_cast<rvk_hcl_classes*>(e.out()), 3, e.hcl_table.data(), 512,
                      e.out(8), blob, &e.written))),
        CASE("save buf overlaps written", RVK_ERR_OVERLAP,
             RUN(SAVE(nullptr, 3, e.hcl_table.data(), 512, e.out(), blob,
                      reinterpret_cast<int64_t*>(e.out(16))))),
        CASE("load NULL buf", RVK_ERR_NULL_POINTER, RUN(LOAD(nullptr, blob))),
        CASE("load 0 bytes", RVK_ERR_CORRUPT_DATA, RUN(LOAD(e.hcl_blob.data(), 0))),
        CASE("load -1 bytes", RVK_ERR_CORRUPT_DATA, RUN(LOAD(e.hcl_blob.data(), -1))),
        CASE("load 3 bytes of the magic", RVK_ERR_CORRUPT_DATA, RUN(LOAD(e.hcl_blob.data(), 3))),
        CASE("load wrong magic", RVK_ERR_INCOMPATIBLE_DATA, const auto b = damaged(e, 2, 'x', true);
             RUN(LOAD(b.data(), blob))),
        CASE("load version 2", RVK_ERR_INCOMPATIBLE_DATA, const auto b = damaged(e, 6, 2, true);
             RUN(LOAD(b.data(), blob))),
        CASE("load truncated", RVK_ERR_CORRUPT_DATA, RUN(LOAD(e.hcl_blob.data(), blob - 1))),
        CASE("load header only", RVK_ERR_CORRUPT_DATA, RUN(LOAD(e.hcl_blob.data(), 100))),
        CASE("load trailing byte", RVK_ERR_CORRUPT_DATA, std::vector<uint8_t> b = e.hcl_blob;
             b.push_back(0); RUN(LOAD(b.data(), blob + 1))),
        CASE("load checksum", RVK_ERR_CORRUPT_DATA, const auto b = damaged(e, 300, 9, false);
             RUN(LOAD(b.data(), blob))),
        CASE("load bits 0", RVK_ERR_CORRUPT_DATA, const auto b = damaged(e, 8, 0, true);
             RUN(LOAD(b.data(), blob))),
        CASE("load bits changed", RVK_ERR_CORRUPT_DATA, const auto b = damaged(e, 8, 4, true);
             RUN(LOAD(b.data(), blob))),
        CASE("load cell count", RVK_ERR_CORRUPT_DATA, const auto b = damaged(e, 121, 9, true);
             RUN(LOAD(b.data(), blob))),
        CASE("load class count 16", RVK_ERR_CORRUPT_DATA, const auto b = damaged(e, 11, 16, true);
             RUN(LOAD(b.data(), blob))),
        CASE("load class id 0", RVK_ERR_CORRUPT_DATA, const auto b = damaged(e, 12, 0, true);
             RUN(LOAD(b.data(), blob))),
        CASE("load c_min > c_max", RVK_ERR_CORRUPT_DATA, const auto b = damaged(e, 15, 200, true);
             RUN(LOAD(b.data(), blob))),
        CASE("load unused class entry", RVK_ERR_CORRUPT_DATA,
             const auto b = damaged(e, 12 + 7 * 9, 1, true);
             RUN(LOAD(b.data(), blob))),
        CASE("load reserved byte", RVK_ERR_CORRUPT_DATA, const auto b = damaged(e, 118, 1, true);
             RUN(LOAD(b.data(), blob))),
        CASE("load cell 16", RVK_ERR_CORRUPT_DATA, const auto b = damaged(e, 124 + 5, 16, true);
             RUN(LOAD(b.data(), blob))),
        CASE("load classes struct_size", RVK_ERR_BAD_STRUCT_SIZE, put(&e.arena, 0, uint32_t{8});
             RUN(LOAD(e.hcl_blob.data(), blob))),
        CASE("load table short", RVK_ERR_BUFFER_TOO_SMALL,
             RUN(rvk_hcl_table_load(e.hcl_blob.data(), blob, nullptr, nullptr, nullptr, nullptr,
                                    e.out(), 511))),
        CASE("load table overlaps buf", RVK_ERR_OVERLAP,
             std::memcpy(e.out(), e.hcl_blob.data(), blob);
             RUN(rvk_hcl_table_load(e.out(), blob, nullptr, nullptr, nullptr, nullptr, e.out(600),
                                    512))),
        CASE("load bits_y overlaps buf", RVK_ERR_OVERLAP,
             std::memcpy(e.out(), e.hcl_blob.data(), blob);
             RUN(rvk_hcl_table_load(e.out(), blob, nullptr, reinterpret_cast<int32_t*>(e.out(636)),
                                    nullptr, nullptr, nullptr, 0))),
        CASE("load bits_y == bits_u", RVK_ERR_OVERLAP,
             RUN(rvk_hcl_table_load(e.hcl_blob.data(), blob, nullptr,
                                    reinterpret_cast<int32_t*>(e.out()),
                                    reinterpret_cast<int32_t*>(e.out()), nullptr, nullptr, 0))),
        CASE("load classes overlap table", RVK_ERR_OVERLAP,
             put(&e.arena, 0, uint32_t{sizeof(rvk_hcl_classes)});
             RUN(rvk_hcl_table_load(e.hcl_blob.data(), blob,
                                    reinterpret_cast<rvk_hcl_classes*>(e.out()), nullptr, nullptr,
                                    nullptr, e.out(64), 512))),
  });
#undef LOAD
#undef SAVE
}

}  // namespace
}  // namespace rvk_test
