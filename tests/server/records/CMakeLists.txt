# The record of daily living as JSON, written and read back (no server, no database).
insoled_add_test(records_tests
  SOURCES
    json_writer_test.cpp
    record_json_test.cpp
  LIBS insoled_records)
