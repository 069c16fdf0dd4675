scout_add_test_module(scout_io_tests map_file_test.cpp movingai_map_test.cpp grey_image_test.cpp
                       ros_map_test.cpp png_codec_test.cpp)
