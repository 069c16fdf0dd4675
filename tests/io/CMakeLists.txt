scout_add_test_module(scout_io_tests map_file_test.cpp movingai_map_test.cpp grey_image_test.cpp
                       ros_map_test.cpp png_codec_test.cpp houseexpo_map_test.cpp
                       map_convert_test.cpp dungeon_map_test.cpp)
find_package(nlohmann_json REQUIRED)
target_link_libraries(scout_io_tests PRIVATE nlohmann_json::nlohmann_json)
