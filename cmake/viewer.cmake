# The replay viewer (web/): `npm ci` installs the pinned TypeScript, esbuild,
# uPlot and puppeteer-core (web/package-lock.json) into web/node_modules once,
# esbuild bundles web/src into one script, and embed_text.cmake turns it into
# a C++ string that scout_viewer compiles in, so replay.html is self-contained.
# Without npm (or with SCOUT_BUILD_VIEWER off) a fallback script is embedded
# instead: replay.html still holds the data and says how to build the viewer.
option(SCOUT_BUILD_VIEWER "Build the replay viewer's script (needs node and npm)" ON)
set(SCOUT_WEB_DIR ${PROJECT_SOURCE_DIR}/web)
set(SCOUT_VIEWER_CPP ${PROJECT_BINARY_DIR}/generated/viewer_bundle.cpp)
find_program(SCOUT_NPM npm)
find_program(SCOUT_NODE node)
if(SCOUT_BUILD_VIEWER AND SCOUT_NPM AND SCOUT_NODE)
  set(SCOUT_VIEWER_BUILT 1)
  set(SCOUT_VIEWER_JS ${PROJECT_BINARY_DIR}/web/viewer.js)
  file(GLOB SCOUT_VIEWER_SOURCES CONFIGURE_DEPENDS ${SCOUT_WEB_DIR}/src/*.ts ${SCOUT_WEB_DIR}/src/*.css)
  set(stamp ${SCOUT_WEB_DIR}/node_modules/.package-lock.json)
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${SCOUT_NPM} ci --no-audit --no-fund --loglevel=error
    DEPENDS ${SCOUT_WEB_DIR}/package.json ${SCOUT_WEB_DIR}/package-lock.json
    WORKING_DIRECTORY ${SCOUT_WEB_DIR}
    COMMENT "npm ci (web/: the viewer's TypeScript, esbuild, uPlot, puppeteer-core)")
  add_custom_command(OUTPUT ${SCOUT_VIEWER_JS}
    COMMAND ${SCOUT_WEB_DIR}/node_modules/.bin/tsc -p ${SCOUT_WEB_DIR}/tsconfig.json --noEmit
    COMMAND ${SCOUT_WEB_DIR}/node_modules/.bin/esbuild ${SCOUT_WEB_DIR}/src/main.ts --bundle --minify
            --format=iife --target=es2020 --loader:.css=text --legal-comments=none
            --outfile=${SCOUT_VIEWER_JS} --log-level=warning
    DEPENDS ${stamp} ${SCOUT_VIEWER_SOURCES} ${SCOUT_WEB_DIR}/tsconfig.json
    WORKING_DIRECTORY ${SCOUT_WEB_DIR}
    COMMENT "Type-checking and bundling the replay viewer (web/src)")
else()
  set(SCOUT_VIEWER_BUILT 0)
  set(SCOUT_VIEWER_JS ${SCOUT_WEB_DIR}/fallback.js)
  message(WARNING "scout: the replay viewer is not built (SCOUT_BUILD_VIEWER=${SCOUT_BUILD_VIEWER}, "
                  "npm: ${SCOUT_NPM}, node: ${SCOUT_NODE}); replay.html will hold the data and a note. "
                  "scripts/install-deps.sh installs node and npm.")
endif()
add_custom_command(OUTPUT ${SCOUT_VIEWER_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${SCOUT_VIEWER_JS} -DOUTPUT=${SCOUT_VIEWER_CPP}
          -DBUILT=${SCOUT_VIEWER_BUILT} -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${SCOUT_VIEWER_JS} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the viewer script")
add_custom_target(viewer_bundle DEPENDS ${SCOUT_VIEWER_CPP})
