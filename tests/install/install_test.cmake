# `cmake --install` of the build tree into a fresh prefix, then a project
# outside the tree (consumer/) built against it with find_package(scout), and
# the installed tool run from elsewhere: it must find its shipped model under
# <prefix>/share/scout, not in the source tree.
# Everything goes into a fresh, uniquely named folder, removed on every way out.
#   cmake -DBUILD_DIR=... -DVERSION=... -P install_test.cmake
set(tmp "$ENV{TMPDIR}")
if(NOT tmp)
  set(tmp /tmp)
endif()
string(RANDOM LENGTH 10 suffix)
set(WORK "${tmp}/scout-install-${suffix}")
file(MAKE_DIRECTORY "${WORK}")
set(prefix "${WORK}/prefix")
function(fail message)
  file(REMOVE_RECURSE "${WORK}")
  message(FATAL_ERROR "${message}")
endfunction()
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY "${WORK}")
  if(NOT rc EQUAL 0)
    fail("${ARGN} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(file lib/cmake/scout/scoutConfig.cmake lib/cmake/scout/scoutConfigVersion.cmake
             lib/cmake/scout/scoutTargets.cmake include/scout/core/version.hpp bin/scout
             share/scout/models/h3_d40_T1.pt share/scout/scripts/plot_report.py
             share/scout/configs/beyond.toml)
  if(NOT EXISTS "${prefix}/${file}")
    fail("not installed: ${file}")
  endif()
endforeach()
run(${CMAKE_COMMAND} -S "${CMAKE_CURRENT_LIST_DIR}/consumer" -B "${WORK}/consumer"
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build "${WORK}/consumer")
run("${WORK}/consumer/scout_consumer" "${WORK}")
if(NOT out MATCHES "^scout ${VERSION}: success in [0-9]+ steps; map.png read back equal")
  fail("unexpected consumer output: ${out}")
endif()
# The installed tool, with the build tree out of reach: no SCOUT_SHARE_DIR.
set(ENV{SCOUT_SHARE_DIR} "")
run("${prefix}/bin/scout" run --size 30 --seed 1 --no-gif --out "${WORK}/run")
file(READ "${WORK}/run/summary.json" summary)
string(JSON model GET "${summary}" planner h3_model)
if(NOT model STREQUAL "${prefix}/share/scout/models/h3_d40_T1.pt")
  fail("the installed tool used the model ${model}")
endif()
file(REMOVE_RECURSE "${WORK}")
