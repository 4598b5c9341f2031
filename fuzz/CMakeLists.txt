# libFuzzer harnesses (clang only): one per entry-point family. Configure a separate build with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DRVK_BUILD_FUZZERS=ON
# (scripts/fuzz.sh does that and runs each fuzzer for a bounded time). The library itself is
# compiled with ASan + UBSan and fuzzer coverage in that build.
file(GLOB RVK_FUZZERS CONFIGURE_DEPENDS fuzz_*.cc)
foreach(src ${RVK_FUZZERS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rvk_internal)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  # Crashes found earlier, replayed by ctest in the fuzz build.
  if(IS_DIRECTORY "${PROJECT_SOURCE_DIR}/tests/fuzz_regressions/${name}")
    add_test(NAME regress_${name} COMMAND ${name} -runs=0 "${PROJECT_SOURCE_DIR}/tests/fuzz_regressions/${name}")
  endif()
  # The committed seed corpus must run clean too.
  if(IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}")
    add_test(NAME seeds_${name} COMMAND ${name} -runs=0 "${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}")
  endif()
endforeach()

# Seed writer for the table loaders; ctest checks that the committed seeds are still exactly what
# the library saves (a format change must refresh them: build-fuzz/fuzz/rvk_make_seeds fuzz/seeds).
add_executable(rvk_make_seeds make_seeds.cc)
target_link_libraries(rvk_make_seeds PRIVATE rvk_internal)
add_test(NAME seeds_current COMMAND rvk_make_seeds --check "${CMAKE_CURRENT_SOURCE_DIR}/seeds")
