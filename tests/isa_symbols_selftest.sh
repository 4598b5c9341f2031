#!/usr/bin/env bash
# scripts/check_isa_symbols.sh must catch what it is for: a planted `inline` function and a
# std::vector instantiation from one header, used by an "avx2" object and a "baseline" object,
# must be reported (exit 1); the same header with the function static (internal linkage) and no
# shared template must pass; two objects of the same ISA must pass; and a --known entry must
# turn the collision into a report.
# usage: tests/isa_symbols_selftest.sh <c++ compiler> <nm> <readelf> <source-dir>
set -euo pipefail
cxx=$1 nm=$2 readelf=$3 src=$4
check=("$src/scripts/check_isa_symbols.sh" --nm "$nm" --readelf "$readelf")
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/kernels/avx2" "$tmp/kernels/api" "$tmp/kernels/avx2b"
cat > "$tmp/plant.h" <<'EOF'
#include <vector>
#ifdef PLANT_STATIC
static
#else
inline
#endif
__attribute__((noinline)) int rvk_planted(int x) { return x * 3 + 1; }
#ifndef PLANT_STATIC
inline __attribute__((noinline)) void rvk_planted_vec(std::vector<int>& v, int x) { v.push_back(x); }
#endif
EOF
cat > "$tmp/use.cc" <<'EOF'
#include "plant.h"
int USE(int x) {
#ifndef PLANT_STATIC
  std::vector<int> v; rvk_planted_vec(v, x); x += v.back();
#endif
  return rvk_planted(x);
}
EOF
build() {  # build <dir> <object> <use-name> [flags...]
  local dir=$1 obj=$2 name=$3; shift 3
  "$cxx" -std=c++17 -O2 -c -I"$tmp" -DUSE="$name" "$@" "$tmp/use.cc" -o "$tmp/$dir/$obj"
}
build kernels/avx2 a.o use_avx2
build kernels/api b.o use_api
if "${check[@]}" "$tmp/kernels/avx2/a.o" "$tmp/kernels/api/b.o" > "$tmp/out"; then
  cat "$tmp/out"; echo "FAIL: the planted inline function shared by an ISA and a baseline object passed"; exit 1
fi
cat "$tmp/out"
grep -q "COLLISION \[avx2,baseline\] rvk_planted(int)" "$tmp/out" || { echo "FAIL: rvk_planted not named"; exit 1; }
grep -q "COLLISION.*std::vector<int" "$tmp/out" || { echo "FAIL: the std::vector<int> instantiation not named"; exit 1; }

# Known entries: reported, not failed on.
grep -Eo '^    _Z[^ ]+$' "$tmp/out" | sed 's/^ *//' > "$tmp/known"
"${check[@]}" --known "$tmp/known" "$tmp/kernels/avx2/a.o" "$tmp/kernels/api/b.o" > "$tmp/out2" ||
  { cat "$tmp/out2"; echo "FAIL: known collisions failed the check"; exit 1; }
grep -q "^known \[avx2,baseline\] rvk_planted(int)" "$tmp/out2" || { cat "$tmp/out2"; echo "FAIL: known not reported"; exit 1; }

# Same ISA twice: harmless.
build kernels/avx2b c.o use_avx2b
mv "$tmp/kernels/avx2b/c.o" "$tmp/kernels/avx2/c.o"
"${check[@]}" "$tmp/kernels/avx2/a.o" "$tmp/kernels/avx2/c.o" > "$tmp/out3" ||
  { cat "$tmp/out3"; echo "FAIL: two objects of one ISA reported"; exit 1; }

# The fix: internal linkage.
build kernels/avx2 a.o use_avx2 -DPLANT_STATIC
build kernels/api b.o use_api -DPLANT_STATIC
"${check[@]}" "$tmp/kernels/avx2/a.o" "$tmp/kernels/api/b.o" > "$tmp/out4" ||
  { cat "$tmp/out4"; echo "FAIL: static functions reported"; exit 1; }
echo "isa_symbols self-test: planted collisions caught, known/same-ISA/static cases pass"
