# One test executable per module keeps link time low on two cores; one test file
# per unit inside it. SCOUT_DATA_DIR points at the shared public data.
#
# Every CTest test has one of three labels (docs/testing.md):
#   unit       fast, in-process tests of one unit (`make check`, the sanitizer tiers)
#   e2e        the built tool end to end, and long pipelines (training, whole benchmarks)
#   reproduce  the quick variants of `scout reproduce`
get_filename_component(SCOUT_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

# scout_add_test_module(NAME [LABEL unit|e2e] [E2E_FILTER gtest-filter] SOURCES...):
# the module's tests get LABEL (default unit); those matching E2E_FILTER
# (a gtest filter such as "KillTest.*:Train.*") get e2e instead.
function(scout_add_test_module name)
  cmake_parse_arguments(ARG "" "LABEL;E2E_FILTER" "" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE scout_core scout_io scout_warnings GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE SCOUT_DATA_DIR="${SCOUT_DATA_DIR}"
                                             SCOUT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(ARG_E2E_FILTER)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${ARG_E2E_FILTER}"
                         PROPERTIES LABELS ${ARG_LABEL})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${ARG_E2E_FILTER}"
                         PROPERTIES LABELS e2e)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${ARG_LABEL})
  endif()
  set_property(GLOBAL APPEND PROPERTY SCOUT_${ARG_LABEL}_TEST_TARGETS ${name})
endfunction()

add_subdirectory(core)
add_subdirectory(grid)
add_subdirectory(world)
add_subdirectory(io)
add_subdirectory(search)
add_subdirectory(frontier)
add_subdirectory(heuristic)
add_subdirectory(planner)
add_subdirectory(episode)
add_subdirectory(optimum)
add_subdirectory(rollout)
add_subdirectory(viz)
add_subdirectory(viewer)
add_subdirectory(cli)
add_subdirectory(experiment)
add_subdirectory(studies)
add_subdirectory(learn)
add_subdirectory(fuzz)
add_subdirectory(install)

# `make check` and the sanitizer tiers build only the executables with unit tests.
get_property(unit_targets GLOBAL PROPERTY SCOUT_unit_TEST_TARGETS)
add_custom_target(unit_tests DEPENDS ${unit_targets})
