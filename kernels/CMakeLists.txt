# The library: one object library, linked into a shared (versioned soname) and a static archive.
#
# Every ISA folder is compiled with its own flags and nothing else; api/, dispatch/, common/,
# portable/ and ball/ are compiled for the baseline only (a stray AVX instruction in a shared
# file would crash a NAO). New kernel files are picked up by the globs: add a file, re-run cmake.

file(GLOB RVK_BASE_SOURCES CONFIGURE_DEPENDS
  api/*.cc dispatch/*.cc common/*.cc portable/*.cc ball/*.cc)
file(GLOB RVK_SSSE3_SOURCES CONFIGURE_DEPENDS ssse3/*.cc)
file(GLOB RVK_AVX2_SOURCES CONFIGURE_DEPENDS avx2/*.cc)
file(GLOB RVK_NEON_SOURCES CONFIGURE_DEPENDS neon/*.cc)
file(GLOB RVK_AVX512_SOURCES CONFIGURE_DEPENDS avx512/*.cc)

set(RVK_SOURCES ${RVK_BASE_SOURCES})
set(RVK_ISA_DEFINES)
if(RVK_HAVE_SSSE3)
  list(APPEND RVK_SOURCES ${RVK_SSSE3_SOURCES})
  set_source_files_properties(${RVK_SSSE3_SOURCES} PROPERTIES COMPILE_OPTIONS "-mssse3")
  list(APPEND RVK_ISA_DEFINES RVK_HAVE_SSSE3=1)
endif()
if(RVK_HAVE_AVX2)
  list(APPEND RVK_SOURCES ${RVK_AVX2_SOURCES})
  # AVX2 only: no FMA, so the compiler cannot contract a*b+c and change float results.
  set_source_files_properties(${RVK_AVX2_SOURCES} PROPERTIES COMPILE_OPTIONS "-mavx2;-mno-fma")
  list(APPEND RVK_ISA_DEFINES RVK_HAVE_AVX2=1)
endif()
if(RVK_HAVE_AVX512)
  list(APPEND RVK_SOURCES ${RVK_AVX512_SOURCES})
  # AVX-512 F/BW/VL only (no VBMI, no IFMA, ...: none behind its own CPUID check yet) and no FMA
  # contraction (-ffp-contract=off, library-wide). GCC also gets -mno-fma; clang cannot: there
  # AVX-512F depends on FMA, and -mno-fma after -mavx512f turns AVX-512 off again.
  set_source_files_properties(${RVK_AVX512_SOURCES} PROPERTIES COMPILE_OPTIONS
    "-mavx512f;-mavx512bw;-mavx512vl;$<$<CXX_COMPILER_ID:GNU>:-mno-fma>")
  list(APPEND RVK_ISA_DEFINES RVK_HAVE_AVX512=1)
endif()
if(RVK_HAVE_NEON)
  list(APPEND RVK_SOURCES ${RVK_NEON_SOURCES})
  # NEON is baseline on AArch64; forbid fused multiply-add contraction for bit-identity.
  set_source_files_properties(${RVK_NEON_SOURCES} PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
  list(APPEND RVK_ISA_DEFINES RVK_HAVE_NEON=1)
endif()

find_package(Threads REQUIRED)

add_library(rvk_objects OBJECT ${RVK_SOURCES})
target_include_directories(rvk_objects
  PUBLIC
    "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
    "$<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>"
  PRIVATE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(rvk_objects PRIVATE RVK_BUILDING=1 ${RVK_ISA_DEFINES})
# Exact float arithmetic everywhere: no contraction, no fast-math.
target_compile_options(rvk_objects PRIVATE -ffp-contract=off -fno-math-errno)

# Warnings (GCC and Clang): -Wconversion catches silent narrowing in the fixed-point kernel math,
# -Wshadow a block variable hiding a loop one. Clang's -Wconversion also means -Wsign-conversion,
# which GCC's does not for C++: switched off so that both compilers check the same thing.
set(RVK_WARNING_FLAGS -Wall -Wextra -Wshadow -Wconversion)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  list(APPEND RVK_WARNING_FLAGS -Wno-sign-conversion)
endif()
target_compile_options(rvk_objects PRIVATE ${RVK_WARNING_FLAGS})
if(RVK_WERROR)
  target_compile_options(rvk_objects PRIVATE -Werror)
  # The one list of library sources (relative to kernels/) that still warn and so are compiled
  # without -Werror: empty it as they are fixed. Their warnings still show in the build log.
  set(RVK_WERROR_EXEMPT
    ball/generate.cc  # GCC 12 -Wconversion, Clang 14 -Wimplicit-int-float-conversion: line 124
  )
  list(TRANSFORM RVK_WERROR_EXEMPT PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
  if(RVK_WERROR_EXEMPT)
    # APPEND: the ISA folders' own COMPILE_OPTIONS (-mavx2 ...) stay; source options come after
    # the target's on the command line, so -Wno-error wins over -Werror.
    set_property(SOURCE ${RVK_WERROR_EXEMPT} APPEND PROPERTY COMPILE_OPTIONS -Wno-error)
  endif()
endif()

# A hardened binary (RVK_HARDEN, default ON): stack canaries in functions with arrays or
# address-taken locals, stack-clash probes, CET (IBT + shadow stack) landing pads on x86,
# _FORTIFY_SOURCE=2 in optimised builds (not with sanitizers, whose interceptors it bypasses),
# and a read-only GOT bound at load time (-z relro -z now). Measured: no kernel slower (README).
# tests/hardening.cmake reads the result back from librvk.so.
option(RVK_HARDEN "Build librvk with stack protector, fortify, stack-clash, CET and full RELRO" ON)
if(RVK_HARDEN)
  include(CheckCXXCompilerFlag)
  set(RVK_HARDEN_FLAGS -fstack-protector-strong)
  check_cxx_compiler_flag(-fstack-clash-protection RVK_HAVE_STACK_CLASH)
  if(RVK_HAVE_STACK_CLASH)
    list(APPEND RVK_HARDEN_FLAGS -fstack-clash-protection)
  endif()
  if(RVK_X86)
    check_cxx_compiler_flag(-fcf-protection=full RVK_HAVE_CF_PROTECTION)
    if(RVK_HAVE_CF_PROTECTION)
      list(APPEND RVK_HARDEN_FLAGS -fcf-protection=full)
    endif()
  endif()
  target_compile_options(rvk_objects PRIVATE ${RVK_HARDEN_FLAGS})
  if(NOT RVK_BUILD_FUZZERS AND NOT "${CMAKE_CXX_FLAGS}" MATCHES "-fsanitize")
    # Only where the optimiser runs (glibc warns and ignores it at -O0); replaces any default.
    target_compile_options(rvk_objects PRIVATE
      $<$<NOT:$<CONFIG:Debug>>:-U_FORTIFY_SOURCE -D_FORTIFY_SOURCE=2>)
  endif()
endif()
set_target_properties(rvk_objects PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  C_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
if(TARGET Eigen3::Eigen)
  target_link_libraries(rvk_objects PRIVATE Eigen3::Eigen)
endif()

add_library(rvk SHARED $<TARGET_OBJECTS:rvk_objects>)
target_include_directories(rvk PUBLIC
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
  "$<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>"
  "$<INSTALL_INTERFACE:include>")
target_link_libraries(rvk PRIVATE Threads::Threads)
set_target_properties(rvk PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${RVK_ABI_VERSION}
  LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/rvk.map")
# Belt and braces beside -fvisibility=hidden: the version script exports rvk_* and nothing else.
target_link_options(rvk PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/rvk.map")
if(NOT RVK_BUILD_FUZZERS)
  # (clang's sanitizer runtimes are resolved by the executable, so not in fuzz builds)
  target_link_options(rvk PRIVATE "LINKER:--no-undefined")
endif()
if(RVK_HARDEN)
  target_link_options(rvk PRIVATE "LINKER:-z,relro" "LINKER:-z,now" "LINKER:-z,noexecstack")
endif()

add_library(rvk_static STATIC $<TARGET_OBJECTS:rvk_objects>)
target_include_directories(rvk_static PUBLIC
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
  "$<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>"
  "$<INSTALL_INTERFACE:include>")
target_link_libraries(rvk_static PUBLIC Threads::Threads)
# The archive holds C++ objects: a consumer that links with the C compiler (project(app C))
# needs the C++ runtime and libm too (with a C++ link driver they are there already).
target_link_libraries(rvk_static INTERFACE "$<$<NOT:$<LINK_LANGUAGE:CXX>>:stdc++>" m)
set_target_properties(rvk_static PROPERTIES OUTPUT_NAME rvk)

# For tests and benchmarks that need the internal headers beside the public ABI.
add_library(rvk_internal INTERFACE)
target_include_directories(rvk_internal INTERFACE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(rvk_internal INTERFACE ${RVK_ISA_DEFINES})
target_link_libraries(rvk_internal INTERFACE rvk_static)

# The same names as the installed package, for projects that embed rvk with add_subdirectory.
add_library(rvk::rvk ALIAS rvk)
add_library(rvk::rvk_static ALIAS rvk_static)
