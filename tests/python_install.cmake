# ctest test `python_install`: the Python package installed the way a user installs it
# (pip install of bindings/python into a fresh venv, offline: the package's build step builds
# librvk with CMake and ships it) works with no LD_LIBRARY_PATH or RVK_LIBRARY; see
# tests/python_install.sh. Not added when
# cross-compiling (the host interpreter cannot load a foreign librvk) or when the interpreter
# has no venv module (Debian: python3-venv) or no pip (python3-pip).
set(RVK_INSTALL_TEST_PYTHON "/usr/bin/python3" CACHE FILEPATH
    "Python interpreter whose venv + pip the python_install test uses")
if(NOT CMAKE_CROSSCOMPILING AND EXISTS "${PROJECT_SOURCE_DIR}/bindings/python/pyproject.toml")
  execute_process(COMMAND "${RVK_INSTALL_TEST_PYTHON}" -c "import venv, ensurepip, sys, importlib.util as u; sys.exit(not all(u.find_spec(m) for m in ('pip', 'setuptools', 'wheel')))"
                  RESULT_VARIABLE RVK_VENV_MISSING OUTPUT_QUIET ERROR_QUIET)
  if(RVK_VENV_MISSING EQUAL 0)
    set(RVK_INSTALL_TEST_DEMO "")
    if(TARGET rvk-demo)
      set(RVK_INSTALL_TEST_DEMO "$<TARGET_FILE:rvk-demo>")
    endif()
    add_test(NAME python_install
             COMMAND "${PROJECT_SOURCE_DIR}/tests/python_install.sh" "${PROJECT_BINARY_DIR}"
                     "${PROJECT_SOURCE_DIR}" "${RVK_INSTALL_TEST_PYTHON}" "${RVK_INSTALL_TEST_DEMO}")
    set_tests_properties(python_install PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
  else()
    message(STATUS "rvk: ${RVK_INSTALL_TEST_PYTHON} lacks venv/ensurepip/pip/setuptools "
                   "(python3-venv, python3-pip, python3-wheel): ctest test python_install not added")
  endif()
endif()
