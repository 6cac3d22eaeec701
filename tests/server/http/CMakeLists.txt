# The clinicians' server, real sockets on 127.0.0.1, a real SQLite file.
insoled_add_test(http_tests
  SOURCES
    api_test.cpp
    http_test_support.cpp
    parsing_test.cpp
    static_files_test.cpp
    stream_test.cpp
  LIBS insoled_http)
