insoled_add_test(core_wire_tests
  SOURCES
    binary_frame_parser_split_test.cpp
    binary_frame_parser_test.cpp
    clock_mapper_test.cpp
    crc16_test.cpp
    device_time_test.cpp
    frame_encoder_test.cpp
    seq_tracker_test.cpp
    text_frame_parser_split_test.cpp
    text_frame_parser_test.cpp
  LIBS insoled_wire)
