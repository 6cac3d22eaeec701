# The home's uplink against a real hub over a real PostgreSQL that the tests start and stop.
insoled_add_test(uplink_tests
  SOURCES
    ${PROJECT_SOURCE_DIR}/tests/support/postgres_server.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/process.cpp
    ${PROJECT_SOURCE_DIR}/tests/server/hub/hub_fixture.cpp
    host_lookup_test.cpp
    uplink_test.cpp
  LIBS insoled_uplink insoled_hub insoled_http)
target_compile_definitions(uplink_tests PRIVATE BOOST_BEAST_USE_STD_STRING_VIEW)
