# Google Benchmark programs; results and how they were taken are kept in BENCHMARKS.md.
# insoled_add_benchmark(NAME SOURCES ... LIBS ...)
function(insoled_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark insoled_warnings)
endfunction()

insoled_add_benchmark(bench_core SOURCES bench_main.cpp apen_bench.cpp calibration_bench.cpp classifier_bench.cpp
  simulator_bench.cpp LIBS insoled_core)
