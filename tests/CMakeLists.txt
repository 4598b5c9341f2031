# One GoogleTest binary for every kernel family (tests/*_test.cc), discovered by ctest.
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

file(GLOB RVK_TEST_SOURCES CONFIGURE_DEPENDS *_test.cc)
file(GLOB RVK_TEST_SUPPORT CONFIGURE_DEPENDS support/*.cc)

add_executable(rvk_tests ${RVK_TEST_SOURCES} ${RVK_TEST_SUPPORT})
target_link_libraries(rvk_tests PRIVATE rvk_internal GTest::gtest GTest::gtest_main Threads::Threads)
target_compile_options(rvk_tests PRIVATE -Wall -Wextra)
# Where the shared data lives (../shared beside the checkout); RVK_SHARED_DIR overrides at run time.
target_compile_definitions(rvk_tests PRIVATE
  RVK_DEFAULT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  RVK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(RVK_WITH_ORACLES)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc)
  find_library(LIBYUV_LIBRARY NAMES yuv REQUIRED)
  find_path(LIBYUV_INCLUDE_DIR libyuv.h REQUIRED)
  target_link_libraries(rvk_tests PRIVATE ${OpenCV_LIBS} ${LIBYUV_LIBRARY})
  target_include_directories(rvk_tests PRIVATE ${OpenCV_INCLUDE_DIRS} ${LIBYUV_INCLUDE_DIR})
  target_compile_definitions(rvk_tests PRIVATE RVK_WITH_ORACLES=1)
endif()
if(TARGET Eigen3::Eigen)
  target_link_libraries(rvk_tests PRIVATE Eigen3::Eigen)
endif()
find_package(PNG)
if(PNG_FOUND)
  target_link_libraries(rvk_tests PRIVATE PNG::PNG)
  target_compile_definitions(rvk_tests PRIVATE RVK_WITH_PNG=1)
endif()

include(GoogleTest)
if(CMAKE_CROSSCOMPILING)
  # Emulated runs scale a few heavy parity loops down (see RVK_TEST_EMULATED in the tests).
  target_compile_definitions(rvk_tests PRIVATE RVK_TEST_EMULATED=1)
  # Under qemu-user a deliberately faulting child (death tests) hangs instead of dying, and
  # qemu-aarch64 7.2 hangs in pthread_create on this kind of host, so emulated tests never ask
  # the library for threads (tests/support/isa.h: test_threads). Left out here, run natively:
  # the HCL restatement sweeps over all 2^24 YUV triples and cells (test-side long double and
  # host-independent portable integer code; the NEON build is compared with portable cell by
  # cell by HclBuildParity, and applied to the real frames by HclApply.GoldenRealFrames), and
  # the ball-table suites that compare the generator with the test's double-precision reference
  # generator over large grids (the generator has no NEON path; its lookup, format, check and
  # render suites run here).
  gtest_discover_tests(rvk_tests DISCOVERY_TIMEOUT 120
    TEST_FILTER "-*DeathTest*:HclExhaustive.*:*HclBuildExhaustive.*:*BallTableProcedural*:*BallTableTexture*"
    PROPERTIES TIMEOUT 900)
else()
  gtest_discover_tests(rvk_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

# Extra test scripts (Python, header checks, emulated CPUs) register themselves here.
file(GLOB RVK_TEST_CMAKE CONFIGURE_DEPENDS *.cmake)
foreach(f ${RVK_TEST_CMAKE})
  include(${f})
endforeach()
