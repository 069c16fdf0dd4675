# The learned H3 in two executables: the core (oracle, states, datasets) needs
# no libtorch, so it builds and runs without it.
scout_add_test_module(scout_learn_core_tests oracle_test.cpp state_test.cpp pooled_state_test.cpp
                      npy_test.cpp dataset_test.cpp cost_to_go_test.cpp cost_to_go_dataset_test.cpp
                      dataset_files_test.cpp)
target_link_libraries(scout_learn_core_tests PRIVATE scout_learn_core nlohmann_json::nlohmann_json)
target_compile_definitions(scout_learn_core_tests PRIVATE SCOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(SCOUT_WITH_TORCH)
  # Training and inference; no libtorch header here (only scout's API), so
  # these compile fast too. The TorchScript fixture comes from
  # scripts/make_torchscript_fixture.py.
  # Training runs the real pipeline (dataset, epochs): e2e.
  scout_add_test_module(scout_learn_tests E2E_FILTER "Train.*" model_test.cpp train_test.cpp)
  target_link_libraries(scout_learn_tests PRIVATE scout_learn nlohmann_json::nlohmann_json)
  target_compile_definitions(scout_learn_tests PRIVATE
    SCOUT_LEARN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
endif()
