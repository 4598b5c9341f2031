// Writes the seed corpora of the table loaders (valid saved tables), or checks that the
// committed ones are still exactly what this library writes:
//   rvk_make_seeds <fuzz/seeds dir>          write
//   rvk_make_seeds --check <fuzz/seeds dir>  compare (exit 1 on a difference)
// Built in the fuzz build only (fuzz/CMakeLists.txt); not a fuzzer.
#include <rvk/rvk.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

bool check_mode = false;
int failures = 0;

void emit(const std::string& path, const std::vector<uint8_t>& bytes) {
  if (check_mode) {
    std::vector<uint8_t> old(bytes.size() + 1);
    std::FILE* f = std::fopen(path.c_str(), "rb");
    const size_t n = f ? std::fread(old.data(), 1, old.size(), f) : 0;
    if (f) std::fclose(f);
    old.resize(n);
    if (old != bytes) {
      std::fprintf(stderr, "%s differs from what the library writes now\n", path.c_str());
      ++failures;
    }
    return;
  }
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size()) ++failures;
  if (f) std::fclose(f);
}

void hcl_seed(const std::string& dir, const char* name, int by, int bu, int bv,
              const rvk_hcl_classes* cs) {
  int64_t cells = 0, written = 0;
  if (rvk_hcl_table_size(by, bu, bv, &cells) != RVK_OK) {
    ++failures;
    return;
  }
  std::vector<uint8_t> table(static_cast<size_t>(cells));
  if (rvk_hcl_table_build(cs, by, bu, bv, 1, table.data(), cells) != RVK_OK) {
    ++failures;
    return;
  }
  rvk_hcl_table_save(cs, by, bu, bv, table.data(), cells, nullptr, 0, &written);
  std::vector<uint8_t> buf(static_cast<size_t>(written));
  if (rvk_hcl_table_save(cs, by, bu, bv, table.data(), cells, buf.data(), written, &written) !=
      RVK_OK) {
    ++failures;
    return;
  }
  emit(dir + "/fuzz_hcl_load/" + name, buf);
}

void ball_seed(const std::string& dir, const char* name, const rvk_ball_grid* grid) {
  rvk_ball_table* t = nullptr;
  if (rvk_ball_table_create(&t) != RVK_OK) {
    ++failures;
    return;
  }
  if (grid && rvk_ball_table_generate(t, nullptr, grid, 1, nullptr, nullptr) != RVK_OK) ++failures;
  std::vector<uint8_t> buf(RVK_BALL_TABLE_BYTES);
  int64_t written = 0;
  if (rvk_ball_table_save(t, buf.data(), RVK_BALL_TABLE_BYTES, &written) != RVK_OK) ++failures;
  rvk_ball_table_destroy(t);
  emit(dir + "/fuzz_ball_table_load/" + name, buf);
}

}  // namespace

int main(int argc, char** argv) {
  int a = 1;
  if (argc > 1 && std::strcmp(argv[1], "--check") == 0) check_mode = true, ++a;
  if (a >= argc) {
    std::fprintf(stderr, "usage: %s [--check] <fuzz/seeds dir>\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[a];
  rvk_hcl_classes cs;
  cs.struct_size = sizeof cs;
  rvk_hcl_classes_default(&cs);
  hcl_seed(dir, "default_1_1_1.rvkhcl", 1, 1, 1, nullptr);
  hcl_seed(dir, "default_2_2_2.rvkhcl", 2, 2, 2, &cs);
  hcl_seed(dir, "default_3_2_2.rvkhcl", 3, 2, 2, &cs);
  hcl_seed(dir, "default_4_4_4.rvkhcl", 4, 4, 4, &cs);
  cs.count = 2;  // a short set: unused entries are zero in the file
  cs.classes[1].h_min = 200;
  cs.classes[1].h_max = 20;  // wrapping hue range
  hcl_seed(dir, "two_classes_4_3_2.rvkhcl", 4, 3, 2, &cs);
  cs.count = 0;
  hcl_seed(dir, "no_class_2_1_3.rvkhcl", 2, 1, 3, &cs);

  ball_seed(dir, "empty.rvkball", nullptr);
  rvk_ball_grid g;
  std::memset(&g, 0, sizeof g);
  g.struct_size = sizeof g;
  g.a_min_deg = g.b_min_deg = g.c_min_deg = -20;
  g.a_max_deg = g.b_max_deg = g.c_max_deg = 20;
  g.a_step_deg = g.b_step_deg = g.c_step_deg = 10;
  g.blur_count = 2;
  g.blur_da_deg[0] = -3;
  g.blur_db_deg[1] = 3;
  ball_seed(dir, "procedural_small.rvkball", &g);
  if (failures) std::fprintf(stderr, "%d seed(s) failed\n", failures);
  return failures ? 1 : 0;
}
