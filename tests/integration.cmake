# Integration as a new user meets it (issue 15): a configure on a machine with only the
# library's dependencies, scripts/deps.sh waiting for the dpkg lock, venv/ ignored by git.
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME configure_library_only
           COMMAND "${PROJECT_SOURCE_DIR}/tests/configure_minimal.sh" "${PROJECT_SOURCE_DIR}" "${CMAKE_COMMAND}")
  set_tests_properties(configure_library_only PROPERTIES TIMEOUT 300)
  add_test(NAME deps_waits_for_dpkg_lock COMMAND "${PROJECT_SOURCE_DIR}/tests/deps_lock_test.sh" "${PROJECT_SOURCE_DIR}")
  set_tests_properties(deps_waits_for_dpkg_lock PROPERTIES TIMEOUT 60)
  find_program(RVK_GIT git)
  if(RVK_GIT AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
    add_test(NAME gitignore_venv COMMAND "${RVK_GIT}" -C "${PROJECT_SOURCE_DIR}" check-ignore -q venv/bin/python)
  endif()
endif()
add_test(NAME readme_c_example
         COMMAND "${PROJECT_SOURCE_DIR}/tests/readme_examples.sh" "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}"
                 "${CMAKE_C_COMPILER}" "${CMAKE_CXX_COMPILER}")
set_tests_properties(readme_c_example PROPERTIES TIMEOUT 120)
