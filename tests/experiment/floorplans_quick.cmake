# `scout reproduce floorplans --quick` exits 0 and prints a complete table: a
# row per planner with mu, the baseline row, and S with a paired interval over
# the 3 plans for every other planner.
execute_process(COMMAND ${SCOUT} reproduce floorplans --quick -q --work ${CACHE}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "scout reproduce floorplans --quick failed (${rc}):\n${err}\n${out}")
endif()
if(NOT out MATCHES "3 HouseExpo plans at 0.1 m per cell")
  message(FATAL_ERROR "no design line:\n${out}")
endif()
set(number "[-+]?[0-9]+(\\.[0-9]+)?")
set(interval "${number} \\[${number}, ${number}\\]")
if(NOT out MATCHES "\n\\| cu-1:15 \\| ${interval} \\| \\(baseline\\) \\| - \\| 3 \\| 0 \\|")
  message(FATAL_ERROR "no baseline row:\n${out}")
endif()
foreach(planner paper-1:12:1:20 max-gain nearest learned)
  if(NOT out MATCHES "\n\\| ${planner} \\| ${interval} \\| ${interval} vs cu-1:15 \\| ${number}(e-?[0-9]+)? \\| 3 \\| 0 \\|")
    message(FATAL_ERROR "no row with S and its interval for ${planner}:\n${out}")
  endif()
endforeach()
