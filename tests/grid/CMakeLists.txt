scout_add_test_module(scout_grid_tests grid_test.cpp components_test.cpp generators_test.cpp
                      floorplan_generator_test.cpp)
