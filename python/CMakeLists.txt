# The Python package `scout`: a pybind11 extension (scout._scout) and the pure
# Python modules beside it. Built against Debian's interpreter, /usr/bin/python3
# (the one whose python3-numpy, python3-torch and python3-pytest the install
# script installs), whatever `python3` comes first on PATH.
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The interpreter the Python package is built for")
find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)

# The package is laid out in the build tree as it is installed:
# build/python/scout/{__init__.py, ..., _scout.*.so}, so that
# PYTHONPATH=build/python imports it.
set(SCOUT_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/scout)
set(SCOUT_PYTHON_FILES
  __init__.py
  __init__.pyi
  _scout.pyi
  env.py
  experiment/__init__.py
  experiment/__main__.py
  distributed.py
  torch_h3.py
  py.typed
)

pybind11_add_module(scout_python MODULE
  src/module.cpp
  src/maps.cpp
  src/episodes.cpp
  src/python_h3.cpp
  src/envs.cpp
  src/experiments.cpp
  src/distributed.cpp
)
set_target_properties(scout_python PROPERTIES
  OUTPUT_NAME _scout
  LIBRARY_OUTPUT_DIRECTORY ${SCOUT_PYTHON_PACKAGE_DIR})
target_link_libraries(scout_python PRIVATE scout_core scout_io scout_viz scout_run scout_learn_core
                                           scout_learn scout_experiment scout_experiment_learn scout_warnings Threads::Threads)

foreach(file IN LISTS SCOUT_PYTHON_FILES)
  configure_file(scout/${file} ${SCOUT_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()

# cmake --install: into the interpreter's site directory under the prefix
# (lib/python3.11/dist-packages for Debian's python3 and prefix /usr/local).
set(SCOUT_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the scout Python package (relative to the prefix)")
install(TARGETS scout_python LIBRARY DESTINATION ${SCOUT_PYTHON_INSTALL_DIR}/scout COMPONENT python)
# Each file into its folder of the package (scout/experiment/__init__.py ...).
foreach(file IN LISTS SCOUT_PYTHON_FILES)
  get_filename_component(subdir ${file} DIRECTORY)
  install(FILES scout/${file} DESTINATION ${SCOUT_PYTHON_INSTALL_DIR}/scout/${subdir} COMPONENT python)
endforeach()

if(SCOUT_BUILD_TESTS)
  # pytest from Debian's python3-pytest, through the same interpreter.
  add_test(NAME python_tests
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  # Tiers (tests/CMakeLists.txt): the pytest suite runs the tool and experiments, e2e.
  set_tests_properties(python_tests PROPERTIES
    LABELS "python;e2e"
    TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};SCOUT_EXECUTABLE=$<TARGET_FILE:scout>;SCOUT_SOURCE_DIR=${PROJECT_SOURCE_DIR};SCOUT_SHARE_DIR=${PROJECT_BINARY_DIR}/${SCOUT_SHARE_SUBDIR}")
  # The job-array scripts on a real one-node Slurm (Debian's slurm-wlm, started
  # and stopped by the script; skipped without slurm-wlm or root).
  add_test(NAME python_slurm_one_node
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm_one_node.sh ${CMAKE_CURRENT_BINARY_DIR}/slurm-one-node
                   /usr/bin/python3 -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_slurm.py -k real_slurm)
  set_tests_properties(python_slurm_one_node PROPERTIES
    LABELS "python;e2e;slurm"
    TIMEOUT 300
    SKIP_RETURN_CODE 77
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};SCOUT_EXECUTABLE=$<TARGET_FILE:scout>;SCOUT_SOURCE_DIR=${PROJECT_SOURCE_DIR};SCOUT_REQUIRE_SLURM=1")
  # The examples run (small) so that they cannot rot.
  set(example_dir ${PROJECT_SOURCE_DIR}/examples/python)
  add_test(NAME python_example_compare_planners
           COMMAND /usr/bin/python3 ${example_dir}/compare_planners.py --maps 3 --episodes 1
                   --size 30 --out ${CMAKE_CURRENT_BINARY_DIR}/example_coverage.png
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME python_example_train_h3_torch
           COMMAND /usr/bin/python3 ${example_dir}/train_h3_torch.py --scout $<TARGET_FILE:scout>
                   --maps 3 --epochs 1 --episodes 1 --out ${CMAKE_CURRENT_BINARY_DIR}/example_h3_torch.pt)
  set_tests_properties(python_example_compare_planners python_example_train_h3_torch PROPERTIES
    LABELS "python;example;e2e"
    TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}")
endif()
