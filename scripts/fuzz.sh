#!/usr/bin/env bash
# Builds the libFuzzer harnesses with clang (library instrumented with ASan + UBSan), replays the
# committed regression inputs and seed corpora (ctest), then runs every fuzzer for a bounded time.
#   scripts/fuzz.sh [seconds-per-fuzzer]   (default 40; 10 fuzzers: about 7 minutes + the build)
#   RVK_FUZZERS="fuzz_cns fuzz_hcl" scripts/fuzz.sh 600   (some fuzzers only, longer)
# Crashes are written to build-fuzz/artifacts/<fuzzer>/ (the log to build-fuzz/logs/); minimise
# one with  build-fuzz/fuzz/<fuzzer> -minimize_crash=1 -runs=100000 <crash>  and commit it under
# tests/fuzz_regressions/<fuzzer>/ with the fix (ctest then replays it in every fuzz run).
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-40}
jobs=$(nproc)
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRVK_BUILD_FUZZERS=ON \
  -DRVK_BUILD_TESTS=OFF -DRVK_BUILD_BENCHMARKS=OFF -DRVK_BUILD_TOOLS=OFF >/dev/null
cmake --build build-fuzz -j"$jobs"
(cd build-fuzz && ctest --output-on-failure)
mkdir -p build-fuzz/logs
failed=()
for f in build-fuzz/fuzz/fuzz_*; do
  [ -x "$f" ] || continue
  name=$(basename "$f")
  if [ -n "${RVK_FUZZERS:-}" ] && [[ " $RVK_FUZZERS " != *" $name "* ]]; then continue; fi
  corpus=build-fuzz/corpus/$name; mkdir -p "$corpus" "build-fuzz/artifacts/$name"
  seeds=()
  [ -d "fuzz/seeds/$name" ] && seeds+=("fuzz/seeds/$name")
  [ -d "tests/fuzz_regressions/$name" ] && seeds+=("tests/fuzz_regressions/$name")
  echo "== $name for ${secs}s"
  log=build-fuzz/logs/$name.log
  if "$f" -max_total_time="$secs" -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="build-fuzz/artifacts/$name/" "$corpus" "${seeds[@]}" >"$log" 2>&1; then
    grep -E "^(stat::number_of_executed_units|stat::peak_rss_mb)|Done [0-9]+ runs" "$log" | tr '\n' ' '; echo
  else
    echo "!! $name FAILED (log: $log):"; tail -60 "$log"; ls -l "build-fuzz/artifacts/$name/"
    failed+=("$name")
  fi
done
if [ ${#failed[@]} -ne 0 ]; then echo "fuzzers failed: ${failed[*]}" >&2; exit 1; fi
echo "all fuzzers ran clean"
