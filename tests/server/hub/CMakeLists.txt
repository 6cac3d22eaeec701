# The clinic hub over a real PostgreSQL that the tests start and stop: ingest, who sees whom,
# the wearers list, the same API as the home, the homes' HTTPS uplink.
insoled_add_test(hub_tests COST 100
  SOURCES
    ${PROJECT_SOURCE_DIR}/tests/support/child_process.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/postgres_server.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/process.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/tcp_cutter.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/test_certificate.cpp
    ${PROJECT_SOURCE_DIR}/tests/server/http/http_test_support.cpp
    fault_test.cpp
    hub_api_test.cpp
    hub_fixture.cpp
    same_api_test.cpp
    several_hubs_test.cpp
    soak_test.cpp
    uplink_tls_test.cpp
  LIBS insoled_hub insoled_http)
add_dependencies(hub_tests insoled)
target_compile_definitions(hub_tests PRIVATE BOOST_BEAST_USE_STD_STRING_VIEW)
