# The studies (studies/): the paper's reproduction in paper/, and the
# generalize study's tables here.
add_subdirectory(paper)

scout_add_test_module(scout_studies_tests
  generalize_test.cpp
  seed_ranges_test.cpp
)
target_link_libraries(scout_studies_tests PRIVATE scout_studies scout_experiment)
target_link_libraries(scout_studies_tests PRIVATE scout_experiment_learn)
target_compile_definitions(scout_studies_tests PRIVATE SCOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
