add_subdirectory(cli)
add_subdirectory(link)
add_subdirectory(daemon)
