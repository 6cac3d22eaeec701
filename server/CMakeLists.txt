# server: the wiring. Owns Asio/Beast, threads, signals, the command line and main().
add_library(insoled_cli STATIC
  cli/command_line.cpp
  cli/decode_command.cpp
  cli/factors_command.cpp
)
target_include_directories(insoled_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(insoled_cli PUBLIC insoled_core CLI11::CLI11 PRIVATE insoled_warnings)

add_executable(insoled main.cpp)
target_link_libraries(insoled PRIVATE insoled_cli insoled_warnings)
