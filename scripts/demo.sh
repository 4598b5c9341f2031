#!/usr/bin/env bash
# Builds rvk and its demo, then runs the demo on the built-in synthetic field frame
# (or on the .yuyv frame given as argument). PNGs go to ./rvk-demo-out.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh demo
cmake -S . -B build-demo -DCMAKE_BUILD_TYPE=Release -DRVK_BUILD_TESTS=OFF -DRVK_BUILD_BENCHMARKS=OFF -DRVK_BUILD_TOOLS=ON >/dev/null
cmake --build build-demo -j"$(nproc)" --target rvk-demo
build-demo/tools/rvk-demo/rvk-demo --out rvk-demo-out "$@"
