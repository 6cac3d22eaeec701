# server: the wiring. Owns Asio/Beast, threads, signals, the command line and main().
find_package(Boost 1.74 REQUIRED)

# The daemon: sources, link supervision, the real-time pipeline's wiring, status, logging.
add_library(insoled_server STATIC
  activity_json.cpp
  capture_feed.cpp
  classifier_setup.cpp
  daemon.cpp
  link_supervisor.cpp
  live_link.cpp
  log.cpp
  paced_source.cpp
  recording_feed.cpp
  serial_source.cpp
  simulator_feed.cpp
  source_factory.cpp
  status_board.cpp
  storage_sink.cpp
  tcp_source.cpp
)
target_include_directories(insoled_server PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(insoled_server PUBLIC insoled_core insoled_config insoled_db Boost::headers
                      nlohmann_json::nlohmann_json
                      Threads::Threads
                      PRIVATE insoled_warnings)
target_compile_definitions(insoled_server PUBLIC BOOST_ASIO_NO_DEPRECATED)

add_library(insoled_cli STATIC
  cli/apen_command.cpp
  cli/byte_sink.cpp
  cli/command_line.cpp
  cli/decode_command.cpp
  cli/evaluate_command.cpp
  cli/classify_command.cpp
  cli/factors_command.cpp
  cli/import_command.cpp
  cli/importance_command.cpp
  cli/model_summary.cpp
  cli/recording_inputs.cpp
  cli/recording_pipeline.cpp
  cli/recording_stream.cpp
  cli/report_table.cpp
  cli/run_command.cpp
  cli/simulate_command.cpp
  cli/simulate_day.cpp
  cli/summarize_command.cpp
  cli/simulate_stream.cpp
  cli/simulate_trials.cpp
  cli/train_command.cpp
)
target_include_directories(insoled_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(insoled_cli PUBLIC insoled_core insoled_config insoled_server CLI11::CLI11
                      PRIVATE insoled_warnings)

add_executable(insoled main.cpp)
target_link_libraries(insoled PRIVATE insoled_cli insoled_warnings)
