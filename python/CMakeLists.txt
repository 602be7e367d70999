# The Python package `periodmatrix` (pybind11 over the typed API of lib/api). Built into
# build/python/periodmatrix/ (PYTHONPATH=build/python) and installed where /usr/bin/python3 finds
# it (README.md, "Python"). Off when pybind11 or the Python headers are missing.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the package is built for")
set(PYBIND11_FINDPYTHON ON)
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
if(pybind11_FOUND AND Python3_FOUND)
  set(pm_python_default ON)
else()
  set(pm_python_default OFF)
endif()
option(PM_BUILD_PYTHON "Build the Python package periodmatrix (needs pybind11-dev, python3-dev)" ${pm_python_default})
if(NOT PM_BUILD_PYTHON)
  return()
endif()
if(NOT pybind11_FOUND OR NOT Python3_FOUND)
  message(FATAL_ERROR "PM_BUILD_PYTHON needs pybind11-dev and python3-dev (scripts/setup installs them)")
endif()

set(PM_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python/periodmatrix)
pybind11_add_module(periodmatrix_python_core MODULE NO_EXTRAS src/module.cpp)
target_link_libraries(periodmatrix_python_core PRIVATE periodmatrix)
target_compile_options(periodmatrix_python_core PRIVATE -Wall -Wextra)
set_target_properties(periodmatrix_python_core PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${PM_PYTHON_BUILD_DIR})

# The pure-Python part, copied next to the extension on every build.
file(GLOB pm_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/periodmatrix/*.py)
set(pm_python_copied "")
foreach(src ${pm_python_sources})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${PM_PYTHON_BUILD_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${PM_PYTHON_BUILD_DIR}/${name}
    DEPENDS ${src} VERBATIM)
  list(APPEND pm_python_copied ${PM_PYTHON_BUILD_DIR}/${name})
endforeach()
add_custom_target(periodmatrix_python ALL DEPENDS ${pm_python_copied} periodmatrix_python_core)

# Install: /usr -> lib/python3/dist-packages (Debian's own), any other prefix (/usr/local by
# default) -> lib/python3.X/dist-packages, which Debian's python3 searches for /usr/local; for
# another prefix P, PYTHONPATH=P/lib/python3.X/dist-packages.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(pm_python_dir_default lib/python3/dist-packages)
else()
  set(pm_python_dir_default lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
endif()
set(PM_PYTHON_INSTALL_DIR ${pm_python_dir_default} CACHE STRING "Install directory of the Python package, relative to the prefix")
install(TARGETS periodmatrix_python_core LIBRARY DESTINATION ${PM_PYTHON_INSTALL_DIR}/periodmatrix)
install(FILES ${pm_python_sources} DESTINATION ${PM_PYTHON_INSTALL_DIR}/periodmatrix)

# Tests: tests/python/test_*.py, one ctest per file (pytest), run on the build tree's package.
if(PM_BUILD_TESTS)
  get_filename_component(pm_shared_dir ${CMAKE_SOURCE_DIR}/../shared ABSOLUTE)
  file(GLOB pm_python_tests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/python/test_*.py)
  foreach(t ${pm_python_tests})
    get_filename_component(n ${t} NAME_WE)
    add_test(NAME "python: ${n}"
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
      WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties("python: ${n}" PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PM_CLI=$<TARGET_FILE:periodmatrix_cli>;PM_SHARED_DIR=${pm_shared_dir};PM_SOURCE_DIR=${CMAKE_SOURCE_DIR};PM_BUILD_DIR=${CMAKE_BINARY_DIR};OPENBLAS_NUM_THREADS=1"
      TIMEOUT 300)
  endforeach()
endif()
