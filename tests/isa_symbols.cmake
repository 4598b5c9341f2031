# ODR guard (scripts/check_isa_symbols.sh): no inline function, template instantiation or inline
# variable may be defined both in an ISA object of rvk_objects (kernels/{ssse3,avx2,avx512,neon})
# and in a baseline or another ISA's object: the linker keeps one copy, possibly the AVX2 one.
# isa_symbols_selftest shows the check catches a planted `inline` function and std::vector
# instantiation. tests/isa_symbols_known.txt: collisions reported but not failed on (empty).
find_program(RVK_SYM_NM NAMES ${CMAKE_NM} nm)
find_program(RVK_SYM_READELF NAMES ${CMAKE_READELF} readelf)
find_program(RVK_SYM_BASH NAMES bash)
if(RVK_SYM_NM AND RVK_SYM_READELF AND RVK_SYM_BASH AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/rvk_objects_$<CONFIG>.list"
       CONTENT "$<JOIN:$<TARGET_OBJECTS:rvk_objects>,\n>\n")
  add_test(NAME isa_symbols
    COMMAND ${RVK_SYM_BASH} "${PROJECT_SOURCE_DIR}/scripts/check_isa_symbols.sh"
            --nm ${RVK_SYM_NM} --readelf ${RVK_SYM_READELF}
            --known "${PROJECT_SOURCE_DIR}/tests/isa_symbols_known.txt"
            "@${CMAKE_CURRENT_BINARY_DIR}/rvk_objects_$<CONFIG>.list")
  add_test(NAME isa_symbols_selftest
    COMMAND ${RVK_SYM_BASH} "${PROJECT_SOURCE_DIR}/tests/isa_symbols_selftest.sh"
            ${CMAKE_CXX_COMPILER} ${RVK_SYM_NM} ${RVK_SYM_READELF} "${PROJECT_SOURCE_DIR}")
  set_tests_properties(isa_symbols isa_symbols_selftest PROPERTIES LABELS "lint" TIMEOUT 300)
endif()
