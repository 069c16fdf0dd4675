scout_add_test_module(scout_planner_tests planner_registry_test.cpp planner_config_json_test.cpp
                      explore_lite_test.cpp nearest_frontier_test.cpp)
