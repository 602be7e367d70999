find_package(doctest REQUIRED)
include(doctest)
add_library(pm_doctest_main STATIC main.cpp)
target_link_libraries(pm_doctest_main PUBLIC doctest::doctest)

# The test data root: ../shared next to the checkout, when present (tests skip cleanly without it).
get_filename_component(PM_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared ABSOLUTE)

# tests/<module>/*.cpp -> test_<module>, linked against pm_<module>.
file(GLOB test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND NOT dir STREQUAL "fuzz" AND NOT dir STREQUAL "data")
    file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
    if(srcs)
      add_executable(test_${dir} ${srcs})
      # A module's tests link only that module (and what it depends on), so a module under
      # construction elsewhere never breaks them; other test folders link everything.
      if(TARGET pm_${dir})
        target_link_libraries(test_${dir} PRIVATE pm_${dir} pm_doctest_main)
      else()
        target_link_libraries(test_${dir} PRIVATE periodmatrix pm_doctest_main)
      endif()
      target_compile_definitions(test_${dir} PRIVATE
        PM_SHARED_DIR="${PM_SHARED_DIR}" PM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
        PM_CLI_PATH="$<TARGET_FILE_DIR:test_${dir}>/periodmatrix")
      doctest_discover_tests(test_${dir} TEST_PREFIX "${dir}: " ADD_LABELS 1)
    endif()
  endif()
endforeach()

# The API's tests also check its JSON edge.
if(TARGET test_api)
  target_link_libraries(test_api PRIVATE pm_json)
endif()
if(TARGET test_reduce)
  target_link_libraries(test_reduce PRIVATE pm_json)  # the reference curves are read through lib/json
endif()

# CLI-level tests (scripts that exercise the built binary end to end).
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(t ${cli_tests})
  get_filename_component(n ${t} NAME_WE)
  add_test(NAME "cli: ${n}" COMMAND bash ${t} $<TARGET_FILE:periodmatrix_cli> ${PM_SHARED_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/data)
  set_tests_properties("cli: ${n}" PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
