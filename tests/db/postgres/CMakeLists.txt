# The hub's PostgreSQL layer against a real PostgreSQL that the test starts and stops itself.
insoled_add_test(pg_tests
  SOURCES
    ${PROJECT_SOURCE_DIR}/tests/support/postgres_server.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/process.cpp
    pg_connection_test.cpp
    hub_records_test.cpp
  LIBS insoled_pg)
