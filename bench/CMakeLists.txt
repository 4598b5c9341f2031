# Google Benchmark binaries, one per kernel family (bench/*_bench.cc), peers beside.
find_package(benchmark REQUIRED)
file(GLOB RVK_BENCH_SOURCES CONFIGURE_DEPENDS *_bench.cc)
file(GLOB RVK_BENCH_SUPPORT CONFIGURE_DEPENDS support/*.cc)
foreach(src ${RVK_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(rvk_${name} ${src} ${RVK_BENCH_SUPPORT})
  target_link_libraries(rvk_${name} PRIVATE rvk_internal benchmark::benchmark)
  target_compile_definitions(rvk_${name} PRIVATE
    RVK_DEFAULT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    RVK_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}"
    RVK_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
  if(RVK_WITH_ORACLES)
    find_package(OpenCV REQUIRED COMPONENTS core imgproc)
    find_library(LIBYUV_LIBRARY NAMES yuv REQUIRED)
    find_path(LIBYUV_INCLUDE_DIR libyuv.h REQUIRED)
    target_link_libraries(rvk_${name} PRIVATE ${OpenCV_LIBS} ${LIBYUV_LIBRARY})
    target_include_directories(rvk_${name} PRIVATE ${OpenCV_INCLUDE_DIRS} ${LIBYUV_INCLUDE_DIR})
    target_compile_definitions(rvk_${name} PRIVATE RVK_WITH_ORACLES=1)
  endif()
  if(TARGET Eigen3::Eigen)
    target_link_libraries(rvk_${name} PRIVATE Eigen3::Eigen)
  endif()
  # libpng decodes the ball texture for the ball-table benchmark (like the tests).
  find_package(PNG QUIET)
  if(PNG_FOUND)
    target_link_libraries(rvk_${name} PRIVATE PNG::PNG)
    target_compile_definitions(rvk_${name} PRIVATE RVK_WITH_PNG=1)
  endif()
  # Smoke test: the binary starts, states its banner and registers its benchmarks (timings
  # themselves are never tests; bench/run_all.sh runs them).
  if(RVK_BUILD_TESTS)
    add_test(NAME bench_registers_${name} COMMAND rvk_${name} --benchmark_list_tests=true)
    set_tests_properties(bench_registers_${name} PROPERTIES LABELS bench TIMEOUT 120)
  endif()
endforeach()
