# End-to-end tests of the scout tool: each runs the built binary and checks its
# output, its files and its exit code.
scout_add_test_module(scout_cli_tests LABEL e2e cli_test.cpp)
target_compile_definitions(scout_cli_tests PRIVATE SCOUT_EXECUTABLE="$<TARGET_FILE:scout>")
add_dependencies(scout_cli_tests scout)

# Every scenario of every public Moving AI map must match its optimal length
# (the gtest suite in tests/search checks a spread of them with both searches;
# these run all of them through the tool, with the multi-goal search).
set(SCOUT_MOVINGAI_DIR "${SCOUT_DATA_DIR}/movingai")
foreach(scen_file
    8room_000.map.scen AR0500SR.map.scen Berlin_0_256.map.scen arena.map.scen lak507d.map.scen
    maze512-32-9.map.scen random512-20-0.map.scen maze-32-32-2-even-1.scen
    random-64-64-20-even-1.scen)
  if(scen_file MATCHES "^(.*)-even-1\\.scen$")
    set(map_file "${CMAKE_MATCH_1}.map")
  else()
    string(REGEX REPLACE "\\.scen$" "" map_file "${scen_file}")
  endif()
  add_test(NAME movingai_all_scenarios_${map_file}
           COMMAND scout path --multi --map ${SCOUT_MOVINGAI_DIR}/${map_file}
                   --scen ${SCOUT_MOVINGAI_DIR}/${scen_file})
  set_tests_properties(movingai_all_scenarios_${map_file} PROPERTIES TIMEOUT 300 LABELS e2e)
endforeach()
