# server: the wiring. Owns Asio/Beast, threads, signals, the command line and main(). One library
# per folder (see server/README.md); main.cpp is the thin executable.
find_package(Boost 1.74 REQUIRED)

add_subdirectory(base)
add_subdirectory(link)
add_subdirectory(records)
add_subdirectory(auth)
add_subdirectory(http)
add_subdirectory(hub)
add_subdirectory(uplink)
add_subdirectory(daemon)
add_subdirectory(cli)

add_executable(insoled main.cpp)
target_link_libraries(insoled PRIVATE insoled_cli insoled_warnings)
