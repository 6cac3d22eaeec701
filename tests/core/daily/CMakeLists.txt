insoled_add_test(core_daily_tests
  SOURCES
    activity_record_test.cpp
    day_summarizer_test.cpp
    episode_accuracy_test.cpp
    episode_builder_test.cpp
    time_zone_test.cpp
    wall_time_test.cpp
  LIBS insoled_daily)
