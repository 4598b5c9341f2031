cmake_minimum_required(VERSION 3.25)

# The one place the version lives: it feeds the header, the soname and the Python package.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/VERSION" RVK_VERSION_FILE)
string(STRIP "${RVK_VERSION_FILE}" RVK_VERSION_FILE)
project(rvk VERSION ${RVK_VERSION_FILE} LANGUAGES C CXX)

# The ABI version is the soname's major number: bump it on any incompatible change of rvk.h.
set(RVK_ABI_VERSION 1)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RVK_ENABLE_SSSE3 "Compile the SSSE3 paths (x86)" ON)
option(RVK_ENABLE_AVX2 "Compile the AVX2 paths (x86)" ON)
option(RVK_ENABLE_NEON "Compile the NEON paths (AArch64)" ON)
option(RVK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RVK_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(RVK_BUILD_TOOLS "Build tools/rvk-demo" ON)
option(RVK_WITH_ORACLES "Use OpenCV and libyuv as test oracles and benchmark peers" ON)
option(RVK_BUILD_FUZZERS "Build the libFuzzer harnesses (clang; instruments the library)" OFF)

# Which ISA folders apply to this target processor.
set(RVK_X86 OFF)
set(RVK_ARM64 OFF)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64|i[3-6]86)$")
  set(RVK_X86 ON)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64|ARM64)$")
  set(RVK_ARM64 ON)
endif()

set(RVK_HAVE_SSSE3 OFF)
set(RVK_HAVE_AVX2 OFF)
set(RVK_HAVE_NEON OFF)
if(RVK_X86 AND RVK_ENABLE_SSSE3)
  set(RVK_HAVE_SSSE3 ON)
endif()
if(RVK_X86 AND RVK_ENABLE_AVX2)
  set(RVK_HAVE_AVX2 ON)
endif()
if(RVK_ARM64 AND RVK_ENABLE_NEON)
  set(RVK_HAVE_NEON ON)
endif()

configure_file(cmake/rvk_version.h.in "${CMAKE_CURRENT_BINARY_DIR}/include/rvk/rvk_version.h" @ONLY)

find_package(Eigen3 3.3 QUIET NO_MODULE)
if(RVK_BUILD_FUZZERS)
  # Instrument the library for coverage and memory errors; the harnesses link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -g)
  add_link_options(-fsanitize=address,undefined)
endif()
add_subdirectory(kernels)
include(cmake/install.cmake)

if(RVK_BUILD_TOOLS)
  add_subdirectory(tools/rvk-demo)
endif()

if(RVK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(RVK_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(RVK_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(fuzz)
endif()
