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
option(RVK_ENABLE_AVX512 "Compile the AVX-512 F/BW/VL paths (x86; chosen at run time, never on a NAO)" ON)
option(RVK_ENABLE_NEON "Compile the NEON paths (AArch64)" ON)
# The tests, benchmarks, demo and test oracles are AUTO when rvk is the top-level project: each
# is built when its dependencies are found, and the configure output says which are on and why
# not (ON: required, a missing dependency is an error; OFF: skipped). Embedded with
# add_subdirectory, they default to OFF. The library itself needs only a C++17 compiler and
# threads, so `cmake -S . -B build` works on a machine without GoogleTest, Google Benchmark,
# OpenCV, libyuv or libpng.
if(PROJECT_IS_TOP_LEVEL)
  set(RVK_EXTRAS_DEFAULT AUTO)
else()
  set(RVK_EXTRAS_DEFAULT OFF)
endif()
set(RVK_BUILD_TESTS ${RVK_EXTRAS_DEFAULT} CACHE STRING "Build the GoogleTest suite (AUTO: if GoogleTest is found)")
set(RVK_BUILD_BENCHMARKS ${RVK_EXTRAS_DEFAULT} CACHE STRING
    "Build the Google Benchmark binaries (AUTO: if Google Benchmark is found)")
set(RVK_BUILD_TOOLS ${RVK_EXTRAS_DEFAULT} CACHE STRING "Build tools/rvk-demo (AUTO: if libpng is found)")
set(RVK_WITH_ORACLES AUTO CACHE STRING
    "Use OpenCV and libyuv as test oracles and benchmark peers (AUTO: if both are found)")
foreach(v RVK_BUILD_TESTS RVK_BUILD_BENCHMARKS RVK_BUILD_TOOLS RVK_WITH_ORACLES)
  set_property(CACHE ${v} PROPERTY STRINGS AUTO ON OFF)
endforeach()
option(RVK_BUILD_FUZZERS "Build the libFuzzer harnesses (clang; instruments the library)" OFF)
# Warnings are errors in the library's own sources (kernels/CMakeLists.txt: -Wall -Wextra -Wshadow
# -Wconversion) when rvk is the top-level project and the compiler is GCC or Clang; embedded with
# add_subdirectory (or built by another compiler) they stay warnings, so a newer compiler's new
# warning never breaks a user's build.
if(PROJECT_IS_TOP_LEVEL AND CMAKE_CXX_COMPILER_ID MATCHES "^(GNU|Clang)$")
  set(RVK_WERROR_DEFAULT ON)
else()
  set(RVK_WERROR_DEFAULT OFF)
endif()
option(RVK_WERROR "Treat compiler warnings in the library sources as errors" ${RVK_WERROR_DEFAULT})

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
set(RVK_HAVE_AVX512 OFF)
set(RVK_HAVE_NEON OFF)
if(RVK_X86 AND RVK_ENABLE_SSSE3)
  set(RVK_HAVE_SSSE3 ON)
endif()
if(RVK_X86 AND RVK_ENABLE_AVX2)
  set(RVK_HAVE_AVX2 ON)
endif()
if(RVK_X86 AND RVK_ENABLE_AVX2 AND RVK_ENABLE_AVX512)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag("-mavx512f -mavx512bw -mavx512vl" RVK_COMPILER_HAS_AVX512)
  if(RVK_COMPILER_HAS_AVX512)
    set(RVK_HAVE_AVX512 ON)
  endif()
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

# Resolves an AUTO/ON/OFF setting to ON or OFF (a normal variable of the same name, which the
# subdirectories see): AUTO is ON iff `found`; ON with `found` false is an error.
function(rvk_resolve var found what hint)
  set(value "${${var}}")
  if(value STREQUAL "AUTO")
    if(found)
      message(STATUS "rvk: ${what}: ON")
      set(${var} ON PARENT_SCOPE)
    else()
      message(STATUS "rvk: ${what}: OFF (${hint} not found; -D${var}=ON makes that an error)")
      set(${var} OFF PARENT_SCOPE)
    endif()
  elseif(value)
    if(NOT found)
      message(FATAL_ERROR "rvk: ${var}=ON but ${hint} was not found")
    endif()
    message(STATUS "rvk: ${what}: ON")
    set(${var} ON PARENT_SCOPE)
  else()
    message(STATUS "rvk: ${what}: OFF (${var}=${value})")
    set(${var} OFF PARENT_SCOPE)
  endif()
endfunction()

# An AUTO/ON/OFF setting that needs one CMake package: looked up only if wanted.
function(rvk_resolve_package var package what hint)
  set(found OFF)
  if(${var})
    find_package(${package} QUIET)
    set(found ${${package}_FOUND})
  endif()
  rvk_resolve(${var} "${found}" "${what}" "${hint}")
  set(${var} ${${var}} PARENT_SCOPE)
endfunction()
rvk_resolve_package(RVK_BUILD_TESTS GTest "tests" "GoogleTest (Debian: libgtest-dev)")
rvk_resolve_package(RVK_BUILD_BENCHMARKS benchmark "benchmarks" "Google Benchmark (Debian: libbenchmark-dev)")
rvk_resolve_package(RVK_BUILD_TOOLS PNG "demo (tools/rvk-demo)" "libpng (Debian: libpng-dev)")
set(rvk_found OFF)
if(RVK_WITH_ORACLES AND (RVK_BUILD_TESTS OR RVK_BUILD_BENCHMARKS))
  find_package(OpenCV QUIET COMPONENTS core imgproc)
  find_library(LIBYUV_LIBRARY NAMES yuv)
  find_path(LIBYUV_INCLUDE_DIR libyuv.h)
  if(OpenCV_FOUND AND LIBYUV_LIBRARY AND LIBYUV_INCLUDE_DIR)
    set(rvk_found ON)
  endif()
elseif(NOT (RVK_BUILD_TESTS OR RVK_BUILD_BENCHMARKS) AND NOT RVK_WITH_ORACLES STREQUAL "OFF")
  set(RVK_WITH_ORACLES OFF)  # nothing would use them
endif()
rvk_resolve(RVK_WITH_ORACLES "${rvk_found}" "OpenCV/libyuv test oracles and benchmark peers"
            "OpenCV (libopencv-dev) or libyuv (libyuv-dev)")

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
