# server: the wiring. Owns Asio/Beast, threads, signals, the command line and main().
find_package(Boost 1.74 REQUIRED)

add_subdirectory(auth)

# The daemon: sources, link supervision, the real-time pipeline's wiring, status, logging.
add_library(insoled_server STATIC
  activity_json.cpp
  capture_feed.cpp
  classifier_setup.cpp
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
target_link_libraries(insoled_server PUBLIC insoled_core insoled_config insoled_db insoled_auth Boost::headers
                      nlohmann_json::nlohmann_json
                      Threads::Threads
                      PRIVATE insoled_warnings)
target_compile_definitions(insoled_server PUBLIC BOOST_ASIO_NO_DEPRECATED)

add_subdirectory(http)

# `insoled run`: the link, the storage and the clinicians' server wired together.
add_library(insoled_daemon STATIC daemon.cpp)
target_include_directories(insoled_daemon PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(insoled_daemon PUBLIC insoled_http insoled_server PRIVATE insoled_warnings)
target_compile_definitions(insoled_daemon PRIVATE INSOLED_VERSION="${PROJECT_VERSION}" BOOST_BEAST_USE_STD_STRING_VIEW)

add_library(insoled_cli STATIC
  cli/apen_command.cpp
  cli/auth_database.cpp
  cli/byte_sink.cpp
  cli/command_line.cpp
  cli/config_flags.cpp
  cli/decode_command.cpp
  cli/evaluate_command.cpp
  cli/export_command.cpp
  cli/classify_command.cpp
  cli/factors_command.cpp
  cli/importance_command.cpp
  cli/model_summary.cpp
  cli/password_prompt.cpp
  cli/recording_inputs.cpp
  cli/recording_stream.cpp
  cli/report_table.cpp
  cli/run_command.cpp
  cli/simulate_command.cpp
  cli/simulate_day.cpp
  cli/summarize_command.cpp
  cli/simulate_stream.cpp
  cli/simulate_trials.cpp
  cli/token_command.cpp
  cli/train_command.cpp
  cli/user_command.cpp
  cli/utc_text.cpp
)
target_include_directories(insoled_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(insoled_cli PUBLIC insoled_core insoled_config insoled_daemon insoled_http insoled_server CLI11::CLI11
                      PRIVATE insoled_warnings)

add_executable(insoled main.cpp)
target_link_libraries(insoled PRIVATE insoled_cli insoled_warnings)
