#!/usr/bin/env bash
# Compares the ABI of librvk.so (built with debug info in build-abi/) with the committed baseline
# tests/abi/librvk.abi. An incompatible change fails unless the soname's major version changed.
#   tests/abi/check_abi.sh           check
#   tests/abi/check_abi.sh --update  rewrite the baseline (after a deliberate, versioned change)
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake -S . -B build-abi -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRVK_BUILD_TESTS=OFF -DRVK_BUILD_BENCHMARKS=OFF \
  -DRVK_BUILD_TOOLS=OFF >/dev/null
cmake --build build-abi -j"$(nproc)" --target rvk >/dev/null
lib=$(readlink -f build-abi/kernels/librvk.so)
abidw --no-corpus-path --headers-dir include/rvk --headers-dir build-abi/include/rvk "$lib" > build-abi/librvk.abi
if [ "${1:-}" = --update ]; then
  cp build-abi/librvk.abi tests/abi/librvk.abi
  echo "baseline updated"; exit 0
fi
set +e
abidiff --headers-dir2 include/rvk tests/abi/librvk.abi build-abi/librvk.abi > build-abi/abidiff.txt
rc=$?
set -e
cat build-abi/abidiff.txt
old_soname=$(grep -o "soname='[^']*'" tests/abi/librvk.abi | head -1)
new_soname=$(grep -o "soname='[^']*'" build-abi/librvk.abi | head -1)
if (( rc & 8 )) && [ "$old_soname" = "$new_soname" ]; then
  echo "incompatible ABI change without a new soname ($new_soname): bump RVK_ABI_VERSION" >&2; exit 1
fi
if (( rc & 3 )); then echo "abidiff failed ($rc)" >&2; exit 1; fi
echo "ABI check: ok (abidiff status $rc, $new_soname)"
