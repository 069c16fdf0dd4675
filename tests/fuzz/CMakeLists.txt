# Replays every input the fuzzers found (fuzz/regressions/TARGET/) and every
# seed (fuzz/corpus/TARGET/) through the reader of its fuzz target
# (fuzz/readers.hpp), in the normal build: each must read or throw scout::Error.
scout_add_test_module(scout_fuzz_regression_tests fuzz_regression_test.cpp)
target_link_libraries(scout_fuzz_regression_tests PRIVATE scout_experiment scout_learn)
target_include_directories(scout_fuzz_regression_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
target_compile_definitions(scout_fuzz_regression_tests PRIVATE
  SCOUT_FUZZ_DIR="${PROJECT_SOURCE_DIR}/fuzz")
