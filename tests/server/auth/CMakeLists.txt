# The clinicians' logins: the core on real SQLite files with an injected clock.
insoled_add_test(auth_tests
  SOURCES
    auth_service_test.cpp
    login_limiter_test.cpp
    password_hash_test.cpp
  LIBS insoled_auth)

# `insoled user`, `insoled token` and the first `insoled run`, as processes.
insoled_add_test(auth_cli_tests
  SOURCES
    auth_commands_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/child_process.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/process.cpp
  LIBS insoled_auth)
add_dependencies(auth_cli_tests insoled)
