scout_add_test_module(scout_search_tests
  astar_test.cpp
  multi_goal_test.cpp
  passability_test.cpp
  scenario_test.cpp
  movingai_test.cpp
)
