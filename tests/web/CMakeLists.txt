# The dashboard's tests, run by node: its unit tests (web/test/, node's test runner) and the
# browser tests against a real `insoled run`: Debian's Chromium through playwright-core (every
# test), Debian's firefox-esr through puppeteer-core over WebDriver BiDi (a named subset).
# scripts/build.sh installs node's packages (npm ci) and builds web/dist/ before cmake runs.
find_program(INSOLED_NODE node)
if(NOT INSOLED_NODE)
  message(WARNING "node not found: the dashboard's tests are not registered")
  return()
endif()

add_test(NAME web_unit COMMAND ${INSOLED_NODE} --test ${PROJECT_SOURCE_DIR}/web/test/)
set_tests_properties(web_unit PROPERTIES TIMEOUT 120)

# The browser tests need the daemon's HTTP server (server/http/).
if(NOT EXISTS ${PROJECT_SOURCE_DIR}/server/http/request_handler.hpp)
  message(STATUS "server/http/ missing: the dashboard's browser tests are not registered")
  return()
endif()
add_test(NAME web_browser
         COMMAND ${INSOLED_NODE} --test --test-concurrency=1 ${CMAKE_CURRENT_SOURCE_DIR}/dashboard.e2e.test.mjs)
set_tests_properties(web_browser PROPERTIES
  TIMEOUT 600
  ENVIRONMENT "INSOLED_BINARY=$<TARGET_FILE:insoled>;INSOLED_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  # Chromium and a daemon at once: not beside the other heavy tests on 2 cores.
  RUN_SERIAL TRUE)

# The wearers view at hub scale: Chromium against `insoled hub` on a PostgreSQL of its own with 243
# wearers (paging, server sort, filters over every page). About 20 s.
if(EXISTS /usr/lib/postgresql/15/bin/initdb)
  add_test(NAME web_browser_hub
           COMMAND ${INSOLED_NODE} --test --test-concurrency=1 ${CMAKE_CURRENT_SOURCE_DIR}/dashboard.hub.e2e.test.mjs)
  set_tests_properties(web_browser_hub PROPERTIES
    TIMEOUT 600
    ENVIRONMENT "INSOLED_BINARY=$<TARGET_FILE:insoled>;INSOLED_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    RUN_SERIAL TRUE)
else()
  message(WARNING "PostgreSQL 15 not found: the dashboard's hub-scale browser test is not registered")
endif()

# Firefox (issue 14: "current Chromium and Firefox"): the subset where engines differ, on its own
# daemon. About 45 s (launch 6-8 s); registered only where firefox-esr is (install-deps.sh).
find_program(INSOLED_FIREFOX NAMES firefox-esr firefox)
if(NOT INSOLED_FIREFOX)
  message(WARNING "firefox-esr not found: the dashboard's Firefox tests are not registered")
  return()
endif()
add_test(NAME web_browser_firefox
         COMMAND ${INSOLED_NODE} --test --test-concurrency=1 ${CMAKE_CURRENT_SOURCE_DIR}/dashboard.firefox.e2e.test.mjs)
set_tests_properties(web_browser_firefox PROPERTIES
  TIMEOUT 600
  ENVIRONMENT "INSOLED_BINARY=$<TARGET_FILE:insoled>;INSOLED_SOURCE_DIR=${PROJECT_SOURCE_DIR};INSOLED_FIREFOX=${INSOLED_FIREFOX}"
  RUN_SERIAL TRUE)
