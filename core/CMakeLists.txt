# core: pure computation. std + Eigen only (no Asio, SQLite, JSON, threads or clocks).
add_library(insoled_core STATIC
  calibration.cpp
  activity_record.cpp
  civil_date.cpp
  day_summarizer.cpp
  episode_builder.cpp
  sensor_layout.cpp
  time_zone.cpp
  tzif_parser.cpp
)
target_include_directories(insoled_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(insoled_core PUBLIC Eigen3::Eigen PRIVATE insoled_warnings)
