#!/usr/bin/env bash
# `cmake -S . -B build` on a machine that has only the library's own dependencies: GoogleTest,
# Google Benchmark, OpenCV and libpng are hidden from CMake (CMAKE_DISABLE_FIND_PACKAGE_*, and
# libyuv's lookup is pointed at nothing), as if not installed. The configure must succeed,
# say that the tests, benchmarks, demo and oracles are off and why, and define the library
# targets only; then the same with each of them asked for explicitly must fail.
# usage: tests/configure_minimal.sh <source-dir> [cmake]
set -euo pipefail
src=$(cd "$1" && pwd); cmake=${2:-cmake}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
hide=(-DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON
      -DCMAKE_DISABLE_FIND_PACKAGE_OpenCV=ON -DCMAKE_DISABLE_FIND_PACKAGE_PNG=ON
      -DLIBYUV_LIBRARY=LIBYUV_LIBRARY-NOTFOUND -DLIBYUV_INCLUDE_DIR=LIBYUV_INCLUDE_DIR-NOTFOUND)
"$cmake" -S "$src" -B "$tmp/b" "${hide[@]}" > "$tmp/out" 2>&1 || { cat "$tmp/out"; echo "FAIL: configure failed"; exit 1; }
cat "$tmp/out"
for want in "rvk: tests: OFF (GoogleTest" "rvk: benchmarks: OFF (Google Benchmark" "rvk: demo (tools/rvk-demo): OFF (libpng"; do
  grep -qF "$want" "$tmp/out" || { echo "FAIL: configure output lacks: $want"; exit 1; }
done
"$cmake" --build "$tmp/b" --target help > "$tmp/targets"
grep -q ' rvk$\| rvk_static$' "$tmp/targets" || { echo "FAIL: no library target"; exit 1; }
if grep -qE ' (rvk_tests|rvk-demo|rvk_[a-z_]+_bench)$' "$tmp/targets"; then
  echo "FAIL: test/benchmark/demo targets defined without their dependencies"; exit 1
fi
for opt in RVK_BUILD_TESTS RVK_BUILD_BENCHMARKS RVK_BUILD_TOOLS; do
  if "$cmake" -S "$src" -B "$tmp/$opt" "${hide[@]}" -D$opt=ON > "$tmp/out" 2>&1; then
    echo "FAIL: -D$opt=ON configured although its dependency is missing"; exit 1
  fi
done
echo "library-only configure: ok"
