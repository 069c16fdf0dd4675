# The experiment module: configs, jobs, the results store, the runner (with a
# SIGKILL-and-resume test of the built scout tool), statistics and reports.
# e2e: the SIGKILL-and-resume test (it runs the built tool).
scout_add_test_module(scout_experiment_tests E2E_FILTER "KillTest.*"
  config_test.cpp
  statistics_test.cpp
  store_test.cpp
  runner_test.cpp
  job_runner_test.cpp
  report_test.cpp
  kill_test.cpp
  dataset_design_test.cpp
  optimum_cache_test.cpp
  seed_ranges_test.cpp
)
find_package(SQLite3 REQUIRED)
target_link_libraries(scout_experiment_tests PRIVATE scout_experiment scout_experiment_learn SQLite::SQLite3
                                                     nlohmann_json::nlohmann_json)
target_compile_definitions(scout_experiment_tests PRIVATE SCOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET scout)
  target_compile_definitions(scout_experiment_tests PRIVATE SCOUT_EXECUTABLE="$<TARGET_FILE:scout>")
  add_dependencies(scout_experiment_tests scout)
endif()

# Experiments with H3 models need libtorch for inference.
if(SCOUT_WITH_TORCH)
  target_sources(scout_experiment_tests PRIVATE learned_test.cpp)
endif()

# The quick variant of every learned `scout reproduce` target (each well under
# 3 minutes; state-size and horizon build tiny datasets and models). The cache
# is emptied first, so every run exercises dataset generation and training.
if(TARGET scout AND SCOUT_WITH_TORCH)
  set(cache ${CMAKE_CURRENT_BINARY_DIR}/reproduce-cache)
  add_test(NAME scout_reproduce_quick_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${cache})
  set_tests_properties(scout_reproduce_quick_clean PROPERTIES FIXTURES_SETUP reproduce_cache
                       LABELS reproduce)
  # Every quick target goes through one script (reproduce_quick.cmake): exit
  # status first, then the table's rows. ROWS and MAPS: the table's row count
  # and the maps behind each row in --quick.
  foreach(spec gamma1:14:28 state-size:4:28 horizon:4:28 delta:7:28 map-sizes:12:3)
    string(REPLACE ":" ";" spec "${spec}")
    list(GET spec 0 target)
    list(GET spec 1 rows)
    list(GET spec 2 maps)
    add_test(NAME scout_reproduce_quick_${target}
             COMMAND ${CMAKE_COMMAND} -DSCOUT=$<TARGET_FILE:scout> -DCACHE=${cache}
                     -DWHICH=${target} -DROWS=${rows} -DMAPS=${maps}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_quick.cmake)
    set_tests_properties(scout_reproduce_quick_${target} PROPERTIES
                         TIMEOUT 240 FIXTURES_REQUIRED reproduce_cache LABELS reproduce)
  endforeach()
  set_tests_properties(scout_reproduce_quick_state-size PROPERTIES
                       FIXTURES_SETUP reproduce_state_size)
  add_test(NAME scout_reproduce_rebuilds_stale_model
           COMMAND ${CMAKE_COMMAND} -DSCOUT=$<TARGET_FILE:scout> -DCACHE=${cache}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/rebuilds_stale_model.cmake)
  set_tests_properties(scout_reproduce_rebuilds_stale_model PROPERTIES
                       TIMEOUT 180 FIXTURES_REQUIRED "reproduce_cache;reproduce_state_size"
                       LABELS reproduce)
  # Beyond the paper: the tables are parsed, and the exit status counts.
  foreach(target beyond bound)
    add_test(NAME scout_reproduce_quick_${target}
             COMMAND ${CMAKE_COMMAND} -DSCOUT=$<TARGET_FILE:scout> -DCACHE=${cache}
                     -DWHICH=${target} -P ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_quick.cmake)
    set_tests_properties(scout_reproduce_quick_${target} PROPERTIES
                         TIMEOUT 400 FIXTURES_REQUIRED reproduce_cache LABELS reproduce)
  endforeach()
  # The confirmatory rooms run (issue 9): the same.
  add_test(NAME scout_reproduce_quick_rooms-confirmation
           COMMAND ${CMAKE_COMMAND} -DSCOUT=$<TARGET_FILE:scout> -DCACHE=${cache}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/rooms_confirmation_quick.cmake)
  set_tests_properties(scout_reproduce_quick_rooms-confirmation PROPERTIES
                       TIMEOUT 200 FIXTURES_REQUIRED reproduce_cache LABELS reproduce)
  # Floor plans (issue 13): the table is parsed, and the exit status counts.
  add_test(NAME scout_reproduce_quick_floorplans
           COMMAND ${CMAKE_COMMAND} -DSCOUT=$<TARGET_FILE:scout> -DCACHE=${cache}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/floorplans_quick.cmake)
  set_tests_properties(scout_reproduce_quick_floorplans PROPERTIES
                       TIMEOUT 400 FIXTURES_REQUIRED reproduce_cache LABELS reproduce)
endif()

# How far from optimal (issue 24): configs/optimum.toml at 20 x 20, run twice
# (the second run must find every optimum cached). Seconds; with or without
# libtorch (without it, the paper's planner is left out).
if(TARGET scout)
  add_test(NAME scout_reproduce_quick_optimum
           COMMAND ${CMAKE_COMMAND} -DSCOUT=$<TARGET_FILE:scout>
                   -DCONFIG=${PROJECT_SOURCE_DIR}/configs/optimum.toml
                   -DCACHE=${CMAKE_CURRENT_BINARY_DIR}/optimum-quick-cache
                   -DWITH_TORCH=${SCOUT_WITH_TORCH}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/optimum_quick.cmake)
  set_tests_properties(scout_reproduce_quick_optimum PROPERTIES TIMEOUT 120 LABELS reproduce)
endif()

# The shipped dataset design (configs/generalize_train.toml), one map per row.
if(TARGET scout)
  add_test(NAME scout_dataset_design_quick
           COMMAND ${CMAKE_COMMAND} -DSCOUT=$<TARGET_FILE:scout>
                   -DDESIGN=${PROJECT_SOURCE_DIR}/configs/generalize_train.toml
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/dataset-design-quick
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/dataset_design_quick.cmake)
  set_tests_properties(scout_dataset_design_quick PROPERTIES TIMEOUT 600 LABELS e2e)
endif()

# The generality study (issue 23), development maps, 2 maps per cell.
if(TARGET scout AND SCOUT_WITH_TORCH)
  add_test(NAME scout_reproduce_quick_generalize
           COMMAND ${CMAKE_COMMAND} -DSCOUT=$<TARGET_FILE:scout>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/generalize-quick
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/generalize_quick.cmake)
  set_tests_properties(scout_reproduce_quick_generalize PROPERTIES TIMEOUT 600 LABELS reproduce)
endif()
