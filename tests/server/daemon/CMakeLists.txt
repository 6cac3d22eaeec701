# `insoled run` as a process (needs the executable).
insoled_add_test(daemon_tests COST 50
  SOURCES
    daemon_kill_test.cpp
    daemon_storage_test.cpp
    import_command_test.cpp
    learnt_state_test.cpp
    replay_timeline_test.cpp
    run_command_test.cpp
    host_clock_test.cpp
    storage_faults_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/server/http/http_test_support.cpp
    ${PROJECT_SOURCE_DIR}/tests/server/link/frame_script.cpp
    ${PROJECT_SOURCE_DIR}/tests/server/link/link_harness.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/child_process.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/process.cpp
  LIBS insoled_link insoled_db insoled_sim insoled_http util)
target_compile_definitions(daemon_tests PRIVATE BOOST_BEAST_USE_STD_STRING_VIEW)
add_dependencies(daemon_tests insoled)
