# core: pure computation. std + Eigen only (no Asio, SQLite, JSON, threads or clocks). One library
# per folder, in the order the data flows; each names exactly the folders it may include
# (insoled_library, top-level CMakeLists.txt). See core/README.md.
add_subdirectory(base)
add_subdirectory(insole)
add_subdirectory(wire)
add_subdirectory(recording)
add_subdirectory(signal)
add_subdirectory(classify)
add_subdirectory(daily)
add_subdirectory(sim)
