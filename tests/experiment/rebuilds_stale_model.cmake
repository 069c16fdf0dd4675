# A cached model whose card names another network layout than today's default
# is rebuilt by `scout reproduce`, not reused. Run after the quick state-size
# target has filled CACHE: mark its d = 20 model as the old layout, rerun, and
# expect the model to be trained again (and the run to succeed).
set(card ${CACHE}/quick/h3_d20_T1.card.json)
if(NOT EXISTS ${card})
  message(FATAL_ERROR "no cached model card ${card}")
endif()
file(READ ${card} text)
string(REPLACE "scout-cnn-v2" "scout-cnn-v1" stale "${text}")
if(stale STREQUAL text)
  message(FATAL_ERROR "${card} does not name the pooled layout")
endif()
file(WRITE ${card} "${stale}")
execute_process(COMMAND ${SCOUT} reproduce state-size --quick --work ${CACHE}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "scout reproduce failed (${rc}): ${err}")
endif()
if(NOT err MATCHES "reproduce: model d20_T1: val MSE")
  message(FATAL_ERROR "the stale d = 20 model was not rebuilt:\n${err}")
endif()
if(err MATCHES "reproduce: model d30_T1")
  message(FATAL_ERROR "the current d = 30 model was rebuilt:\n${err}")
endif()
file(READ ${card} rebuilt)
if(NOT rebuilt MATCHES "scout-cnn-v2")
  message(FATAL_ERROR "the rebuilt card does not name the pooled layout")
endif()
