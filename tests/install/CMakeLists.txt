# `cmake --install` and a find_package(scout) consumer (install_test.cmake).
# e2e: it installs everything the build made and builds another project.
if(TARGET scout)
  add_test(NAME scout_install_and_consume
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DVERSION=${PROJECT_VERSION}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
  set_tests_properties(scout_install_and_consume PROPERTIES LABELS e2e TIMEOUT 600)
endif()
