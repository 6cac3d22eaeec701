# The `insoled` commands as processes (needs the executable).
insoled_add_test(cli_tests
  SOURCES
    classifier_commands_test.cpp
    command_line_test.cpp
    decode_command_test.cpp
    factors_command_test.cpp
    simulate_command_test.cpp
    summarize_command_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/child_process.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/process.cpp
  LIBS insoled_signal insoled_wire insoled_recording insoled_config nlohmann_json::nlohmann_json)
add_dependencies(cli_tests insoled)
