# server/http: the clinicians' server (issue 12): REST API v1, the live stream, the dashboard's files.
find_package(ZLIB REQUIRED)
add_library(insoled_http STATIC
  activity_export.cpp
  admin_routes.cpp
  auth_gate.cpp
  connection_limits.cpp
  episode_listing.cpp
  http_server.cpp
  http_session.cpp
  http_types.cpp
  query_params.cpp
  rate_limiter.cpp
  request_handler.cpp
  sample_decimator.cpp
  static_files.cpp
  stream_hub.cpp
  stream_messages.cpp
  stream_session.cpp
  time_text.cpp
  wearer_routes.cpp
)
target_include_directories(insoled_http PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(insoled_http PUBLIC insoled_server insoled_db insoled_config Boost::headers
                      nlohmann_json::nlohmann_json Threads::Threads PRIVATE ZLIB::ZLIB insoled_warnings)
# Beast's string_view is std::string_view: for every target whose sources include Beast (this
# one, the daemon, the tests, the benchmarks), not for the rest (the command line's files).
target_compile_definitions(insoled_http PRIVATE BOOST_BEAST_USE_STD_STRING_VIEW)
