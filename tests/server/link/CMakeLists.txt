# The daemon's link, real parts (ptys, sockets, files), in the test process.
insoled_add_test(link_tests
  SOURCES
    frame_script.cpp
    link_harness.cpp
    link_supervisor_test.cpp
    pty_link_test.cpp
    replay_test.cpp
    tcp_link_test.cpp
  LIBS insoled_link util)
