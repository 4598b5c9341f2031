#!/usr/bin/env bash
# Runs every rvk benchmark binary of a build (default build/) once, writes the JSON files to
# <build>/bench-results/ and prints the Markdown tables of bench/report.py (the README's).
#   bench/run_all.sh [build-dir] [extra Google Benchmark flags...]
# The full 1° ball-table grid against the reference generator (~1 CPU-minute) is left out
# unless RVK_BENCH_FULL_BALL_GRID=1.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}; shift || true
out=$build/bench-results; mkdir -p "$out"
for b in "$build"/bench/rvk_*_bench; do
  name=$(basename "$b")
  filter=()
  if [ "$name" = rvk_ball_table_bench ] && [ "${RVK_BENCH_FULL_BALL_GRID:-0}" != 1 ]; then
    filter=(--benchmark_filter='-.*1deg/reference.*')
  fi
  echo "== $name" >&2
  "$b" --benchmark_min_time=0.2 "${filter[@]}" --benchmark_out="$out/$name.json" --benchmark_out_format=json "$@" >/dev/null
done
/usr/bin/python3 bench/report.py "$out"/*.json
