# The Python binding's tests (bindings/python/tests, pytest), registered as the ctest test
# `python_tests`. They load the librvk of this build (RVK_LIBRARY) and the package from the
# source tree (PYTHONPATH). Not added when the interpreter lacks pytest.
set(RVK_TEST_PYTHON "/usr/bin/python3" CACHE FILEPATH
    "Python interpreter (with pytest; numpy optional) that runs bindings/python/tests")
set(RVK_PYTHON_TESTS_DIR "${PROJECT_SOURCE_DIR}/bindings/python/tests")
if(EXISTS "${RVK_PYTHON_TESTS_DIR}" AND NOT CMAKE_CROSSCOMPILING)
  execute_process(COMMAND "${RVK_TEST_PYTHON}" -c "import pytest"
                  RESULT_VARIABLE RVK_PYTEST_MISSING OUTPUT_QUIET ERROR_QUIET)
  if(RVK_PYTEST_MISSING EQUAL 0)
    # -p no:cacheprovider and PYTHONDONTWRITEBYTECODE: write nothing into the source tree.
    add_test(NAME python_tests
             COMMAND "${RVK_TEST_PYTHON}" -m pytest -q -p no:cacheprovider -rs "${RVK_PYTHON_TESTS_DIR}")
    set_tests_properties(python_tests PROPERTIES
      ENVIRONMENT "RVK_LIBRARY=$<TARGET_FILE:rvk>;PYTHONPATH=${PROJECT_SOURCE_DIR}/bindings/python;PYTHONDONTWRITEBYTECODE=1"
      TIMEOUT 600)
  else()
    message(STATUS "rvk: ${RVK_TEST_PYTHON} has no pytest: ctest test python_tests not added")
  endif()
endif()
