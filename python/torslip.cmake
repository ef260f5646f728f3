# The Python module `torslip`: the bindings (python/core/*.cpp, the extension torslip._core) over
# torslip_core and the pure-Python package (python/torslip/*.py), assembled in <build>/python so
# that this one folder on the interpreter's path gives `import torslip`. Included by
# CMakeLists.txt; without pybind11 or Python's headers nothing is built and the rest is unchanged.

# Debian's /usr/bin/python3 unless the configure line names another (-DPython_EXECUTABLE=...).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT pybind11_FOUND)
  message(STATUS "torslip: pybind11 or Python's headers not found: the Python module is not built")
  file(REMOVE ${CMAKE_BINARY_DIR}/python/interpreter.txt)
  return()
endif()
message(STATUS "torslip: the Python module for ${Python_EXECUTABLE} (pybind11 ${pybind11_VERSION})")

set(TORSLIP_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
# The module is a shared object, so the static library it takes in must be position-independent.
set_target_properties(torslip_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
file(GLOB TORSLIP_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/core/*.cpp)
pybind11_add_module(torslip_python_core MODULE NO_EXTRAS ${TORSLIP_BINDING_SOURCES})
target_link_libraries(torslip_python_core PRIVATE torslip_core)
target_compile_options(torslip_python_core PRIVATE ${TORSLIP_WARNINGS})
set_target_properties(torslip_python_core PROPERTIES OUTPUT_NAME _core CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${TORSLIP_PYTHON_DIR}/torslip)

# The pure-Python part, copied beside the extension (an edit is copied again at the next build).
file(GLOB TORSLIP_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/torslip/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/python/torslip/*.yaml)
foreach(f ${TORSLIP_PY_SOURCES})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${TORSLIP_PYTHON_DIR}/torslip/${name} COPYONLY)
endforeach()
# The interpreter it was built for, for scripts/install_python.sh.
file(WRITE ${TORSLIP_PYTHON_DIR}/interpreter.txt "${Python_EXECUTABLE}\n")

# Under the sanitizers the module is built (its warnings checked) but not loaded: Python itself
# is not instrumented, and AddressSanitizer's runtime must come first in the process.
if(TORSLIP_TESTS AND NOT TORSLIP_SANITIZE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/tests)
  add_test(NAME python COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                               ${CMAKE_CURRENT_SOURCE_DIR}/python/tests
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  # About 4.5 min at a load average of 16 on 2 cores (every scene through three entry points and
  # the sweeps' clusters): the timeout leaves room for a busier machine.
  set_tests_properties(python PROPERTIES LABELS unit TIMEOUT 1200
                       ENVIRONMENT "PYTHONPATH=${TORSLIP_PYTHON_DIR};TORSLIP_BINARY=$<TARGET_FILE:torslip>")
endif()
