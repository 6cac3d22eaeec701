insoled_add_test(core_tests
  SOURCES
    calibration_test.cpp
    factors_test.cpp
    line_reader_test.cpp
    recording_reader_errors_test.cpp
    recording_reader_test.cpp
    recording_writer_test.cpp
    sensor_layout_test.cpp
  LIBS insoled_core)
