cmake_minimum_required(VERSION 3.22)
project(insoled VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# RelWithDebInfo with line tables (-g1: functions and lines, what a backtrace, perf and a sanitizer
# report read) instead of CMake's full -g: the code is the same (gcc's -g levels do not change
# it), and a Boost.Beast file compiles in 40 % less CPU (server/http/stream_session_plain.cpp:
# 49.5 -> 29.7 s), which keeps CI in its 30 minutes. Replaced only where it is CMake's own
# default; -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=... (or CMAKE_BUILD_TYPE=Debug) for gdb's locals.
if(CMAKE_CXX_FLAGS_RELWITHDEBINFO STREQUAL "-O2 -g -DNDEBUG")
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING "Flags of RelWithDebInfo builds" FORCE)
endif()

option(INSOLED_WERROR "Treat warnings in our own code as errors" OFF)
option(INSOLED_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(INSOLED_BENCHMARKS "Build the Google Benchmark programs" ON)
option(INSOLED_TSAN "Build with ThreadSanitizer (a build of its own: scripts/tsan-checks.sh)" OFF)
option(INSOLED_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; a build of its own: scripts/fuzz.sh)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Warnings apply to our targets only; third-party headers come in as SYSTEM.
add_library(insoled_warnings INTERFACE)
target_compile_options(insoled_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${INSOLED_WERROR}>:-Werror>)
if(INSOLED_SANITIZE)
  # GCC 12's flow warnings see the sanitizers' checks as paths of their own and report false
  # maybe-uninitialized (inside <regex> and <functional>) and restrict (std::string's copy in
  # core/base/text_buffer.cpp: "accessing 9223372036854775810 or more bytes"); the ordinary build
  # keeps both warnings.
  target_compile_options(insoled_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=all -Wno-maybe-uninitialized -Wno-restrict)
  target_link_options(insoled_warnings INTERFACE -fsanitize=address,undefined)
endif()

if(INSOLED_TSAN)
  if(INSOLED_SANITIZE OR INSOLED_FUZZ)
    message(FATAL_ERROR "INSOLED_TSAN cannot share a build with INSOLED_SANITIZE or INSOLED_FUZZ")
  endif()
  # Every library and program: a race between any two of our threads is reported.
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

if(INSOLED_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "INSOLED_FUZZ needs clang (CXX=clang++): libFuzzer is clang's")
  endif()
  # Every library instrumented for libFuzzer's coverage and the sanitizers; the targets add the
  # fuzzer's main (tests/fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# insoled_library(NAME DIR SOURCES ... [DEPS ...] [PRIVATE_DEPS ...]): the library of one folder.
# Its headers are included from the repository root ("core/wire/binary_frame.hpp"), but the
# repository root is no include directory: the library and its dependents see DIR and the folders
# of the targets it depends on, nothing else. An include of a folder the target does not declare
# as a dependency therefore fails to compile ("No such file"), not just to link.
function(insoled_library name dir)
  cmake_parse_arguments(L "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(inc "${PROJECT_BINARY_DIR}/include/${name}")
  get_filename_component(parent "${inc}/${dir}" DIRECTORY)
  file(MAKE_DIRECTORY "${parent}")
  file(REMOVE "${inc}/${dir}")
  file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}" "${inc}/${dir}" SYMBOLIC)
  add_library(${name} STATIC ${L_SOURCES})
  target_include_directories(${name} PUBLIC "${inc}")
  target_link_libraries(${name} PUBLIC ${L_DEPS} PRIVATE ${L_PRIVATE_DEPS} insoled_warnings)
endfunction()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(core)
add_subdirectory(config)
add_subdirectory(db)
add_subdirectory(server)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(INSOLED_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(INSOLED_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
