insoled_add_test(core_tests
  SOURCES
    binary_frame_parser_split_test.cpp
    binary_frame_parser_test.cpp
    calibration_test.cpp
    device_time_test.cpp
    crc16_test.cpp
    factors_test.cpp
    frame_encoder_test.cpp
    line_reader_test.cpp
    recording_reader_errors_test.cpp
    recording_reader_test.cpp
    recording_writer_test.cpp
    sensor_layout_test.cpp
    seq_tracker_test.cpp
    text_frame_parser_split_test.cpp
    text_frame_parser_test.cpp
  LIBS insoled_core)
