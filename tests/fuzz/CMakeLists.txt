# The fuzz targets (README.md), in two builds:
# - with -DINSOLED_FUZZ=ON and clang (scripts/fuzz.sh): fuzz_NAME is a libFuzzer program;
# - in the ordinary build: fuzz_NAME replays corpus/NAME/ (seeds and regressions) through the same
#   LLVMFuzzerTestOneInput (replay_main.cpp), as the ctest test fuzz_replay_NAME.
#
# insoled_fuzz_target(NAME SOURCE LIBS...): one target, its inputs in corpus/NAME/.
function(insoled_fuzz_target name source)
  if(INSOLED_FUZZ)
    add_executable(fuzz_${name} ${source})
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${name} ${source} replay_main.cpp)
    add_test(NAME fuzz_replay_${name} COMMAND fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz_replay_${name} PROPERTIES TIMEOUT 300 LABELS fuzz)
  endif()
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN} insoled_warnings)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(fuzz_${name} PRIVATE INSOLED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

insoled_fuzz_target(http http_request_fuzz.cpp insoled_http_answers)
target_compile_definitions(fuzz_http PRIVATE BOOST_BEAST_USE_STD_STRING_VIEW)
insoled_fuzz_target(frames frames_fuzz.cpp insoled_wire)
insoled_fuzz_target(recording recording_fuzz.cpp insoled_recording)
insoled_fuzz_target(config config_fuzz.cpp insoled_config)
insoled_fuzz_target(model model_fuzz.cpp insoled_config)
insoled_fuzz_target(tzif tzif_fuzz.cpp insoled_daily)
insoled_fuzz_target(raw_minute raw_minute_fuzz.cpp insoled_db)
insoled_fuzz_target(records records_fuzz.cpp insoled_records)
