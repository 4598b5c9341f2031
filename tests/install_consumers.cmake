# cmake --install into a temporary prefix, then the C (pkg-config), C++ (find_package) and
# add_subdirectory consumers in examples/ are built against it and run.
if(NOT CMAKE_CROSSCOMPILING)
add_test(NAME install_and_consumers
  COMMAND ${PROJECT_SOURCE_DIR}/tests/install_consumers.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install_and_consumers PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
endif()
