// Fuzzes rvk_ball_table_save_file and rvk_ball_table_load_file: the input's bytes as a file
// (regular, and with the checksum recomputed), loaded through the file exactly as through the
// buffer; then what is in the table saved and read back; and the paths a file entry point
// must refuse without blocking or touching anything: a FIFO, a directory, a symlink to a FIFO,
// an empty path, a path in a missing directory, a planted "<path>.tmp" symlink. The work
// directory is the fuzzer's own (mkdtemp under $TMPDIR, or /tmp), reused across inputs.
#include <rvk/rvk.h>

#include <dirent.h>
#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz/fuzz_input.h"

namespace {

char g_work_dir[4096];  // a copy for the exit handler (which runs after static destructors)

// Removes the work directory and everything the harness or the library left in it.
void remove_work_dir() {
  const std::string d = g_work_dir;
  if (DIR* dir = opendir(d.c_str())) {
    while (dirent* e = readdir(dir))
      if (std::strcmp(e->d_name, ".") && std::strcmp(e->d_name, ".."))
        unlink((d + "/" + e->d_name).c_str());
    closedir(dir);
  }
  rmdir((d + "/dir").c_str());
  rmdir(d.c_str());
}

const std::string& work_dir() {
  static const std::string dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::string tmpl = std::string(base && *base ? base : "/tmp") + "/rvk_fuzz_file_XXXXXX";
    std::vector<char> b(tmpl.begin(), tmpl.end());
    b.push_back('\0');
    if (!mkdtemp(b.data())) __builtin_trap();
    std::string d = b.data();
    if (mkfifo((d + "/fifo").c_str(), 0600) != 0 || mkdir((d + "/dir").c_str(), 0700) != 0 ||
        symlink((d + "/fifo").c_str(), (d + "/fifo_link").c_str()) != 0)
      __builtin_trap();
    // A victim file and a planted "<target>.tmp" symlink to it: saving to target must not
    // write through the link.
    std::FILE* f = std::fopen((d + "/victim").c_str(), "wb");
    if (!f) __builtin_trap();
    std::fputs("victim", f);
    std::fclose(f);
    if (symlink((d + "/victim").c_str(), (d + "/target.tmp").c_str()) != 0) __builtin_trap();
    std::snprintf(g_work_dir, sizeof g_work_dir, "%s", d.c_str());
    std::atexit(remove_work_dir);
    return d;
  }();
  return dir;
}

void write_file(const std::string& path, const uint8_t* p, size_t n) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();
  if (n && std::fwrite(p, 1, n, f) != n) __builtin_trap();
  std::fclose(f);
}

std::vector<uint8_t> read_file(const std::string& path) {
  std::vector<uint8_t> v;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return v;
  uint8_t buf[8192];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) v.insert(v.end(), buf, buf + n);
  std::fclose(f);
  return v;
}

// Loading the file gives exactly the status (and table) of loading the bytes.
void load_both_ways(const std::vector<uint8_t>& bytes) {
  const std::string& d = work_dir();
  write_file(d + "/in.bin", bytes.data(), bytes.size());
  rvk_ball_table* t = rvk_fuzz::shared_table();
  rvk_ball_table* u = nullptr;
  if (rvk_ball_table_create(&u) != RVK_OK) __builtin_trap();
  rvk_ball_table_clear(t);
  const int32_t s1 = rvk_ball_table_load_file(t, (d + "/in.bin").c_str());
  static const uint8_t kNothing = 0;  // a valid pointer for an empty input
  const int32_t s2 = rvk_ball_table_load(u, bytes.empty() ? &kNothing : bytes.data(),
                                         static_cast<int64_t>(bytes.size()));
  if (s1 != s2) __builtin_trap();
  std::vector<uint8_t> a(RVK_BALL_PATTERN_COUNT / 8), b(RVK_BALL_PATTERN_COUNT / 8);
  rvk_ball_table_bits(t, a.data(), static_cast<int64_t>(a.size()));
  rvk_ball_table_bits(u, b.data(), static_cast<int64_t>(b.size()));
  if (a != b) __builtin_trap();
  rvk_ball_table_destroy(u);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& d = work_dir();
  std::vector<uint8_t> bytes(data, data + size);
  load_both_ways(bytes);
  if (size == RVK_BALL_TABLE_BYTES) {  // reseal, so the field checks are reached
    uint64_t h = 0xcbf29ce484222325ull;
    for (size_t i = 0; i + 8 < size; ++i) h = (h ^ bytes[i]) * 0x100000001b3ull;
    for (int i = 0; i < 8; ++i) bytes[size - 8 + i] = static_cast<uint8_t>(h >> (8 * i));
    load_both_ways(bytes);
  }
  rvk_ball_table* t = rvk_fuzz::shared_table();
  // Save what the table holds (the loaded table, or empty), read the file back byte for byte.
  const uint8_t mode = size ? data[0] : 0;
  const std::string target = d + ((mode & 1) ? "/target" : "/out.bin");
  if (rvk_ball_table_save_file(t, target.c_str()) != RVK_OK) __builtin_trap();
  std::vector<uint8_t> want(RVK_BALL_TABLE_BYTES);
  int64_t n = 0;
  if (rvk_ball_table_save(t, want.data(), RVK_BALL_TABLE_BYTES, &n) != RVK_OK) __builtin_trap();
  if (read_file(target) != want) __builtin_trap();
  const std::vector<uint8_t> victim = read_file(d + "/victim");
  if (victim.size() != 6 || std::memcmp(victim.data(), "victim", 6) != 0) __builtin_trap();
  // Paths that must fail at once and change nothing.
  static const char* const kBad[] = {"/fifo", "/dir", "/fifo_link", "/missing/x.bin"};
  const std::string bad = d + kBad[(mode >> 1) % 4];
  if (rvk_ball_table_load_file(t, bad.c_str()) != RVK_ERR_IO) __builtin_trap();
  if ((mode >> 1) % 4 == 1 || (mode >> 1) % 4 == 3)
    if (rvk_ball_table_save_file(t, bad.c_str()) != RVK_ERR_IO) __builtin_trap();
  if (rvk_ball_table_save_file(t, "") != RVK_ERR_IO ||
      rvk_ball_table_load_file(t, "") != RVK_ERR_IO)
    __builtin_trap();
  return 0;
}
