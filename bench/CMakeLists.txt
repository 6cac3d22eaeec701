# Google Benchmark programs; results and how they were taken are kept in BENCHMARKS.md. The
# sources mirror the folders they measure.
# insoled_add_benchmark(NAME SOURCES ... LIBS ...)
function(insoled_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark insoled_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
endfunction()

insoled_add_benchmark(bench_core
  SOURCES
    bench_main.cpp
    core/classify/apen_bench.cpp
    core/classify/classifier_bench.cpp
    core/insole/calibration_bench.cpp
    core/recording/recording_bench_data.cpp
    core/recording/recording_reader_bench.cpp
    core/signal/factors_bench.cpp
    core/signal/sensor_fault_guard_bench.cpp
    core/sim/simulator_bench.cpp
    core/wire/frame_parser_bench.cpp
  LIBS insoled_config insoled_sim insoled_classify)
insoled_add_benchmark(bench_db
  SOURCES
    bench_main.cpp
    db/db_bench.cpp
    db/raw_samples_bench.cpp
  LIBS insoled_db insoled_sim)
insoled_add_benchmark(bench_auth
  SOURCES
    bench_main.cpp
    server/auth_bench.cpp
  LIBS insoled_auth)

# The daemon's latency through a pty, and CPU and memory of a running `insoled run` (a plain
# program printing percentiles; see its header).
add_executable(bench_daemon server/daemon_bench.cpp)
target_link_libraries(bench_daemon PRIVATE insoled_link insoled_config util insoled_warnings)
target_compile_definitions(bench_daemon PRIVATE INSOLED_BINARY="$<TARGET_FILE:insoled>")
add_dependencies(bench_daemon insoled)

# The oracle ceiling of the COP_W threshold method on a model's test recordings (a plain analysis
# program; see its header).
add_executable(cop_w_ceiling core/classify/cop_w_ceiling.cpp)
target_link_libraries(cop_w_ceiling PRIVATE insoled_config insoled_classify insoled_warnings)

# The clinicians' server alone with 30 days of summaries, a token and a 100 Hz feeder, for wrk,
# and a WebSocket load client of our own (BENCHMARKS.md, "HTTP server").
add_executable(bench_http_server server/http_bench_server.cpp)
target_link_libraries(bench_http_server PRIVATE insoled_http insoled_warnings)
target_include_directories(bench_http_server PRIVATE ${PROJECT_SOURCE_DIR})  # tests/support/summary_days.hpp
add_executable(bench_ws_load server/ws_load.cpp)
target_link_libraries(bench_ws_load PRIVATE insoled_link nlohmann_json::nlohmann_json insoled_warnings)
target_compile_definitions(bench_http_server PRIVATE BOOST_BEAST_USE_STD_STRING_VIEW)
target_compile_definitions(bench_ws_load PRIVATE BOOST_BEAST_USE_STD_STRING_VIEW)

# The off-feet targets (issue 13) on simulated cohorts and days and on recordings (a plain
# analysis program; see its header).
add_executable(off_feet_targets core/classify/off_feet_targets.cpp)
target_link_libraries(off_feet_targets PRIVATE insoled_config insoled_sim insoled_classify insoled_warnings)

# The clinic hub's ingest and wearers view at 10,000 homes, over a private PostgreSQL.
add_executable(bench_hub server/hub_bench.cpp ${PROJECT_SOURCE_DIR}/tests/support/postgres_server.cpp
               ${PROJECT_SOURCE_DIR}/tests/support/process.cpp)
target_link_libraries(bench_hub PRIVATE insoled_hub insoled_http insoled_warnings)
target_include_directories(bench_hub PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_hub PRIVATE BOOST_BEAST_USE_STD_STRING_VIEW INSOLED_BINARY="$<TARGET_FILE:insoled>")

# What the home's uplink sender costs the home: a real daemon uplinking to a real hub (HTTPS).
add_executable(bench_uplink server/uplink_cost.cpp ${PROJECT_SOURCE_DIR}/tests/support/postgres_server.cpp
               ${PROJECT_SOURCE_DIR}/tests/support/process.cpp ${PROJECT_SOURCE_DIR}/tests/support/child_process.cpp)
target_link_libraries(bench_uplink PRIVATE insoled_pg insoled_warnings)
target_include_directories(bench_uplink PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_uplink PRIVATE INSOLED_BINARY="$<TARGET_FILE:insoled>")
add_dependencies(bench_uplink insoled)
