# `scout reproduce rooms-confirmation --quick` exits 0 and prints a complete
# table: the baseline row, the nearest frontier against cost-utility, and the
# learned planner against both, each on its 1 map.
execute_process(COMMAND ${SCOUT} reproduce rooms-confirmation --quick -q --work ${CACHE}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "scout reproduce rooms-confirmation --quick failed (${rc}):\n${err}\n${out}")
endif()
set(number "[-+]?[0-9]+(\\.[0-9]+)?")
set(s "${number} \\(1 map\\)")
if(NOT out MATCHES "\n\\| rooms \\| 150 \\| cu-1:15 \\| 1 \\| ${number} \\| \\(baseline\\) \\| ${s} \\|")
  message(FATAL_ERROR "no cost-utility row:\n${out}")
endif()
if(NOT out MATCHES "\n\\| rooms \\| 150 \\| nearest \\| 1 \\| ${number} \\| ${s} \\| \\(baseline\\) \\|")
  message(FATAL_ERROR "no nearest-frontier row:\n${out}")
endif()
if(NOT out MATCHES "\n\\| rooms \\| 150 \\| learned \\| 1 \\| ${number} \\| ${s} \\| ${s} \\|")
  message(FATAL_ERROR "no learned row with both comparisons:\n${out}")
endif()
if(NOT out MATCHES "NOT the design of the README's figures")
  message(FATAL_ERROR "no --quick note:\n${out}")
endif()
