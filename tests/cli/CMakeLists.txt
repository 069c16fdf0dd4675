# End-to-end tests of the scout tool: each runs the built binary and checks its
# output, its files and its exit code.
scout_add_test_module(scout_cli_tests cli_test.cpp)
target_compile_definitions(scout_cli_tests PRIVATE SCOUT_EXECUTABLE="$<TARGET_FILE:scout>")
add_dependencies(scout_cli_tests scout)
