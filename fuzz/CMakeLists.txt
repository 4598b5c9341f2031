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
endforeach()
