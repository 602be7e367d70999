# Benchmarks: bench/*.cpp -> bench_<name>, linked against the whole library. They are run by hand
# (see bench/RESULTS.md), never as timed tests.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
get_filename_component(PM_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared ABSOLUTE)
foreach(src ${bench_srcs})
  get_filename_component(n ${src} NAME_WE)
  add_executable(bench_${n} ${src})
  target_link_libraries(bench_${n} PRIVATE periodmatrix)
  target_compile_definitions(bench_${n} PRIVATE PM_SHARED_DIR="${PM_SHARED_DIR}")
  set_target_properties(bench_${n} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
