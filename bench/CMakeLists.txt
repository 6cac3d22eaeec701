# Google Benchmark programs; results and how they were taken are kept in BENCHMARKS.md.
# insoled_add_benchmark(NAME SOURCES ... LIBS ...)
function(insoled_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark insoled_warnings)
endfunction()

insoled_add_benchmark(bench_core
  SOURCES
    apen_bench.cpp
    bench_main.cpp
    calibration_bench.cpp
    classifier_bench.cpp
    factors_bench.cpp
    frame_parser_bench.cpp
    recording_bench_data.cpp
    recording_reader_bench.cpp
    simulator_bench.cpp
  LIBS insoled_core)
insoled_add_benchmark(bench_db
  SOURCES
    bench_main.cpp
    db_bench.cpp
    raw_samples_bench.cpp
  LIBS insoled_db)
target_include_directories(bench_db PRIVATE ${PROJECT_SOURCE_DIR})
insoled_add_benchmark(bench_auth
  SOURCES
    auth_bench.cpp
    bench_main.cpp
  LIBS insoled_auth)

# The daemon's latency through a pty, and CPU and memory of a running `insoled run` (a plain
# program printing percentiles; see its header).
add_executable(bench_daemon daemon_bench.cpp)
target_link_libraries(bench_daemon PRIVATE insoled_server insoled_config util insoled_warnings)
target_compile_definitions(bench_daemon PRIVATE INSOLED_BINARY="$<TARGET_FILE:insoled>")
add_dependencies(bench_daemon insoled)

# The oracle ceiling of the COP_W threshold method on a model's test recordings (a plain analysis
# program; see its header).
add_executable(cop_w_ceiling cop_w_ceiling.cpp)
target_link_libraries(cop_w_ceiling PRIVATE insoled_config insoled_core insoled_warnings)
target_include_directories(cop_w_ceiling PRIVATE ${PROJECT_SOURCE_DIR})

# The clinicians' server alone with 30 days of summaries, a token and a 100 Hz feeder, for wrk,
# and a WebSocket load client of our own (BENCHMARKS.md, "HTTP server").
add_executable(bench_http_server http_bench_server.cpp)
target_link_libraries(bench_http_server PRIVATE insoled_http insoled_warnings)
add_executable(bench_ws_load ws_load.cpp)
target_link_libraries(bench_ws_load PRIVATE insoled_server nlohmann_json::nlohmann_json insoled_warnings)
target_compile_definitions(bench_http_server PRIVATE BOOST_BEAST_USE_STD_STRING_VIEW)
target_compile_definitions(bench_ws_load PRIVATE BOOST_BEAST_USE_STD_STRING_VIEW)
