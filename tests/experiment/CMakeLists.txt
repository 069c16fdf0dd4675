# The experiment module: configs, jobs, the results store, the runner (with a
# SIGKILL-and-resume test of the built scout tool), statistics and reports.
scout_add_test_module(scout_experiment_tests
  config_test.cpp
  statistics_test.cpp
  store_test.cpp
  runner_test.cpp
  report_test.cpp
  kill_test.cpp
)
find_package(SQLite3 REQUIRED)
target_link_libraries(scout_experiment_tests PRIVATE scout_experiment SQLite::SQLite3
                                                     nlohmann_json::nlohmann_json)
target_compile_definitions(scout_experiment_tests PRIVATE SCOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET scout)
  target_compile_definitions(scout_experiment_tests PRIVATE SCOUT_EXECUTABLE="$<TARGET_FILE:scout>")
  add_dependencies(scout_experiment_tests scout)
endif()
