# server: the wiring. Owns Asio/Beast, threads, signals, the command line and main().
add_library(insoled_cli STATIC
  cli/apen_command.cpp
  cli/byte_sink.cpp
  cli/command_line.cpp
  cli/decode_command.cpp
  cli/evaluate_command.cpp
  cli/factors_command.cpp
  cli/importance_command.cpp
  cli/model_summary.cpp
  cli/recording_inputs.cpp
  cli/report_table.cpp
  cli/simulate_command.cpp
  cli/simulate_day.cpp
  cli/simulate_stream.cpp
  cli/simulate_trials.cpp
  cli/train_command.cpp
)
target_include_directories(insoled_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(insoled_cli PUBLIC insoled_core insoled_config CLI11::CLI11 PRIVATE insoled_warnings)

add_executable(insoled main.cpp)
target_link_libraries(insoled PRIVATE insoled_cli insoled_warnings)
