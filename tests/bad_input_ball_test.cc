// The bad-input matrix (tests/support/bad_input.h) of the ball table (create ... generate, save
// and load, files) and ball check.
#include "tests/support/bad_input.h"

#include <cstdio>

namespace rvk_test {
namespace {

using namespace bad_input;  // the matrix vocabulary: Env, Case, run_cases, W, H, kHuge, ...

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
#define GEN(texp, gridp, threads) \
  rvk_ball_table_generate(e.table, texp, gridp, threads, nullptr, nullptr)
  static constexpr int64_t N = RVK_BALL_TABLE_BYTES;
  run_cases({
    CASE("sample_points NULL", RVK_ERR_NULL_POINTER, RUN(rvk_ball_sample_points(nullptr))),
        CASE("create NULL", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_create(nullptr))),
        CASE("destroy NULL (no-op)", RVK_OK, RUN((rvk_ball_table_destroy(nullptr), RVK_OK))),
        CASE("clear NULL", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_clear(nullptr))),
        CASE("insert NULL", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_insert(nullptr, 5))),
        CASE("insert 2^20", RVK_ERR_BAD_PARAM, RUN(rvk_ball_table_insert(e.table, 1u << 20))),
        CASE("insert UINT32_MAX", RVK_ERR_BAD_PARAM,
             RUN(rvk_ball_table_insert(e.table, UINT32_MAX))),
        CASE("count NULL table", RVK_ERR_NULL_POINTER,
             RUN(rvk_ball_table_count(nullptr, reinterpret_cast<uint32_t*>(e.out())))),
        CASE("count NULL count", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_count(e.table, nullptr))),
        CASE("contains NULL table", RVK_ERR_NULL_POINTER,
             RUN(rvk_ball_table_contains(nullptr, 1, reinterpret_cast<int32_t*>(e.out())))),
        CASE("contains NULL found", RVK_ERR_NULL_POINTER,
             RUN(rvk_ball_table_contains(e.table, 1, nullptr))),
        CASE("contains 2^20", RVK_ERR_BAD_PARAM,
             RUN(rvk_ball_table_contains(e.table, 1u << 20, reinterpret_cast<int32_t*>(e.out())))),
        CASE("batch NULL table", RVK_ERR_NULL_POINTER, const uint32_t p[2] = {1, 2};
             RUN(rvk_ball_table_contains_batch(nullptr, p, 2, e.out()))),
        CASE("batch NULL patterns", RVK_ERR_NULL_POINTER,
             RUN(rvk_ball_table_contains_batch(e.table, nullptr, 2, e.out()))),
        CASE("batch NULL found", RVK_ERR_NULL_POINTER, const uint32_t p[2] = {1, 2};
             RUN(rvk_ball_table_contains_batch(e.table, p, 2, nullptr))),
        CASE("batch count 0, NULLs (OK)", RVK_OK,
             RUN(rvk_ball_table_contains_batch(e.table, nullptr, 0, nullptr))),
        CASE("batch count -1", RVK_ERR_BAD_SIZE, const uint32_t p[2] = {1, 2};
             RUN(rvk_ball_table_contains_batch(e.table, p, -1, e.out()))),
        CASE("batch a pattern >= 2^20", RVK_ERR_BAD_PARAM, const uint32_t p[3] = {1, 1u << 20, 2};
             RUN(rvk_ball_table_contains_batch(e.table, p, 3, e.out()))),
        CASE("batch found overlaps patterns", RVK_ERR_OVERLAP, put(&e.arena, 0, uint32_t{1});
             put(&e.arena, 4, uint32_t{77}); RUN(rvk_ball_table_contains_batch(
                 e.table, reinterpret_cast<const uint32_t*>(e.out()), 2, e.out(7)))),
        CASE("bits NULL table", RVK_ERR_NULL_POINTER,
             RUN(rvk_ball_table_bits(nullptr, e.out(), 131072))),
        CASE("bits NULL bits", RVK_ERR_NULL_POINTER,
             RUN(rvk_ball_table_bits(e.table, nullptr, 131072))),
        CASE("bits one short", RVK_ERR_BUFFER_TOO_SMALL,
             RUN(rvk_ball_table_bits(e.table, e.out(), 131071))),
        CASE("bits negative", RVK_ERR_BUFFER_TOO_SMALL,
             RUN(rvk_ball_table_bits(e.table, e.out(), -1))),
        CASE(
            "info NULL table", RVK_ERR_NULL_POINTER,
            RUN(rvk_ball_table_info_get(nullptr, reinterpret_cast<rvk_ball_table_info*>(e.out())))),
        CASE("info NULL info", RVK_ERR_NULL_POINTER,
             RUN(rvk_ball_table_info_get(e.table, nullptr))),
        CASE("preset NULL", RVK_ERR_NULL_POINTER, RUN(rvk_ball_grid_preset(1, nullptr))),
        CASE("preset 0", RVK_ERR_BAD_PARAM,
             RUN(rvk_ball_grid_preset(0, reinterpret_cast<rvk_ball_grid*>(e.out())))),
        CASE("preset 3", RVK_ERR_BAD_PARAM,
             RUN(rvk_ball_grid_preset(3, reinterpret_cast<rvk_ball_grid*>(e.out())))),
        CASE("generate NULL table", RVK_ERR_NULL_POINTER, const auto g = grid(e);
             RUN(rvk_ball_table_generate(nullptr, nullptr, &g, 1, nullptr, nullptr))),
        CASE("generate grid struct_size 0", RVK_ERR_BAD_STRUCT_SIZE, auto g = grid(e);
             g.struct_size = 0; RUN(GEN(nullptr, &g, 1))),
        CASE("generate grid struct_size larger", RVK_ERR_BAD_STRUCT_SIZE, auto g = grid(e);
             g.struct_size += 8; RUN(GEN(nullptr, &g, 1))),
        CASE("generate grid struct_size 10", RVK_ERR_BAD_STRUCT_SIZE, auto g = grid(e);
             g.struct_size = 10; RUN(GEN(nullptr, &g, 1))),
        CASE("generate texture struct_size 3", RVK_ERR_BAD_STRUCT_SIZE, auto t = tex(e);
             t.struct_size = 3; const auto g = grid(e); RUN(GEN(&t, &g, 1))),
        CASE("generate texture larger", RVK_ERR_BAD_STRUCT_SIZE, auto t = tex(e);
             t.struct_size += 8; const auto g = grid(e); RUN(GEN(&t, &g, 1))),
        CASE("generate texture width 0", RVK_ERR_BAD_SIZE, auto t = tex(e); t.width = 0;
             const auto g = grid(e); RUN(GEN(&t, &g, 1))),
        CASE("generate texture height -1", RVK_ERR_BAD_SIZE, auto t = tex(e); t.height = -1;
             const auto g = grid(e); RUN(GEN(&t, &g, 1))),
        CASE("generate texture data NULL", RVK_ERR_NULL_POINTER, auto t = tex(e); t.data = nullptr;
             const auto g = grid(e); RUN(GEN(&t, &g, 1))),
        CASE("generate texture short stride", RVK_ERR_STRIDE_TOO_SMALL, auto t = tex(e);
             t.stride = W - 1; const auto g = grid(e); RUN(GEN(&t, &g, 1))),
        CASE("generate texture overflow", RVK_ERR_SIZE_OVERFLOW, auto t = tex(e); t.stride = kHuge;
             const auto g = grid(e); RUN(GEN(&t, &g, 1))),
        CASE("generate texture reserved", RVK_ERR_BAD_PARAM, auto t = tex(e); t.reserved = 1;
             const auto g = grid(e); RUN(GEN(&t, &g, 1))),
        CASE("generate threads -1", RVK_ERR_BAD_PARAM, const auto g = grid(e);
             RUN(GEN(nullptr, &g, -1))),
        CASE("generate threads 257", RVK_ERR_BAD_PARAM, const auto g = grid(e);
             RUN(GEN(nullptr, &g, 257))),
        CASE("generate a_min NaN", RVK_ERR_BAD_PARAM, auto g = grid(e); g.a_min_deg = kNaN;
             RUN(GEN(nullptr, &g, 1))),
        CASE("generate b_max inf", RVK_ERR_BAD_PARAM, auto g = grid(e); g.b_max_deg = kInf;
             RUN(GEN(nullptr, &g, 1))),
        CASE("generate c_step -inf", RVK_ERR_BAD_PARAM, auto g = grid(e); g.c_step_deg = -kInf;
             RUN(GEN(nullptr, &g, 1))),
        CASE("generate step 0", RVK_ERR_BAD_PARAM, auto g = grid(e); g.b_step_deg = 0;
             RUN(GEN(nullptr, &g, 1))),
        CASE("generate step NaN", RVK_ERR_BAD_PARAM, auto g = grid(e); g.a_step_deg = kNaN;
             RUN(GEN(nullptr, &g, 1))),
        CASE("generate min > max", RVK_ERR_BAD_PARAM, auto g = grid(e); g.c_min_deg = 5;
             RUN(GEN(nullptr, &g, 1))),
        CASE("generate |angle| > 3600", RVK_ERR_BAD_PARAM, auto g = grid(e); g.a_max_deg = 3601;
             RUN(GEN(nullptr, &g, 1))),
        CASE("generate n > 100000 per axis", RVK_ERR_BAD_PARAM, auto g = grid(e);
             g.a_min_deg = -3600; g.a_max_deg = 3600; g.a_step_deg = 0.07;
             RUN(GEN(nullptr, &g, 1))),
        CASE("generate total > 2^40", RVK_ERR_BAD_PARAM, auto g = grid(e);
             g.a_min_deg = g.b_min_deg = g.c_min_deg = -3600;
             g.a_max_deg = g.b_max_deg = g.c_max_deg = 3600;
             g.a_step_deg = g.b_step_deg = g.c_step_deg = 0.1; RUN(GEN(nullptr, &g, 1))),
        CASE("generate blur_count -1", RVK_ERR_BAD_PARAM, auto g = grid(e); g.blur_count = -1;
             RUN(GEN(nullptr, &g, 1))),
        CASE("generate blur_count 33", RVK_ERR_BAD_PARAM, auto g = grid(e); g.blur_count = 33;
             RUN(GEN(nullptr, &g, 1))),
        CASE("generate blur NaN", RVK_ERR_BAD_PARAM, auto g = grid(e); g.blur_count = 2;
             g.blur_db_deg[1] = kNaN; RUN(GEN(nullptr, &g, 1))),
        CASE("generate blur > 3600", RVK_ERR_BAD_PARAM, auto g = grid(e); g.blur_count = 1;
             g.blur_da_deg[0] = -4000; RUN(GEN(nullptr, &g, 1))),
        CASE("generate cancelled", RVK_ERR_CANCELLED, const auto g = grid(e);
             RUN(rvk_ball_table_generate(e.table, nullptr, &g, 1, cancel_at_once, nullptr))),
        CASE("save NULL table", RVK_ERR_NULL_POINTER,
             RUN(rvk_ball_table_save(nullptr, e.out(), N, &e.written))),
        CASE("save NULL written", RVK_ERR_NULL_POINTER,
             RUN(rvk_ball_table_save(e.table, e.out(), N, nullptr))),
        CASE("save buf one short (writes *written)", RVK_ERR_BUFFER_TOO_SMALL,
             const int32_t st =
                 e.run([&] { return rvk_ball_table_save(e.table, e.out(), N - 1, &e.written); });
             if (e.written != N) e.failures.push_back("*written is not the size needed");
             return st),
        CASE("save buf overlaps written", RVK_ERR_OVERLAP,
             RUN(rvk_ball_table_save(e.table, e.out(), N,
                                     reinterpret_cast<int64_t*>(e.out(N - 8))))),
        CASE("save buf is the table", RVK_ERR_OVERLAP,
             RUN(rvk_ball_table_save(e.table, reinterpret_cast<uint8_t*>(e.table), N, &e.written))),
        CASE("load NULL table", RVK_ERR_NULL_POINTER,
             RUN(rvk_ball_table_load(nullptr, e.ball_blob.data(), N))),
        CASE("load NULL buf", RVK_ERR_NULL_POINTER, RUN(rvk_ball_table_load(e.table, nullptr, N))),
        CASE("load -1 bytes", RVK_ERR_BAD_SIZE,
             RUN(rvk_ball_table_load(e.table, e.ball_blob.data(), -1))),
        CASE("load 0 bytes", RVK_ERR_CORRUPT_DATA,
             RUN(rvk_ball_table_load(e.table, e.ball_blob.data(), 0))),
        CASE("load 7 bytes", RVK_ERR_CORRUPT_DATA,
             RUN(rvk_ball_table_load(e.table, e.ball_blob.data(), 7))),
        CASE("load 8 bytes of another magic", RVK_ERR_INCOMPATIBLE_DATA,
             const auto b = ball_damaged(e, 0, uint8_t{'X'});
             RUN(rvk_ball_table_load(e.table, b.data(), 8))),
        CASE("load 23 bytes, right magic", RVK_ERR_CORRUPT_DATA,
             RUN(rvk_ball_table_load(e.table, e.ball_blob.data(), 23))),
        CASE("load wrong magic", RVK_ERR_INCOMPATIBLE_DATA,
             const auto b = ball_damaged(e, 3, uint8_t{'x'});
             RUN(rvk_ball_table_load(e.table, b.data(), N))),
        CASE("load version 2", RVK_ERR_INCOMPATIBLE_DATA,
             const auto b = ball_damaged(e, 8, uint32_t{2});
             RUN(rvk_ball_table_load(e.table, b.data(), N))),
        CASE("load truncated", RVK_ERR_CORRUPT_DATA,
             RUN(rvk_ball_table_load(e.table, e.ball_blob.data(), N - 1))),
        CASE("load trailing byte", RVK_ERR_CORRUPT_DATA, auto b = e.ball_blob; b.push_back(0);
             RUN(rvk_ball_table_load(e.table, b.data(), N + 1))),
        CASE("load checksum", RVK_ERR_CORRUPT_DATA,
             const auto b = ball_damaged(e, 1000, uint8_t{0xFF}, false);
             RUN(rvk_ball_table_load(e.table, b.data(), N))),
        CASE("load header bytes", RVK_ERR_CORRUPT_DATA,
             const auto b = ball_damaged(e, 12, uint32_t{640});
             RUN(rvk_ball_table_load(e.table, b.data(), N))),
        CASE("load sample count", RVK_ERR_INCOMPATIBLE_DATA,
             const auto b = ball_damaged(e, 16, uint32_t{21});
             RUN(rvk_ball_table_load(e.table, b.data(), N))),
        CASE("load bit order", RVK_ERR_INCOMPATIBLE_DATA,
             const auto b = ball_damaged(e, 20, uint32_t{2});
             RUN(rvk_ball_table_load(e.table, b.data(), N))),
        CASE("load sample hash", RVK_ERR_INCOMPATIBLE_DATA,
             const auto b = ball_damaged(e, 24, static_cast<uint8_t>(e.ball_blob[24] ^ 1));
             RUN(rvk_ball_table_load(e.table, b.data(), N))),
        CASE("load pattern count", RVK_ERR_CORRUPT_DATA,
             const auto b = ball_damaged(e, 32, uint32_t{4});
             RUN(rvk_ball_table_load(e.table, b.data(), N))),
        CASE("load pattern count vs set", RVK_ERR_CORRUPT_DATA,
             const auto b = ball_damaged(e, 700, uint8_t{0xFF});
             RUN(rvk_ball_table_load(e.table, b.data(), N))),
        CASE("load surface 4", RVK_ERR_CORRUPT_DATA, const auto b = ball_damaged(e, 36, int32_t{4});
             RUN(rvk_ball_table_load(e.table, b.data(), N))),
        CASE("load surface -1", RVK_ERR_CORRUPT_DATA,
             const auto b = ball_damaged(e, 36, int32_t{-1});
             RUN(rvk_ball_table_load(e.table, b.data(), N))),
        CASE("load texture size without texture", RVK_ERR_CORRUPT_DATA,
             auto b = ball_damaged(e, 36, int32_t{RVK_BALL_SURFACE_PROCEDURAL}, false);
             put(&b, 40, int32_t{5}); refix(&b); RUN(rvk_ball_table_load(e.table, b.data(), N))),
        CASE("load texture surface, width 0", RVK_ERR_CORRUPT_DATA,
             const auto b = ball_damaged(e, 36, int32_t{RVK_BALL_SURFACE_TEXTURE});
             RUN(rvk_ball_table_load(e.table, b.data(), N))),
        CASE("load blur count 33", RVK_ERR_CORRUPT_DATA,
             const auto b = ball_damaged(e, 56, int32_t{33});
             RUN(rvk_ball_table_load(e.table, b.data(), N))),
        CASE("load reserved", RVK_ERR_CORRUPT_DATA, const auto b = ball_damaged(e, 60, uint32_t{1});
             RUN(rvk_ball_table_load(e.table, b.data(), N))),
        CASE("load grid NaN", RVK_ERR_CORRUPT_DATA,
             const auto b = ball_damaged(e, 64 + 8 * 4, kNaN);
             RUN(rvk_ball_table_load(e.table, b.data(), N))),
        CASE("load blur inf", RVK_ERR_CORRUPT_DATA,
             const auto b = ball_damaged(e, 392 + 8 * 31, kInf);
             RUN(rvk_ball_table_load(e.table, b.data(), N))),
        CASE("load buf inside the table", RVK_ERR_OVERLAP,
             RUN(rvk_ball_table_load(e.table, reinterpret_cast<const uint8_t*>(e.table), 64))),
        CASE("save_file NULL table", RVK_ERR_NULL_POINTER,
             RUN(rvk_ball_table_save_file(nullptr, "x.rvkball"))),
        CASE("save_file NULL path", RVK_ERR_NULL_POINTER,
             RUN(rvk_ball_table_save_file(e.table, nullptr))),
        CASE("save_file unwritable", RVK_ERR_IO,
             RUN(rvk_ball_table_save_file(e.table, "/nonexistent-rvk-dir/t.rvkball"))),
        CASE("load_file NULL table", RVK_ERR_NULL_POINTER,
             RUN(rvk_ball_table_load_file(nullptr, "x.rvkball"))),
        CASE("load_file NULL path", RVK_ERR_NULL_POINTER,
             RUN(rvk_ball_table_load_file(e.table, nullptr))),
        CASE("load_file missing", RVK_ERR_IO,
             RUN(rvk_ball_table_load_file(e.table, "/nonexistent-rvk-dir/t.rvkball"))),
        CASE("load_file a directory", RVK_ERR_IO, RUN(rvk_ball_table_load_file(e.table, "/"))),
        CASE("load_file corrupt", RVK_ERR_CORRUPT_DATA,
             const std::string path = ::testing::TempDir() + "rvk_matrix_corrupt.rvkball";
             std::FILE* f = std::fopen(path.c_str(), "wb");
             std::fwrite(e.ball_blob.data(), 1, N - 1, f); std::fclose(f);
             const int32_t st =
                 e.run([&] { return rvk_ball_table_load_file(e.table, path.c_str()); });
             std::remove(path.c_str()); return st),
        CASE("load_file longer", RVK_ERR_CORRUPT_DATA,
             const std::string path = ::testing::TempDir() + "rvk_matrix_long.rvkball";
             std::FILE* f = std::fopen(path.c_str(), "wb");
             std::fwrite(e.ball_blob.data(), 1, N, f); std::fputc(0, f); std::fclose(f);
             const int32_t st =
                 e.run([&] { return rvk_ball_table_load_file(e.table, path.c_str()); });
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
        CASE("NULL gray", RVK_ERR_NULL_POINTER, auto* rp = res(e);
             RUN(CHECK(nullptr, W, W, H, e.table, &e.cand, nullptr, rp))),
        CASE("NULL table", RVK_ERR_NULL_POINTER, auto* rp = res(e);
             RUN(CHECK(e.gray.data(), W, W, H, nullptr, &e.cand, nullptr, rp))),
        CASE("NULL candidate", RVK_ERR_NULL_POINTER, auto* rp = res(e);
             RUN(CHECK(e.gray.data(), W, W, H, e.table, nullptr, nullptr, rp))),
        CASE("NULL result", RVK_ERR_NULL_POINTER,
             RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, nullptr, nullptr))),
        CASE("zero width", RVK_ERR_BAD_SIZE, auto* rp = res(e);
             RUN(CHECK(e.gray.data(), W, 0, H, e.table, &e.cand, nullptr, rp))),
        CASE("negative height", RVK_ERR_BAD_SIZE, auto* rp = res(e);
             RUN(CHECK(e.gray.data(), W, W, -3, e.table, &e.cand, nullptr, rp))),
        CASE("short stride", RVK_ERR_STRIDE_TOO_SMALL, auto* rp = res(e);
             RUN(CHECK(e.gray.data(), W - 1, W, H, e.table, &e.cand, nullptr, rp))),
        CASE("negative stride", RVK_ERR_STRIDE_TOO_SMALL, auto* rp = res(e);
             RUN(CHECK(e.gray.data(), -W, W, H, e.table, &e.cand, nullptr, rp))),
        CASE("overflow", RVK_ERR_SIZE_OVERFLOW, auto* rp = res(e);
             RUN(CHECK(e.gray.data(), kHuge, W, H, e.table, &e.cand, nullptr, rp))),
        CASE("params struct_size 0", RVK_ERR_BAD_STRUCT_SIZE, e.bparams.struct_size = 0;
             auto* rp = res(e);
             RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, &e.bparams, rp))),
        CASE("params struct_size 7", RVK_ERR_BAD_STRUCT_SIZE, e.bparams.struct_size = 7;
             auto* rp = res(e);
             RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, &e.bparams, rp))),
        CASE("params struct_size larger", RVK_ERR_BAD_STRUCT_SIZE, e.bparams.struct_size = 32;
             auto* rp = res(e);
             RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, &e.bparams, rp))),
        CASE("result struct_size 0", RVK_ERR_BAD_STRUCT_SIZE, auto* rp = res(e, 0);
             RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, nullptr, rp))),
        CASE("result struct_size 10", RVK_ERR_BAD_STRUCT_SIZE, auto* rp = res(e, 10);
             RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, nullptr, rp))),
        CASE("result struct_size larger", RVK_ERR_BAD_STRUCT_SIZE,
             auto* rp = res(e, sizeof(rvk_ball_check_result) + 4);
             RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, nullptr, rp))),
        CASE("bonus -1", RVK_ERR_BAD_PARAM, e.bparams.brightness_bonus = -1; auto* rp = res(e);
             RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, &e.bparams, rp))),
        CASE("bonus 1000.5", RVK_ERR_BAD_PARAM, e.bparams.brightness_bonus = 1000.5;
             auto* rp = res(e);
             RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, &e.bparams, rp))),
        CASE("bonus NaN", RVK_ERR_BAD_PARAM, e.bparams.brightness_bonus = kNaN; auto* rp = res(e);
             RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, &e.bparams, rp))),
        CASE("bonus inf", RVK_ERR_BAD_PARAM, e.bparams.brightness_bonus = kInf; auto* rp = res(e);
             RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, &e.bparams, rp))),
        CASE("min_contrast NaN", RVK_ERR_BAD_PARAM, e.bparams.min_contrast = kNaN;
             auto* rp = res(e);
             RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, &e.bparams, rp))),
        CASE("min_contrast -inf", RVK_ERR_BAD_PARAM, e.bparams.min_contrast = -kInf;
             auto* rp = res(e);
             RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, &e.bparams, rp))),
        CASE("candidate cx NaN", RVK_ERR_BAD_PARAM, e.cand.cx = kNaN; auto* rp = res(e);
             RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, nullptr, rp))),
        CASE("candidate cy inf", RVK_ERR_BAD_PARAM, e.cand.cy = kInf; auto* rp = res(e);
             RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, nullptr, rp))),
        CASE("candidate radius 0", RVK_ERR_BAD_PARAM, e.cand.radius = 0; auto* rp = res(e);
             RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, nullptr, rp))),
        CASE("candidate radius -1", RVK_ERR_BAD_PARAM, e.cand.radius = -1; auto* rp = res(e);
             RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, nullptr, rp))),
        CASE("candidate radius NaN", RVK_ERR_BAD_PARAM, e.cand.radius = kNaN; auto* rp = res(e);
             RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand, nullptr, rp))),
        CASE("result inside plane", RVK_ERR_OVERLAP,
             std::memcpy(e.out(), e.gray.data(), e.gray.size());
             put(&e.arena, 16, uint32_t{sizeof(rvk_ball_check_result)});
             RUN(CHECK(e.out(), W, W, H, e.table, &e.cand, nullptr, e.result(16)))),
        CASE("result overlaps candidate", RVK_ERR_OVERLAP,
             std::memcpy(e.out(200), &e.cand, sizeof e.cand);
             res(e); RUN(CHECK(e.gray.data(), W, W, H, e.table,
                               reinterpret_cast<const rvk_ball_candidate*>(e.out(200)), nullptr,
                               e.result()))),
        CASE("result overlaps params", RVK_ERR_OVERLAP,
             std::memcpy(e.out(104), &e.bparams, sizeof e.bparams);
             res(e);
             RUN(CHECK(e.gray.data(), W, W, H, e.table, &e.cand,
                       reinterpret_cast<const rvk_ball_check_params*>(e.out(104)), e.result()))),
        CASE("batch count -1", RVK_ERR_BAD_SIZE, auto* rp = res(e);
             RUN(rvk_ball_check_batch(e.gray.data(), W, W, H, e.table, &e.cand, -1, nullptr, rp))),
        CASE("batch count 0, NULLs (OK)", RVK_OK,
             RUN(rvk_ball_check_batch(e.gray.data(), W, W, H, e.table, nullptr, 0, nullptr,
                                      nullptr))),
        CASE("batch NULL candidates", RVK_ERR_NULL_POINTER, auto* rp = res(e);
             RUN(rvk_ball_check_batch(e.gray.data(), W, W, H, e.table, nullptr, 2, nullptr, rp))),
        CASE("batch NULL results", RVK_ERR_NULL_POINTER,
             RUN(rvk_ball_check_batch(e.gray.data(), W, W, H, e.table, &e.cand, 1, nullptr,
                                      nullptr))),
        CASE("batch NULL gray", RVK_ERR_NULL_POINTER, auto* rp = res(e);
             RUN(rvk_ball_check_batch(nullptr, W, W, H, e.table, &e.cand, 1, nullptr, rp))),
        CASE("batch zero width", RVK_ERR_BAD_SIZE, auto* rp = res(e);
             RUN(rvk_ball_check_batch(e.gray.data(), W, W, 0, e.table, &e.cand, 1, nullptr, rp))),
        CASE("batch result struct_size 2", RVK_ERR_BAD_STRUCT_SIZE, auto* rp = res(e, 2);
             RUN(rvk_ball_check_batch(e.gray.data(), W, W, H, e.table, &e.cand, 1, nullptr, rp))),
        CASE("batch third candidate bad", RVK_ERR_BAD_PARAM,
             rvk_ball_candidate c[3] = {e.cand, e.cand, e.cand};
             c[2].radius = kNaN; auto* rp = res(e);
             RUN(rvk_ball_check_batch(e.gray.data(), W, W, H, e.table, c, 3, nullptr, rp))),
        CASE("batch results overlap candidates", RVK_ERR_OVERLAP,
             for (int k = 0; k < 3; ++k) std::memcpy(e.out(400 + 24 * k), &e.cand, sizeof e.cand);
             res(e); RUN(rvk_ball_check_batch(
                 e.gray.data(), W, W, H, e.table,
                 reinterpret_cast<const rvk_ball_candidate*>(e.out(400)), 3, nullptr, e.result()))),
        CASE("camera NULL camera", RVK_ERR_NULL_POINTER, auto* rp = res(e);
             RUN(CAM(nullptr, &e.cand3, nullptr, rp))),
        CASE("camera NULL candidate", RVK_ERR_NULL_POINTER, auto* rp = res(e);
             RUN(CAM(&e.cam, nullptr, nullptr, rp))),
        CASE("camera NULL result", RVK_ERR_NULL_POINTER,
             RUN(CAM(&e.cam, &e.cand3, nullptr, nullptr))),
        CASE("camera NULL table", RVK_ERR_NULL_POINTER, auto* rp = res(e);
             RUN(rvk_ball_check_camera(e.gray.data(), W, W, H, nullptr, &e.cam, &e.cand3, nullptr,
                                       rp))),
        CASE("camera short stride", RVK_ERR_STRIDE_TOO_SMALL, auto* rp = res(e);
             RUN(rvk_ball_check_camera(e.gray.data(), 1, W, H, e.table, &e.cam, &e.cand3, nullptr,
                                       rp))),
        CASE("camera struct_size smaller", RVK_ERR_BAD_STRUCT_SIZE,
             e.cam.struct_size = sizeof e.cam - 8;
             auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
        CASE("camera struct_size larger", RVK_ERR_BAD_STRUCT_SIZE,
             e.cam.struct_size = sizeof e.cam + 8;
             auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
        // struct sizes come before parameter values (rvk.h): a bad camera size wins over a bad bonus
        CASE("camera struct_size before params", RVK_ERR_BAD_STRUCT_SIZE, e.cam.struct_size = 8;
             e.bparams.brightness_bonus = -1; auto* rp = res(e);
             RUN(CAM(&e.cam, &e.cand3, &e.bparams, rp))),
        CASE("camera reserved", RVK_ERR_BAD_PARAM, e.cam.reserved = 1; auto* rp = res(e);
             RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
        CASE("camera fx 0", RVK_ERR_BAD_PARAM, e.cam.fx = 0; auto* rp = res(e);
             RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
        CASE("camera fy NaN", RVK_ERR_BAD_PARAM, e.cam.fy = kNaN; auto* rp = res(e);
             RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
        CASE("camera fx inf", RVK_ERR_BAD_PARAM, e.cam.fx = kInf; auto* rp = res(e);
             RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
        CASE("camera cx NaN", RVK_ERR_BAD_PARAM, e.cam.cx = kNaN; auto* rp = res(e);
             RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
        CASE("camera cy -inf", RVK_ERR_BAD_PARAM, e.cam.cy = -kInf; auto* rp = res(e);
             RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
        CASE("camera U NaN", RVK_ERR_BAD_PARAM, e.cam.cam_to_upright[4] = kNaN; auto* rp = res(e);
             RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
        CASE("camera U not a rotation", RVK_ERR_BAD_PARAM, e.cam.cam_to_upright[2] = 1.001;
             auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
        CASE("camera U a reflection", RVK_ERR_BAD_PARAM, e.cam.cam_to_upright[2] = -1;
             auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
        CASE("camera candidate z 0", RVK_ERR_BAD_PARAM, e.cand3.z = 0; auto* rp = res(e);
             RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
        CASE("camera candidate z -1", RVK_ERR_BAD_PARAM, e.cand3.z = -1; auto* rp = res(e);
             RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
        CASE("camera candidate x NaN", RVK_ERR_BAD_PARAM, e.cand3.x = kNaN; auto* rp = res(e);
             RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
        CASE("camera candidate radius 0", RVK_ERR_BAD_PARAM, e.cand3.radius = 0; auto* rp = res(e);
             RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
        CASE("camera candidate y inf", RVK_ERR_BAD_PARAM, e.cand3.y = kInf; auto* rp = res(e);
             RUN(CAM(&e.cam, &e.cand3, nullptr, rp))),
        CASE("camera bonus NaN", RVK_ERR_BAD_PARAM, e.bparams.brightness_bonus = kNaN;
             auto* rp = res(e); RUN(CAM(&e.cam, &e.cand3, &e.bparams, rp))),
        CASE("camera result overlaps camera", RVK_ERR_OVERLAP,
             std::memcpy(e.out(160), &e.cam, sizeof e.cam);
             res(e); RUN(CAM(reinterpret_cast<const rvk_camera*>(e.out(160)), &e.cand3, nullptr,
                             e.result()))),
        CASE("camera_batch NULL camera", RVK_ERR_NULL_POINTER, auto* rp = res(e);
             RUN(rvk_ball_check_camera_batch(e.gray.data(), W, W, H, e.table, nullptr, &e.cand3, 1,
                                             nullptr, rp))),
        CASE("camera_batch count -1", RVK_ERR_BAD_SIZE, auto* rp = res(e);
             RUN(rvk_ball_check_camera_batch(e.gray.data(), W, W, H, e.table, &e.cam, &e.cand3, -1,
                                             nullptr, rp))),
        CASE("camera_batch count 0 (OK)", RVK_OK,
             RUN(rvk_ball_check_camera_batch(e.gray.data(), W, W, H, e.table, &e.cam, nullptr, 0,
                                             nullptr, nullptr))),
        CASE("camera_batch NULL results", RVK_ERR_NULL_POINTER,
             RUN(rvk_ball_check_camera_batch(e.gray.data(), W, W, H, e.table, &e.cam, &e.cand3, 1,
                                             nullptr, nullptr))),
        CASE("camera_batch second candidate bad", RVK_ERR_BAD_PARAM,
             rvk_ball_candidate_3d c[2] = {e.cand3, e.cand3};
             c[1].z = -kInf; auto* rp = res(e); RUN(rvk_ball_check_camera_batch(
                 e.gray.data(), W, W, H, e.table, &e.cam, c, 2, nullptr, rp))),
        CASE("camera_batch camera struct_size", RVK_ERR_BAD_STRUCT_SIZE, e.cam.struct_size = 4;
             auto* rp = res(e); RUN(rvk_ball_check_camera_batch(e.gray.data(), W, W, H, e.table,
                                                                &e.cam, &e.cand3, 1, nullptr, rp))),
        CASE("camera_batch results overlap plane", RVK_ERR_OVERLAP,
             std::memcpy(e.out(), e.gray.data(), e.gray.size());
             put(&e.arena, 4, uint32_t{sizeof(rvk_ball_check_result)});
             RUN(rvk_ball_check_camera_batch(e.out(), W, W, H, e.table, &e.cam, &e.cand3, 1,
                                             nullptr, e.result(4)))),
  });
#undef CHECK
#undef CAM
}

}  // namespace
}  // namespace rvk_test
