# core: pure computation. std + Eigen only (no Asio, SQLite, JSON, threads or clocks).
add_library(insoled_core STATIC
  binary_frame.cpp
  binary_frame_parser.cpp
  calibration.cpp
  activity_record.cpp
  civil_date.cpp
  crc16.cpp
  day_summarizer.cpp
  device_time.cpp
  episode_builder.cpp
  factors.cpp
  frame_encoder.cpp
  line_reader.cpp
  recording_error.cpp
  recording_header_parser.cpp
  recording_reader.cpp
  recording_row_parser.cpp
  recording_writer.cpp
  sensor_layout.cpp
  seq_tracker.cpp
  text_buffer.cpp
  text_frame_parser.cpp
  text_line.cpp
  wall_time.cpp
  time_zone.cpp
  tzif_parser.cpp
)
target_include_directories(insoled_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(insoled_core PUBLIC Eigen3::Eigen PRIVATE insoled_warnings)
