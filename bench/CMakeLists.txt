add_executable(scout_bench bench_search.cpp)
target_link_libraries(scout_bench PRIVATE scout_core scout_io scout_warnings benchmark::benchmark
                                          benchmark::benchmark_main)
get_filename_component(SCOUT_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
target_compile_definitions(scout_bench PRIVATE SCOUT_DATA_DIR="${SCOUT_DATA_DIR}")

add_executable(scout_bench_planner bench_planner.cpp)
target_link_libraries(scout_bench_planner PRIVATE scout_core scout_warnings benchmark::benchmark
                                                  benchmark::benchmark_main)

add_executable(scout_bench_learn bench_learn.cpp)
target_link_libraries(scout_bench_learn PRIVATE scout_learn scout_core scout_warnings
                                                benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(scout_bench_learn PRIVATE
  SCOUT_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/models/h3_d40_T1.pt")

add_executable(scout_bench_rollout bench_rollout.cpp)
target_link_libraries(scout_bench_rollout PRIVATE scout_learn_core scout_core scout_io scout_warnings
                                                  benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(scout_bench_rollout PRIVATE
  SCOUT_DEFAULT_COST_TO_GO_MODEL="${PROJECT_SOURCE_DIR}/models/cost_to_go.json"
  SCOUT_DATA_DIR="${SCOUT_DATA_DIR}")
