insoled_add_test(core_recording_tests
  SOURCES
    line_reader_test.cpp
    recording_reader_errors_test.cpp
    recording_reader_test.cpp
    recording_writer_test.cpp
  LIBS insoled_recording)
