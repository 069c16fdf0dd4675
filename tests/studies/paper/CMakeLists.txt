# The paper study (studies/paper/): the designs as loaded from configs/paper_*.toml (their job
# lists against those of the C++ builders they replaced), the comparison rows,
# the model recipes and cards, the calibration, H4's readings and the tables
# beyond the paper. e2e: the tests that run whole experiments or the built tool
# (the H4 sweeps, the paper design check).
scout_add_test_module(scout_paper_tests E2E_FILTER "H4Sweep.*:PaperTest.ParamsExperimentIsThePapersDesign"
  designs_test.cpp
  models_test.cpp
  h4_readings_test.cpp
)
target_link_libraries(scout_paper_tests PRIVATE scout_studies scout_experiment scout_experiment_learn scout_learn
                                                nlohmann_json::nlohmann_json)
target_compile_definitions(scout_paper_tests PRIVATE SCOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET scout)
  target_compile_definitions(scout_paper_tests PRIVATE SCOUT_EXECUTABLE="$<TARGET_FILE:scout>")
  add_dependencies(scout_paper_tests scout)
endif()

# Designs and tables with H3 models need libtorch for inference.
if(SCOUT_WITH_TORCH)
  target_sources(scout_paper_tests PRIVATE designs_learned_test.cpp beyond_test.cpp h4_test.cpp)
endif()
