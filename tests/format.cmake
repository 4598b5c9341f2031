# ctest test `format`: every tracked C/C++ file is as clang-format 14 formats it with the committed
# .clang-format (scripts/check_format.sh; fix with scripts/check_format.sh --fix). Skipped (exit
# 77) without clang-format 14. Not in cross builds: the sources are the same as the host's.
find_program(RVK_FORMAT_BASH NAMES bash)
if(RVK_FORMAT_BASH AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME format
    COMMAND ${RVK_FORMAT_BASH} "${PROJECT_SOURCE_DIR}/scripts/check_format.sh" "${PROJECT_SOURCE_DIR}")
  set_tests_properties(format PROPERTIES SKIP_RETURN_CODE 77 LABELS "lint" TIMEOUT 300)
endif()
