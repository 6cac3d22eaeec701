include(GoogleTest)

# insoled_add_test(NAME SOURCES ... LIBS ...): one GoogleTest program, its tests run by ctest.
function(insoled_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main insoled_warnings)
  # Tests include their own helpers as "tests/..." from the repository root.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    INSOLED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    INSOLED_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    INSOLED_BINARY="$<TARGET_FILE:insoled>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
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
