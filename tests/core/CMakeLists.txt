scout_add_test_module(scout_core_tests random_test.cpp seed_rules_test.cpp worker_pool_test.cpp
                      data_dir_test.cpp data_split_test.cpp)
