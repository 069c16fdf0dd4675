# One test executable per module keeps link time low on two cores; one test file
# per unit inside it. SCOUT_DATA_DIR points at the shared public data.
get_filename_component(SCOUT_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

function(scout_add_test_module name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE scout_core scout_io scout_warnings GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE SCOUT_DATA_DIR="${SCOUT_DATA_DIR}"
                                             SCOUT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(grid)
add_subdirectory(world)
add_subdirectory(io)
add_subdirectory(search)
add_subdirectory(frontier)
add_subdirectory(heuristic)
add_subdirectory(episode)
add_subdirectory(rollout)
add_subdirectory(viz)
add_subdirectory(cli)
add_subdirectory(experiment)
add_subdirectory(learn)
