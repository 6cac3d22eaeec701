# core: pure computation. std + Eigen only (no Asio, SQLite, JSON, threads or clocks).
add_library(insoled_core STATIC
  ann.cpp
  ann_training.cpp
  apen.cpp
  binary_frame.cpp
  binary_frame_parser.cpp
  calibration.cpp
  cop_w_threshold.cpp
  crc16.cpp
  evaluation.cpp
  factors.cpp
  frame_encoder.cpp
  garson.cpp
  line_reader.cpp
  make_classifier.cpp
  post_filter.cpp
  recording_error.cpp
  recording_header_parser.cpp
  recording_reader.cpp
  recording_row_parser.cpp
  recording_writer.cpp
  sensor_layout.cpp
  seq_tracker.cpp
  sim_body.cpp
  sim_day.cpp
  sim_episodes.cpp
  sim_gait.cpp
  sim_link.cpp
  sim_link_faults.cpp
  sim_measurement.cpp
  sim_off_feet.cpp
  sim_rollover.cpp
  sim_standing.cpp
  sim_trial.cpp
  sim_walk_plan.cpp
  sim_wearer.cpp
  simulator.cpp
  surrogate.cpp
  tam.cpp
  text_frame_parser.cpp
  text_line.cpp
  training.cpp
)
target_include_directories(insoled_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(insoled_core PUBLIC Eigen3::Eigen PRIVATE insoled_warnings)
