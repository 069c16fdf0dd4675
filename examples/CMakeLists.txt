# A program that embeds the planner, as a user's project would (it links
# scout::core only). Run by CTest so the example cannot rot.
add_executable(scout_embed_example embed_planner.cpp)
target_link_libraries(scout_embed_example PRIVATE scout::core)
if(SCOUT_BUILD_TESTS)
  add_test(NAME example_embed_planner COMMAND scout_embed_example)
  # The example exits 1 unless coverage completes; no output regex (CTest would
  # then ignore the exit status).
  set_tests_properties(example_embed_planner PROPERTIES LABELS e2e)
endif()
