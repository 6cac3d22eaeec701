# The daemon's link to the insole: byte sources (serial, TCP, replay, simulator), their
# supervision (reconnect, silence, gaps), the live pipeline per sample and the status board.
insoled_library(insoled_link server/link
  SOURCES
    capture_feed.cpp
    link_supervisor.cpp
    live_link.cpp
    paced_source.cpp
    recording_feed.cpp
    serial_source.cpp
    simulator_feed.cpp
    source_factory.cpp
    status_board.cpp
    tcp_source.cpp
  DEPS insoled_server_base insoled_config insoled_classify insoled_wire insoled_recording
       insoled_insole insoled_base Boost::headers Threads::Threads
  PRIVATE_DEPS insoled_sim)
target_compile_definitions(insoled_link PUBLIC BOOST_ASIO_NO_DEPRECATED)
