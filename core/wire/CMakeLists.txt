# The wire format (PROTOCOL.md 2 and 3): frames, their parsers and encoder, sequence and clocks.
insoled_library(insoled_wire core/wire
  SOURCES
    binary_frame.cpp
    binary_frame_parser.cpp
    clock_mapper.cpp
    crc16.cpp
    device_time.cpp
    frame_encoder.cpp
    seq_tracker.cpp
    text_frame_parser.cpp
    text_line.cpp
  DEPS insoled_insole)
