# server/http: the clinicians' server: REST API v1, the live stream, the dashboard's files, and
# the JSON of activity records shared with the command line.
find_package(ZLIB REQUIRED)
find_package(OpenSSL REQUIRED)  # HTTPS and WSS (tls_context.hpp)
# Two libraries in one folder: the answers (a request in, a response out: routes, the gate, the
# stores they read, the exports, the dashboard's files) and, over them, the server (listener,
# sessions plain and TLS, the live stream). The split is for the build: what needs only the
# answers (the `http` fuzz target, built again under ASan in CI) does not compile Beast's
# sessions, the longest files of the project to compile (server/http/README.md).
insoled_library(insoled_http_answers server/http
  SOURCES
    activity_export.cpp
    answer_cache.cpp
    admin_routes.cpp
    auth_gate.cpp
    episode_listing.cpp
    http_types.cpp
    query_params.cpp
    rate_limiter.cpp
    request_handler.cpp
    sqlite_wearer_store.cpp
    static_files.cpp
    status_json.cpp
    time_text.cpp
    wearer_overview.cpp
    wearer_routes.cpp
  DEPS insoled_records insoled_link insoled_auth insoled_server_base insoled_db insoled_config insoled_daily insoled_classify
       insoled_recording insoled_insole Boost::headers nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE_DEPS ZLIB::ZLIB)
insoled_library(insoled_http server/http
  SOURCES
    connection_limits.cpp
    http_server.cpp
    http_session_plain.cpp
    http_session_tls.cpp
    sample_decimator.cpp
    slow_worker.cpp
    stream_hub.cpp
    stream_messages.cpp
    stream_session_plain.cpp
    stream_session_tls.cpp
    tls_context.cpp
  DEPS insoled_http_answers OpenSSL::SSL OpenSSL::Crypto)
# Beast's string_view is std::string_view: for every target whose sources include Beast (this
# one, the daemon, the tests, the benchmarks), not for the rest (the command line's files).
target_compile_definitions(insoled_http_answers PRIVATE BOOST_BEAST_USE_STD_STRING_VIEW)
target_compile_definitions(insoled_http PRIVATE BOOST_BEAST_USE_STD_STRING_VIEW)
