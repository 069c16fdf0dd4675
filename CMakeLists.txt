cmake_minimum_required(VERSION 3.25)
project(scout VERSION 0.1.0 LANGUAGES CXX)

# Tests, benchmarks and examples build by default only when scout is the top-level
# project, not when another project pulls it in with add_subdirectory().
option(SCOUT_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(SCOUT_BUILD_BENCHMARKS "Build the Google Benchmark targets" ${PROJECT_IS_TOP_LEVEL})
option(SCOUT_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(SCOUT_BUILD_CLI "Build the scout command-line tool" ON)
option(SCOUT_BUILD_PYTHON "Build the Python package (pybind11, /usr/bin/python3)" ON)
option(SCOUT_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only; see make fuzz)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(SCOUT_CCACHE ccache)
if(SCOUT_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SCOUT_CCACHE})
endif()

add_library(scout_warnings INTERFACE)
target_compile_options(scout_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Werror
  # GCC 12 reports false -Wrestrict positives inside std::string concatenation
  # (GCC bug 105329), so that one warning is off for GCC.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

include(GNUInstallDirs)

# Shipped files (configs/, models/, scripts/) are found at run time in
# <dir>/${SCOUT_SHARE_SUBDIR} above the executable or in $SCOUT_SHARE_DIR
# (core/data_dir.hpp); no source-tree path is compiled into a library. The
# build tree gets share/scout with links to the source folders, so the tool
# and the tests run from it as they would from an install.
set(SCOUT_SHARE_SUBDIR "${CMAKE_INSTALL_DATADIR}/scout")
if(IS_ABSOLUTE "${SCOUT_SHARE_SUBDIR}")
  message(FATAL_ERROR "CMAKE_INSTALL_DATADIR must be relative to the prefix (got ${CMAKE_INSTALL_DATADIR})")
endif()
set(SCOUT_SHIPPED_DIRS configs models scripts)
file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}/${SCOUT_SHARE_SUBDIR}")
foreach(dir IN LISTS SCOUT_SHIPPED_DIRS)
  file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${dir}" "${PROJECT_BINARY_DIR}/${SCOUT_SHARE_SUBDIR}/${dir}"
       SYMBOLIC)
endforeach()

# The version, from project(VERSION), for the headers and the results store.
configure_file(cmake/version.hpp.in "${PROJECT_BINARY_DIR}/include/scout/core/version.hpp" @ONLY)

# --- scout::core: grid, world, search. No heavy dependencies. ---------------------
find_package(Threads REQUIRED)
add_library(scout_core
  src/core/random.cpp
  src/core/worker_pool.cpp
  src/core/seed_rules.cpp
  src/core/data_split.cpp
  src/core/data_dir.cpp
  src/grid/components.cpp
  src/grid/start_cell.cpp
  src/grid/random_rectangles.cpp
  src/grid/rooms_generator.cpp
  src/grid/maze_generator.cpp
  src/grid/floorplan_generator.cpp
  src/grid/map_generator.cpp
  src/grid/resample.cpp
  src/world/sensor.cpp
  src/world/belief.cpp
  src/world/coverage.cpp
  src/search/path.cpp
  src/search/passability.cpp
  src/search/astar.cpp
  src/search/multi_goal.cpp
  src/search/nearest_goal.cpp
  src/search/scenario.cpp
  src/frontier/frontier.cpp
  src/frontier/sampling.cpp
  src/frontier/frontier_tracker.cpp
  src/frontier/frontier_clusters.cpp
  src/heuristic/belief_passability.cpp
  src/heuristic/evaluator.cpp
  src/heuristic/occluded_sweep.cpp
  src/heuristic/pocket_filter.cpp
  src/planner/frontier_planner.cpp
  src/planner/nearest_frontier.cpp
  src/planner/explore_lite.cpp
  src/planner/planner_registry.cpp
  src/episode/episode.cpp
  src/episode/replay.cpp
  src/episode/exploration.cpp
  src/episode/stepper.cpp
  src/rollout/rollout.cpp
  src/rollout/clairvoyant_planner.cpp
  src/rollout/rollout_planner.cpp
  src/rollout/planner_factory.cpp
)
add_library(scout::core ALIAS scout_core)
target_include_directories(scout_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_source_files_properties(src/core/data_dir.cpp PROPERTIES
  COMPILE_DEFINITIONS "SCOUT_SHARE_SUBDIR=\"${SCOUT_SHARE_SUBDIR}\"")
target_compile_features(scout_core PUBLIC cxx_std_20)
# The worker pool (core/worker_pool.hpp) starts threads.
target_link_libraries(scout_core PUBLIC Threads::Threads PRIVATE $<BUILD_INTERFACE:scout_warnings>)

# --- scout::io: map file formats (libpng, yaml-cpp). -------------------------------
find_package(PNG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(scout_io
  src/io/map_file.cpp
  src/io/movingai_map.cpp
  src/io/ros_map.cpp
  src/io/dungeon_map.cpp
  src/io/grey_image.cpp
  src/io/png_codec.cpp
  src/io/houseexpo_map.cpp
  src/io/map_convert.cpp
)
add_library(scout::io ALIAS scout_io)
target_link_libraries(scout_io PUBLIC scout_core PRIVATE $<BUILD_INTERFACE:scout_warnings> PNG::PNG yaml-cpp
                      nlohmann_json::nlohmann_json)

# --- scout::viz: pictures and animations (PNG through scout::io's codec, giflib). ----
find_package(GIF REQUIRED)
add_library(scout_viz
  src/viz/image.cpp
  src/viz/font.cpp
  src/viz/gif_writer.cpp
  src/viz/episode_frame.cpp
)
add_library(scout::viz ALIAS scout_viz)
target_link_libraries(scout_viz PUBLIC scout_core PRIVATE $<BUILD_INTERFACE:scout_warnings> scout_io GIF::GIF)

# --- scout::optimum: how far from optimal (issue 24). The bracket LB <= OPT <= UB
# of the offline coverage walk on the true map and the exact search on small
# maps; above grid, world, search and the episode's scan, below planners and
# experiments. GLPK (Debian's libglpk-dev) solves its one LP. -------------------------
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
add_library(scout_optimum
  src/optimum/coverage_problem.cpp
  src/optimum/walk_replay.cpp
  src/optimum/upper_bound.cpp
  src/optimum/lp_bound.cpp
  src/optimum/lower_bound.cpp
  src/optimum/exact_search.cpp
  src/optimum/optimum.cpp
)
add_library(scout::optimum ALIAS scout_optimum)
target_include_directories(scout_optimum SYSTEM PRIVATE ${GLPK_INCLUDE_DIR})
target_link_libraries(scout_optimum PUBLIC scout_core PRIVATE $<BUILD_INTERFACE:scout_warnings> ${GLPK_LIBRARY})

# --- scout::experiment: configs, runner, results store, statistics, reports. It
# loads no model (experiment/model_files.hpp), so it needs no libtorch;
# scout::experiment_learn (below scout::learn) checks and loads models. --------
find_package(SQLite3 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(scout_experiment
  src/experiment/config.cpp
  src/experiment/model_files.cpp
  src/experiment/jobs.cpp
  src/experiment/sqlite.cpp
  src/experiment/store.cpp
  src/experiment/progress.cpp
  src/experiment/job_runner.cpp
  src/experiment/run_session.cpp
  src/experiment/runner.cpp
  src/experiment/merge.cpp
  src/experiment/slurm.cpp
  src/experiment/statistics.cpp
  src/experiment/report.cpp
  src/experiment/report_replays.cpp
  src/experiment/dataset_design.cpp
  src/experiment/seed_ranges.cpp
  src/experiment/optimum_cache.cpp
)
add_library(scout::experiment ALIAS scout_experiment)
target_link_libraries(scout_experiment PUBLIC scout_core scout_io scout_learn_core scout_optimum
                      PRIVATE $<BUILD_INTERFACE:scout_warnings> SQLite::SQLite3
                              tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json Threads::Threads)

# --- scout::learn: the learned H3. scout_learn_core (oracle, states, datasets)
# needs no libtorch; scout_learn (the CNN: training, inference) keeps every
# libtorch header inside its own two translation units (pooled_cnn.cpp, the
# planner's forward pass of the pooled network, includes none). ---------------------------
option(SCOUT_WITH_TORCH "Build H3 training and inference with libtorch" ON)
add_library(scout_learn_core
  src/learn/state.cpp
  src/learn/pooled_state.cpp
  src/learn/oracle.cpp
  src/learn/oracle_reference.cpp
  src/learn/npy.cpp
  src/learn/dataset.cpp
  src/learn/cost_to_go_features.cpp
  src/learn/cost_to_go_model.cpp
)
add_library(scout::learn_core ALIAS scout_learn_core)
target_link_libraries(scout_learn_core PUBLIC scout_core scout_io
                      PRIVATE $<BUILD_INTERFACE:scout_warnings> nlohmann_json::nlohmann_json Threads::Threads)
if(SCOUT_WITH_TORCH)
  find_package(Torch REQUIRED)
  add_library(scout_learn src/learn/torch_model.cpp src/learn/torch_train.cpp src/learn/model_card.cpp
                          src/learn/pooled_cnn.cpp)
  # libtorch's headers are imported as system headers (its warnings are not ours).
  target_link_libraries(scout_learn PUBLIC scout_learn_core
                        PRIVATE $<BUILD_INTERFACE:scout_warnings> torch nlohmann_json::nlohmann_json)
else()
  add_library(scout_learn src/learn/torch_stub.cpp src/learn/model_card.cpp)
  target_link_libraries(scout_learn PUBLIC scout_learn_core
                        PRIVATE $<BUILD_INTERFACE:scout_warnings> nlohmann_json::nlohmann_json)
endif()
add_library(scout::learn ALIAS scout_learn)

# --- scout::experiment_learn: the model files of scout::learn for experiments
# (experiment/learn_model_files.hpp). ------------------------------------------------
add_library(scout_experiment_learn src/experiment/learn_model_files.cpp)
add_library(scout::experiment_learn ALIAS scout_experiment_learn)
target_link_libraries(scout_experiment_learn PUBLIC scout_experiment scout_learn
                      PRIVATE $<BUILD_INTERFACE:scout_warnings>)

# --- scout_studies (studies/): the research done with the engine, out of the
# library and never installed: the paper's reproduction (its designs,
# published numbers, side-by-side tables, the calibration, the H3 models of its
# sweeps, H4's readings, the experiments beyond it), the floor-plan, generalize
# and optimum studies, and `scout reproduce`'s tables. ------------------------
add_subdirectory(studies)

# --- scout::viewer: replay.html, the browser replay of episodes and their
# decisions (cmake/viewer.cmake builds and embeds the script of web/). -------------
include(cmake/viewer.cmake)
add_library(scout_viewer
  src/viewer/decision_record.cpp
  src/viewer/replay_document.cpp
  ${SCOUT_VIEWER_CPP}
)
add_library(scout::viewer ALIAS scout_viewer)
find_package(ZLIB REQUIRED)
target_link_libraries(scout_viewer PUBLIC scout_core scout_io nlohmann_json::nlohmann_json
                      PRIVATE $<BUILD_INTERFACE:scout_warnings> ZLIB::ZLIB)

# --- scout::run: what `scout run` does with its parameters (validation, the H3
# model rule, summary.json, pictures), shared by the CLI and the Python package. ----
add_library(scout_run
  src/run/map_request.cpp
  src/run/run_map.cpp
  src/run/run_params.cpp
  src/run/episode_output.cpp
)
add_library(scout::run ALIAS scout_run)
target_link_libraries(scout_run PUBLIC scout_core scout_io scout_viz scout_viewer scout_learn nlohmann_json::nlohmann_json
                      PRIVATE $<BUILD_INTERFACE:scout_warnings> scout_experiment)

# Static libraries linked into the Python extension (a shared object) must be
# position-independent code.
set_target_properties(scout_core scout_io scout_viz scout_viewer scout_optimum scout_experiment scout_learn_core
                      scout_learn scout_run scout_studies scout_experiment_learn PROPERTIES POSITION_INDEPENDENT_CODE ON)

# --- the scout command-line tool. ---------------------------------------------------
if(SCOUT_BUILD_CLI)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json REQUIRED)
  add_executable(scout
    apps/scout/main.cpp
    apps/scout/map_options.cpp
    apps/scout/map_command.cpp
    apps/scout/run_command.cpp
    apps/scout/path_command.cpp
    apps/scout/experiment_command.cpp
    apps/scout/experiment_slurm.cpp
    studies/reproduce/reproduce_command.cpp
    studies/reproduce/reproduce_h4.cpp
    apps/scout/dataset_command.cpp
    apps/scout/train_command.cpp
    apps/scout/world_options.cpp
    apps/scout/optimum_command.cpp
    apps/scout/view_command.cpp
    apps/scout/experiment_replay.cpp
  )
  # The reproduce command (studies/reproduce/) includes the tool's own headers.
  target_include_directories(scout PRIVATE apps/scout)
  target_link_libraries(scout PRIVATE scout_core scout_io scout_viz scout_optimum scout_experiment scout_experiment_learn scout_learn scout_run scout_viewer scout_studies scout_warnings CLI11::CLI11
                                      nlohmann_json::nlohmann_json)
endif()

if(SCOUT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(SCOUT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(SCOUT_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(SCOUT_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(SCOUT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

set_target_properties(scout_core PROPERTIES EXPORT_NAME core)
set_target_properties(scout_io PROPERTIES EXPORT_NAME io)
set_target_properties(scout_viz PROPERTIES EXPORT_NAME viz)
# `cmake --install` installs what find_package(scout) exports (scout::core,
# scout::io, scout::viz with their headers), the tool, and the shipped files
# the tool finds at <prefix>/${SCOUT_SHARE_SUBDIR}.
install(TARGETS scout_core scout_io scout_viz EXPORT scoutTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(module core grid world search frontier heuristic planner episode rollout io viz)
  install(DIRECTORY include/scout/${module} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/scout)
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/include/scout/core/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/scout/core)
if(SCOUT_BUILD_CLI)
  install(TARGETS scout RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
foreach(dir IN LISTS SCOUT_SHIPPED_DIRS)
  install(DIRECTORY ${dir} DESTINATION ${SCOUT_SHARE_SUBDIR} USE_SOURCE_PERMISSIONS)
endforeach()
install(EXPORT scoutTargets NAMESPACE scout:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/scout)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/scoutConfig.cmake.in
  ${PROJECT_BINARY_DIR}/scoutConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/scout)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/scoutConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/scoutConfig.cmake ${PROJECT_BINARY_DIR}/scoutConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/scout)
