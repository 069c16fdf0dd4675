scout_add_test_module(scout_viz_tests image_test.cpp gif_writer_test.cpp episode_frame_test.cpp)
# The tests read files back with the libraries that wrote them.
target_link_libraries(scout_viz_tests PRIVATE scout_viz PNG::PNG GIF::GIF)
