# libFuzzer targets, one per reader (fuzz/README.md). Built only with clang and
# SCOUT_BUILD_FUZZERS=ON; `make fuzz` configures build-fuzz with
# -fsanitize=fuzzer-no-link,address,undefined for every library, and each target
# here links the fuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SCOUT_BUILD_FUZZERS needs clang (libFuzzer): configure with CXX=clang++")
endif()

function(scout_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE scout_warnings ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_property(GLOBAL APPEND PROPERTY SCOUT_FUZZERS ${name})
endfunction()

scout_add_fuzzer(fuzz_pgm scout_io)
scout_add_fuzzer(fuzz_png scout_io)
scout_add_fuzzer(fuzz_ros_yaml scout_io)
scout_add_fuzzer(fuzz_movingai_map scout_io)
scout_add_fuzzer(fuzz_houseexpo scout_io)
scout_add_fuzzer(fuzz_scen scout_core)
scout_add_fuzzer(fuzz_config scout_experiment scout_io)
scout_add_fuzzer(fuzz_npy scout_learn_core)
scout_add_fuzzer(fuzz_model_card scout_learn)
scout_add_fuzzer(fuzz_cost_to_go_model scout_learn_core)
scout_add_fuzzer(fuzz_results_db scout_experiment)

get_property(fuzzers GLOBAL PROPERTY SCOUT_FUZZERS)
add_custom_target(fuzzers DEPENDS ${fuzzers})
