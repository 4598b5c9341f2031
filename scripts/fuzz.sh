#!/usr/bin/env bash
# Builds the libFuzzer harnesses with clang (library instrumented with ASan + UBSan), replays the
# committed regression inputs, then runs every fuzzer for a bounded time.
#   scripts/fuzz.sh [seconds-per-fuzzer]   (default 60)
# Crashes are written to build-fuzz/artifacts/<fuzzer>/; copy them to
# tests/fuzz_regressions/<fuzzer>/ once fixed.
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRVK_BUILD_FUZZERS=ON \
  -DRVK_BUILD_TESTS=OFF -DRVK_BUILD_BENCHMARKS=OFF -DRVK_BUILD_TOOLS=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc)"
(cd build-fuzz && ctest --output-on-failure)
for f in build-fuzz/fuzz/fuzz_*; do
  [ -x "$f" ] || continue
  name=$(basename "$f")
  corpus=build-fuzz/corpus/$name; mkdir -p "$corpus" "build-fuzz/artifacts/$name"
  seeds=()
  [ -d "fuzz/seeds/$name" ] && seeds+=("fuzz/seeds/$name")
  [ -d "tests/fuzz_regressions/$name" ] && seeds+=("tests/fuzz_regressions/$name")
  echo "== $name for ${secs}s"
  "$f" -max_total_time="$secs" -print_final_stats=0 -artifact_prefix="build-fuzz/artifacts/$name/" \
       "$corpus" "${seeds[@]}" 2>&1 | tail -3
done
