# The whole-benchmark check (every scenario of the public maps) is e2e.
scout_add_test_module(scout_search_tests E2E_FILTER "MovingAiBenchmarkTest.*"
  astar_test.cpp
  multi_goal_test.cpp
  nearest_goal_test.cpp
  passability_test.cpp
  scenario_test.cpp
  movingai_test.cpp
)
