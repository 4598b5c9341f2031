// Thread-safety stress test (run under TSan in CI): from the very start of the process, many
// threads call every kernel at once while another thread keeps restricting and restoring the
// ISA (rvk_set_isa). The first calls race on the one-time CPU detection. Afterwards every
// result is compared with a single-threaded portable run: all ISAs give the same bytes, so any
// difference is a race.
#include <rvk/rvk.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

#include "tests/stress/stress_jobs.h"

int main(int argc, char** argv) {
  const int threads = argc > 1 ? std::atoi(argv[1]) : 6;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 20;
  const std::vector<rvk_stress::Job>& jobs = rvk_stress::all_jobs();
  const size_t n_tasks = static_cast<size_t>(threads) * rounds;
  std::vector<std::vector<uint8_t>> results(n_tasks);
  std::vector<int32_t> statuses(n_tasks, 0);
  std::atomic<bool> go{false}, done{false};

  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      while (!go.load()) {
      }
      for (int r = 0; r < rounds; ++r) {
        const size_t task = static_cast<size_t>(t) * rounds + r;
        statuses[task] = jobs[task % jobs.size()].run(static_cast<uint32_t>(task), &results[task]);
      }
    });
  }
  std::thread toggler([&] {
    while (!go.load()) {
    }
    const int32_t isas[] = {RVK_ISA_PORTABLE, RVK_ISA_SSSE3, RVK_ISA_AVX2,
                            RVK_ISA_AVX512,   RVK_ISA_NEON,  RVK_ISA_AUTO};
    for (unsigned i = 0; !done.load(); ++i) {
      rvk_set_isa(isas[i % 6]);  // unsupported ones fail harmlessly
      (void)rvk_selected_isa(RVK_KERNEL_SPLIT);
      std::this_thread::yield();
    }
    rvk_set_isa(RVK_ISA_AUTO);
  });
  go.store(true);
  for (std::thread& th : pool) th.join();
  done.store(true);
  toggler.join();

  // Reference: the same tasks, one thread, portable.
  if (rvk_set_isa(RVK_ISA_PORTABLE) != RVK_OK) return 2;
  size_t bad = 0;
  for (size_t task = 0; task < n_tasks; ++task) {
    std::vector<uint8_t> ref;
    const int32_t st = jobs[task % jobs.size()].run(static_cast<uint32_t>(task), &ref);
    if (st != statuses[task] || ref != results[task]) {
      if (++bad <= 5)
        std::fprintf(stderr, "task %zu (%s) differs\n", task, jobs[task % jobs.size()].name);
    }
  }
  std::printf("%zu tasks of %zu kinds on %d threads: %zu differ\n", n_tasks, jobs.size(), threads,
              bad);
  return bad ? 1 : 0;
}
