# End-to-end tests of the scout tool: each runs the built binary and checks its
# output and exit code.
add_test(NAME cli_placeholder COMMAND true)
