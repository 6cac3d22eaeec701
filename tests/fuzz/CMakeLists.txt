# libFuzzer targets (README.md): built only with -DINSOLED_FUZZ=ON and clang, into a build of
# their own (scripts/fuzz.sh TARGET SECONDS makes build-fuzz/ and runs one).
#
# insoled_fuzz_target(NAME SOURCE LIBS...): one target, fuzz_NAME, its seeds in corpus/NAME/.
function(insoled_fuzz_target name source)
  add_executable(fuzz_${name} ${source})
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN} insoled_warnings)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(fuzz_${name} PRIVATE INSOLED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

insoled_fuzz_target(http http_request_fuzz.cpp insoled_http)
target_compile_definitions(fuzz_http PRIVATE BOOST_BEAST_USE_STD_STRING_VIEW)
