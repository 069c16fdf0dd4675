scout_add_test_module(scout_heuristic_tests belief_passability_test.cpp evaluator_test.cpp
                      pocket_filter_test.cpp)
