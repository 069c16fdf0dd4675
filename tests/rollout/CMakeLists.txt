scout_add_test_module(scout_rollout_tests rollout_test.cpp clairvoyant_planner_test.cpp
                      rollout_planner_test.cpp)
