// Ball-table generation keeps its blur row cache inside the 256 MiB rvk.h promises (issue 16,
// item 7): every structure of the cache counts, not only the rows. Measured: the peak resident
// memory a generation adds, in a forked child (so the parent's memory does not count).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "rvk/rvk.h"
#include "tests/support/isa.h"

namespace {

// VmRSS or VmHWM of this process in KiB, from /proc/self/status (-1 if unreadable).
int64_t status_kib(const char* key) {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return -1;
  char line[256];
  int64_t v = -1;
  const size_t n = std::strlen(key);
  while (std::fgets(line, sizeof line, f))
    if (std::strncmp(line, key, n) == 0) v = std::strtoll(line + n + 1, nullptr, 10);
  std::fclose(f);
  return v;
}

// Peak resident KiB added by one generation of `grid`, run in a child process; -1 on failure.
int64_t generation_peak_kib(const rvk_ball_grid& grid, int32_t threads) {
  int fds[2];
  if (pipe(fds) != 0) return -1;
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    close(fds[0]);
    rvk_ball_table* t = nullptr;
    int64_t delta = -1;
    if (rvk_ball_table_create(&t) == RVK_OK) {
      const int64_t rss0 = status_kib("VmRSS:");
      if (rvk_ball_table_generate(t, nullptr, &grid, threads, nullptr, nullptr) == RVK_OK)
        delta = status_kib("VmHWM:") - rss0;
    }
    if (write(fds[1], &delta, sizeof delta) != sizeof delta) _exit(2);
    _exit(0);
  }
  close(fds[1]);
  int64_t delta = -1;
  if (read(fds[0], &delta, sizeof delta) != sizeof delta) delta = -1;
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? delta : -1;
}

TEST(BallGenerateMemory, BlurCacheStaysInsideItsBudget) {
  if (status_kib("VmHWM:") < 0) GTEST_SKIP() << "no /proc/self/status";
  // Under qemu-user the resident memory is the emulator's, and 3.9 million rows take minutes.
  if (rvk_test::kEmulated) GTEST_SKIP() << "emulated: measured natively";
  // 1400 x 1400 (a, b) values, one c, one blur pair off the grid: 3.9 million distinct rows.
  // Its rows alone (63 MB) fit 256 MiB, the whole cache (index, angle lists, rows: ~450 MB)
  // does not, so the rows must be recomputed instead of cached.
  rvk_ball_grid g;
  std::memset(&g, 0, sizeof g);
  g.struct_size = sizeof g;
  g.a_min_deg = g.b_min_deg = -69.95;
  g.a_max_deg = g.b_max_deg = 69.95;
  g.a_step_deg = g.b_step_deg = 0.1;
  g.c_min_deg = g.c_max_deg = 0;
  g.c_step_deg = 1;
  g.blur_count = 1;
  g.blur_da_deg[0] = 0.05;
  g.blur_db_deg[0] = -0.05;
  const int64_t peak = generation_peak_kib(g, 2);
  ASSERT_GE(peak, 0) << "the generation failed";
  std::printf("peak resident memory added by the generation: %lld KiB\n",
              static_cast<long long>(peak));
  // 256 MiB for the cache, and the rest of generation (two 128 KiB sets, the axes) far below
  // 32 MiB.
  EXPECT_LE(peak, (256 + 32) * 1024);
}

}  // namespace
