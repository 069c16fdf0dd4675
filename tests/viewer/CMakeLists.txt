scout_add_test_module(scout_viewer_tests replay_document_test.cpp)
target_link_libraries(scout_viewer_tests PRIVATE scout_viewer)

# The viewer in a real browser: Debian's Chromium, headless, driven by
# puppeteer-core from web/test/browser_test.mjs (web/node_modules, installed by
# the viewer build's `npm ci`). Without node the test fails and says why, so a
# machine without the viewer's dependencies does not pass `make test` silently.
if(SCOUT_NODE AND SCOUT_VIEWER_BUILT)
  add_test(NAME ViewerBrowser.Replay
           COMMAND ${SCOUT_NODE} ${PROJECT_SOURCE_DIR}/web/test/browser_test.mjs
                   --scout $<TARGET_FILE:scout> --out ${PROJECT_BINARY_DIR}/viewer-test
                   --chromium /usr/bin/chromium)
else()
  add_test(NAME ViewerBrowser.Replay
           COMMAND ${CMAKE_COMMAND} -E echo
                   "ViewerBrowser: node, npm or the viewer build is missing; run scripts/install-deps.sh and reconfigure")
  set_tests_properties(ViewerBrowser.Replay PROPERTIES WILL_FAIL ON)
endif()
set_tests_properties(ViewerBrowser.Replay PROPERTIES LABELS e2e TIMEOUT 600 RESOURCE_LOCK viewer-test)
