# The clinicians' server, real sockets on 127.0.0.1, a real SQLite file.
insoled_add_test(http_tests
  SOURCES
    ${PROJECT_SOURCE_DIR}/tests/support/child_process.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/process.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/test_certificate.cpp
    admin_test.cpp
    api_test.cpp
    daemon_fault_test.cpp
    daemon_http_test.cpp
    http_test_support.cpp
    login_plan_test.cpp
    parsing_test.cpp
    shared_body_test.cpp
    slow_request_test.cpp
    static_files_test.cpp
    stream_test.cpp
    tls_test.cpp
  LIBS insoled_http insoled_sim)
add_dependencies(http_tests insoled)
target_compile_definitions(http_tests PRIVATE BOOST_BEAST_USE_STD_STRING_VIEW)
# HTTP abuse against a real `insoled run` (slow-loris, floods, oversized headers, invalid WebSocket
# frames, brute force, forged credentials): every request of a legitimate client is answered.
add_test(NAME http_abuse COMMAND python3 ${PROJECT_SOURCE_DIR}/bench/server/http_abuse.py
         --insoled $<TARGET_FILE:insoled> --phase-s 2 --strict)
set_tests_properties(http_abuse PROPERTIES TIMEOUT 180)
