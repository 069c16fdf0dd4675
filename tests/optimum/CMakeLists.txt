scout_add_test_module(scout_optimum_tests coverage_problem_test.cpp walk_replay_test.cpp
                      exact_search_test.cpp upper_bound_test.cpp lower_bound_test.cpp
                      optimum_test.cpp)
target_link_libraries(scout_optimum_tests PRIVATE scout_optimum)
