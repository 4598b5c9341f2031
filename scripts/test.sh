#!/usr/bin/env bash
# Builds rvk and runs every test. Stages (all by default; pick with RVK_TEST_STAGES="..."):
#   release  Release build in build/, the whole ctest suite: GoogleTest for every ISA this CPU
#            has, emulated robot CPUs (qemu), Python package, install + consumers, ABI checks,
#            the ISA-object symbol check (isa_symbols) and the clang-format check (format)
#   clang    the library (-Werror) and the GoogleTest suite built with Clang in build-clang/,
#            run without the exhaustive sweeps (those run in release)
#   portable the x86 build without SIMD paths (preset portable-only: SSSE3/AVX2/AVX-512 off) in
#            build-portable/, the GoogleTest suite without the exhaustive sweeps
#   asan     the GoogleTest suite under ASan + UBSan (-fno-sanitize-recover)
#   tsan     the thread-safety stress program under TSan
#   abi      libabigail: the ABI of librvk.so against the committed baseline
#   fuzz     every libFuzzer harness for RVK_FUZZ_SECONDS (default 40) seconds (+ seeds, regressions)
#   aarch64  cross build for AArch64 (NEON), the whole C suite under qemu-aarch64, then a
#            library build without NEON and the suite restricted to portable (RVK_ISA=portable)
set -euo pipefail
cd "$(dirname "$0")/.."
stages=${RVK_TEST_STAGES:-"release clang portable asan tsan abi fuzz aarch64"}
jobs=$(nproc)
scripts/deps.sh test
has() { [[ " $stages " == *" $1 "* ]]; }
banner() { printf '\n==== %s ====\n' "$*"; }
# ccache for the extra builds (clang, portable) when it is installed; harmless without.
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

if has release; then
  banner "release: build and ctest"
  # Everything on (a missing dependency is an error here, not a silently skipped test).
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DRVK_BUILD_TESTS=ON -DRVK_BUILD_BENCHMARKS=ON \
    -DRVK_BUILD_TOOLS=ON -DRVK_WITH_ORACLES=ON >/dev/null
  cmake --build build -j"$jobs"
  (cd build && ctest -j"$jobs" -LE slow --output-on-failure --no-tests=error --timeout 1800)
fi

if has clang; then
  banner "clang: library (-Werror) and GoogleTest suite built with Clang"
  scripts/deps.sh clang
  SECONDS=0
  cmake --preset clang "${launcher[@]}" -DRVK_BUILD_TESTS=ON -DRVK_WERROR=ON >/dev/null
  cmake --build build-clang -j"$jobs" --target rvk rvk_tests
  build-clang/tests/rvk_tests --gtest_filter='-*Exhaustive*' --gtest_brief=1
  echo "clang stage: ${SECONDS}s"
fi

if has portable; then
  banner "portable: x86 build without SIMD paths, GoogleTest suite"
  SECONDS=0
  cmake --preset portable-only "${launcher[@]}" -DRVK_BUILD_TESTS=ON >/dev/null
  cmake --build build-portable -j"$jobs" --target rvk rvk_tests
  build-portable/tests/rvk_tests --gtest_filter='-*Exhaustive*' --gtest_brief=1
  echo "portable stage: ${SECONDS}s"
fi

if has asan; then
  banner "asan: GoogleTest suite under AddressSanitizer + UndefinedBehaviorSanitizer"
  cmake --preset asan -DRVK_BUILD_TESTS=ON -DRVK_BUILD_TOOLS=OFF >/dev/null
  cmake --build build-asan -j"$jobs" --target rvk_tests
  # The exhaustive 2^24 sweeps run natively above; here everything else, every ISA.
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    build-asan/tests/rvk_tests --gtest_filter='-*Exhaustive*' --gtest_brief=1
fi

if has tsan; then
  banner "tsan: thread-safety stress under ThreadSanitizer"
  cmake --preset tsan -DRVK_BUILD_TESTS=ON -DRVK_BUILD_TOOLS=OFF -DRVK_WITH_ORACLES=OFF >/dev/null
  cmake --build build-tsan -j"$jobs" --target rvk_stress
  # 8 threads x 120 jobs (every family, and the scratch histogram) while the ISA restriction
  # flips: about 10 s under TSan.
  TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 build-tsan/tests/rvk_stress 8 120
fi

if has abi; then
  banner "abi: libabigail check against tests/abi/librvk.abi"
  scripts/deps.sh abi
  tests/abi/check_abi.sh
fi

if has fuzz; then
  banner "fuzz: bounded libFuzzer runs"
  scripts/deps.sh fuzz
  scripts/fuzz.sh "${RVK_FUZZ_SECONDS:-40}"
fi
if has aarch64; then
  banner "aarch64: NEON cross build, C suite under qemu-aarch64"
  scripts/deps.sh aarch64
  cmake --preset aarch64 -DRVK_BUILD_TESTS=ON -DRVK_BUILD_BENCHMARKS=ON >/dev/null
  cmake --build build-aarch64 -j"$jobs"
  (cd build-aarch64 && ctest -j"$jobs" -LE slow --output-on-failure --no-tests=error --timeout 2400)
  banner "aarch64: the portable path alone (a build without NEON, and the suite restricted to portable)"
  cmake --preset aarch64 -B build-aarch64-portable -DRVK_ENABLE_NEON=OFF -DRVK_BUILD_TESTS=OFF \
    -DRVK_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-aarch64-portable -j"$jobs" --target rvk rvk_static
  RVK_ISA=portable qemu-aarch64 -L /usr/aarch64-linux-gnu build-aarch64/tests/rvk_tests --gtest_brief=1 \
    --gtest_filter='-*Exhaustive*:*DeathTest*:*HclBuildParity*:*BallTableTexture*:*BallTableProcedural*'
fi
banner "all stages passed: $stages"
