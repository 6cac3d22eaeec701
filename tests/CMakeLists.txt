include(GoogleTest)

# insoled_add_test(NAME SOURCES ... LIBS ...): one GoogleTest program, its tests run by ctest.
# COST (optional): ctest -j starts tests in descending cost, and a fresh build has no measured
# costs (CTestCostData.txt) yet, so it would start them in the order they are declared; the
# programs whose tests take tens of seconds to minutes (the hub's soak 125 s, the daemon's storage
# faults 25 s each) are given a cost so that they start first, beside the short ones, instead of
# running alone at the end of CI's ctest.
function(insoled_add_test name)
  cmake_parse_arguments(T "" "COST" "SOURCES;LIBS" ${ARGN})
  if(NOT T_COST)
    set(T_COST 0)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main insoled_warnings)
  # Tests include their own helpers as "tests/..." from the repository root.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    INSOLED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    INSOLED_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    INSOLED_BINARY="$<TARGET_FILE:insoled>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 COST ${T_COST})
endfunction()

add_subdirectory(core)
add_subdirectory(config)
add_subdirectory(db)
add_subdirectory(server)
add_subdirectory(web)
# The fuzz targets replay their corpora in the ordinary build; a fuzz build adds the folder itself
# (top-level CMakeLists.txt).
if(NOT INSOLED_FUZZ)
  add_subdirectory(fuzz)
endif()
