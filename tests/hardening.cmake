# The hardening of librvk.so (kernels/CMakeLists.txt, RVK_HARDEN), read back from the binary by
# tests/abi/check_hardening.cmake: full RELRO and BIND_NOW, the stack protector, a
# non-executable stack, and on x86 CET (the IBT/SHSTK property note, or the endbr64 landing
# pads when the C runtime's crti.o carries no note and the linker must drop it).
if(RVK_HARDEN AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  find_program(RVK_READELF NAMES ${CMAKE_READELF} readelf)
  find_program(RVK_OBJDUMP NAMES ${CMAKE_OBJDUMP} objdump)
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=crti.o
                  OUTPUT_VARIABLE RVK_CRTI OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(RVK_READELF)
    add_test(NAME hardening_flags
      COMMAND ${CMAKE_COMMAND} -DREADELF=${RVK_READELF} -DOBJDUMP=${RVK_OBJDUMP}
              -DLIB=$<TARGET_FILE:rvk> -DCRTI=${RVK_CRTI} -DX86=${RVK_X86}
              -DCET=${RVK_HAVE_CF_PROTECTION} -P ${PROJECT_SOURCE_DIR}/tests/abi/check_hardening.cmake)
  endif()
endif()
