# A project outside scout's tree that uses an installed scout through
# find_package, as a user's project would (tests/install/install_test.cmake).
cmake_minimum_required(VERSION 3.25)
project(scout_consumer LANGUAGES CXX)
find_package(scout 0.1 REQUIRED)
add_executable(scout_consumer main.cpp)
target_link_libraries(scout_consumer PRIVATE scout::core scout::io scout::viz)
