# ABI hygiene: the header compiles as strict C99 and as C++17 on its own, and librvk.so exports
# nothing but rvk_* (compared with the committed list tests/abi/exported_symbols.txt).
add_test(NAME header_c99
  COMMAND ${CMAKE_C_COMPILER} -std=c99 -Wall -Wextra -Werror -pedantic -fsyntax-only
          -I${PROJECT_SOURCE_DIR}/include -I${PROJECT_BINARY_DIR}/include -x c ${PROJECT_SOURCE_DIR}/include/rvk/rvk.h)
add_test(NAME header_cxx17
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -Wall -Wextra -Werror -pedantic -fsyntax-only
          -I${PROJECT_SOURCE_DIR}/include -I${PROJECT_BINARY_DIR}/include -x c++ ${PROJECT_SOURCE_DIR}/include/rvk/rvk.h)
add_test(NAME exported_symbols
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIB=$<TARGET_FILE:rvk> -DEXPECTED=${PROJECT_SOURCE_DIR}/tests/abi/exported_symbols.txt
          -DHEADER=${PROJECT_SOURCE_DIR}/include/rvk/rvk.h -P ${PROJECT_SOURCE_DIR}/tests/abi/check_symbols.cmake)
# The C++ layer rvk.hpp compiles on its own under a user's strict flags.
add_test(NAME header_hpp_cxx17
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -Wall -Wextra -Werror -pedantic -Wshadow -Wconversion -fsyntax-only
          -I${PROJECT_SOURCE_DIR}/include -I${PROJECT_BINARY_DIR}/include -x c++ ${PROJECT_SOURCE_DIR}/include/rvk/rvk.hpp)
