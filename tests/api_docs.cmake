# ctest test `api_docs_current`: docs/API.md is what scripts/gen_api_docs.py makes of
# include/rvk/rvk.h now (regenerated into the build tree and compared; a diff is printed), and
# every RVK_API function has a doc comment, and the "Output buffers" table names every buffer
# an RVK_API function writes. After changing rvk.h: run scripts/gen_api_docs.py
# and commit docs/API.md. Needs only a Python 3 interpreter (standard library).
find_program(RVK_DOCS_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(RVK_DOCS_PYTHON NAMES python3)
if(RVK_DOCS_PYTHON)
  add_test(NAME api_docs_current
           COMMAND "${RVK_DOCS_PYTHON}" "${PROJECT_SOURCE_DIR}/scripts/gen_api_docs.py"
                   --header "${PROJECT_SOURCE_DIR}/include/rvk/rvk.h"
                   --output "${PROJECT_BINARY_DIR}/docs/API.md"
                   --expect "${PROJECT_SOURCE_DIR}/docs/API.md")
  set_tests_properties(api_docs_current PROPERTIES TIMEOUT 60)
else()
  message(STATUS "rvk: no python3: ctest test api_docs_current not added")
endif()

# ctest test `python_api_docs_current`: docs/python-API.md is what scripts/gen_python_docs.py
# makes of the Python package's docstrings now (it imports the package with this build's
# librvk). After changing a docstring: run scripts/gen_python_docs.py and commit the result.
if(RVK_DOCS_PYTHON AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME python_api_docs_current
           COMMAND "${RVK_DOCS_PYTHON}" "${PROJECT_SOURCE_DIR}/scripts/gen_python_docs.py"
                   --output "${PROJECT_BINARY_DIR}/docs/python-API.md"
                   --expect "${PROJECT_SOURCE_DIR}/docs/python-API.md")
  set_tests_properties(python_api_docs_current PROPERTIES TIMEOUT 60
    ENVIRONMENT "RVK_LIBRARY=$<TARGET_FILE:rvk>;PYTHONDONTWRITEBYTECODE=1")
endif()
