insoled_add_test(cli_tests
  SOURCES
    classifier_commands_test.cpp
    command_line_test.cpp
    decode_command_test.cpp
    factors_command_test.cpp
    simulate_command_test.cpp
    summarize_command_test.cpp
    process.cpp
  LIBS insoled_core nlohmann_json::nlohmann_json)
add_dependencies(cli_tests insoled)

# The daemon's parts, real ones (ptys, sockets, files), in the test process.
insoled_add_test(server_tests
  SOURCES
    frame_script.cpp
    link_harness.cpp
    pty_link_test.cpp
    replay_test.cpp
    tcp_link_test.cpp
  LIBS insoled_server util)

# `insoled run` as a process (needs the executable).
insoled_add_test(daemon_tests
  SOURCES
    child_process.cpp
    daemon_kill_test.cpp
    daemon_storage_test.cpp
    frame_script.cpp
    import_command_test.cpp
    link_harness.cpp
    process.cpp
    replay_timeline_test.cpp
    run_command_test.cpp
  LIBS insoled_server util)
add_dependencies(daemon_tests insoled)
