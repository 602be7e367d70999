cmake_minimum_required(VERSION 3.25)
project(periodmatrix VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS ON) # gnu++20: float128 needs it
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(PM_BUILD_TESTS "Build the test suite" ON)
option(PM_BUILD_BENCH "Build the benchmarks" ON)
option(PM_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
  set(PM_HAVE_CHOLMOD ON)
  find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig)
endif()
find_path(ARB_INCLUDE_DIR arb.h REQUIRED)  # Debian libflint-arb-dev: the ball arithmetic of --certify
find_library(ARB_LIBRARY NAMES flint-arb arb REQUIRED)
find_library(FLINT_LIBRARY flint REQUIRED)

include(cmake/Modules.cmake)

# Modules, in pipeline order. Each is lib/<name>/*.cpp as the static library pm_<name>.
pm_module(core)
pm_module(mesh      DEPS core)
pm_module(homology  DEPS core)
pm_module(topology  DEPS core homology)
pm_module(solve     DEPS core)
pm_module(forms     DEPS core solve)
pm_module(reduce    DEPS core solve homology)
pm_module(period    DEPS core solve forms reduce)
pm_module(generate  DEPS core mesh)
pm_module(doubling  DEPS core homology topology)
pm_module(pipeline  DEPS core mesh homology topology solve forms period reduce generate doubling)
pm_module(extrapolate DEPS core solve reduce)
pm_module(api       DEPS core mesh homology topology solve forms period reduce generate doubling pipeline)
pm_module(json      DEPS api reduce extrapolate)  # nlohmann-json3-dev, private to json.cpp
pm_module(study     DEPS api extrapolate generate reduce)

target_link_libraries(pm_core PUBLIC Eigen3::Eigen Boost::headers PkgConfig::MPFR PkgConfig::GMP quadmath)
if(PM_HAVE_CHOLMOD)
  # Carried by pm_core so every module sees one consistent PM_HAVE_CHOLMOD.
  target_include_directories(pm_core PUBLIC ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(pm_core PUBLIC ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
  target_compile_definitions(pm_core PUBLIC PM_HAVE_CHOLMOD=1)
endif()

# Arb is private to solve/certify.cpp (no installed header includes it); pm_solve is static, so the
# export still lists the two libraries in its INTERFACE_LINK_LIBRARIES for consumers to link.
target_include_directories(pm_solve PRIVATE ${ARB_INCLUDE_DIR})
target_link_libraries(pm_solve PRIVATE ${ARB_LIBRARY} ${FLINT_LIBRARY})
# Double-double error-free transformations must not be fused into fma by the compiler.
set_source_files_properties(lib/solve/residual.cpp lib/solve/refine_solver.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

# The aggregate library other projects link: periodmatrix::periodmatrix
add_library(periodmatrix INTERFACE)
target_link_libraries(periodmatrix INTERFACE ${PM_MODULE_TARGETS})
add_library(periodmatrix::periodmatrix ALIAS periodmatrix)

# CLI
file(GLOB PM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/*.cpp)
if(PM_APP_SOURCES)
  add_executable(periodmatrix_cli ${PM_APP_SOURCES})
  set_target_properties(periodmatrix_cli PROPERTIES OUTPUT_NAME periodmatrix)
  target_link_libraries(periodmatrix_cli PRIVATE periodmatrix)
  # The CLI carries MPFR and GMP statically (the same Debian version as the shared libraries): an
  # MPFR call then needs no PLT jump and no global-dynamic TLS lookup of MPFR's flags, -7 % CPU at
  # 256 bits (bench/RESULTS.md, session 5). Whole archives, so that every MPFR/GMP symbol (those
  # FLINT/Arb call as well) resolves to this one copy. PM_STATIC_MPFR=OFF links them shared.
  option(PM_STATIC_MPFR "link the periodmatrix CLI against libmpfr.a and libgmp.a when they exist" ON)
  find_library(PM_MPFR_ARCHIVE NAMES libmpfr.a)
  find_library(PM_GMP_ARCHIVE NAMES libgmp.a)
  if(PM_STATIC_MPFR AND PM_MPFR_ARCHIVE AND PM_GMP_ARCHIVE)
    target_link_libraries(periodmatrix_cli PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${PM_MPFR_ARCHIVE},${PM_GMP_ARCHIVE}>")
  endif()
  install(TARGETS periodmatrix_cli RUNTIME DESTINATION bin)
endif()

if(PM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PM_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)  # clang + libFuzzer: tests/fuzz/README.md
endif()
if(PM_BUILD_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

add_subdirectory(python) # the Python package (PM_BUILD_PYTHON, on when pybind11 is found)
include(cmake/Install.cmake)
