# The libFuzzer target over every mesh reader (PM_BUILD_FUZZ=ON; scripts/setup installs clang and
# libclang-rt-14-dev when PM_BUILD_FUZZ is set). It is compiled by clang directly, whatever the
# project's compiler, because every source it covers must carry the sanitizer instrumentation.
find_program(PM_FUZZ_CXX NAMES clang++-14 clang++ REQUIRED)
file(GLOB pm_fuzz_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lib/mesh/*.cpp ${CMAKE_SOURCE_DIR}/lib/core/*.cpp)
get_target_property(pm_fuzz_eigen Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(pm_fuzz_includes -I${CMAKE_SOURCE_DIR}/lib)
foreach(dir ${pm_fuzz_eigen} ${Boost_INCLUDE_DIRS})
  if(NOT dir STREQUAL "/usr/include")  # -isystem /usr/include breaks the C++ headers' #include_next
    list(APPEND pm_fuzz_includes -isystem ${dir})
  endif()
endforeach()
set(PM_FUZZ_BINARY ${CMAKE_BINARY_DIR}/bin/fuzz_readers)
add_custom_command(
  OUTPUT ${PM_FUZZ_BINARY}
  COMMAND ${PM_FUZZ_CXX} -std=gnu++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
          ${pm_fuzz_includes} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_readers.cpp ${pm_fuzz_sources} -lmpfr -lgmp
          -o ${PM_FUZZ_BINARY}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_readers.cpp ${pm_fuzz_sources}
  COMMENT "Building the libFuzzer target fuzz_readers with ${PM_FUZZ_CXX}"
  VERBATIM)
add_custom_target(fuzz_readers ALL DEPENDS ${PM_FUZZ_BINARY})
if(PM_BUILD_TESTS)
  # Replays the shipped corpus once under ASan + UBSan (no fuzzing).
  add_test(NAME "fuzz: corpus replay" COMMAND ${PM_FUZZ_BINARY} -runs=0 ${CMAKE_SOURCE_DIR}/tests/data/broken/fuzz)
endif()
