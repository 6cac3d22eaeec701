# Recordings (PROTOCOL.md 5): calibrated samples in memory, their CSV reader and writer.
insoled_library(insoled_recording core/recording
  SOURCES
    line_reader.cpp
    recording_error.cpp
    recording_header_parser.cpp
    recording_reader.cpp
    recording_row_parser.cpp
    recording_writer.cpp
  DEPS insoled_insole insoled_base)
