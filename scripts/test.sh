#!/usr/bin/env bash
# Builds rvk (Release, build/) and runs every test: the GoogleTest suite for every ISA this CPU
# has, the emulated robot CPUs (qemu), the Python package's tests — all through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh test
jobs=$(nproc)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs"
(cd build && ctest -j"$jobs" --output-on-failure --timeout 1800)
