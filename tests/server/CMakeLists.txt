insoled_add_test(cli_tests
  SOURCES
    classifier_commands_test.cpp
    command_line_test.cpp
    decode_command_test.cpp
    factors_command_test.cpp
    simulate_command_test.cpp
    process.cpp
  LIBS insoled_core)
add_dependencies(cli_tests insoled)
