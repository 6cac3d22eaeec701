insoled_add_test(core_tests
  SOURCES
    activity_record_test.cpp
    calibration_test.cpp
    day_summarizer_test.cpp
    episode_accuracy_test.cpp
    episode_builder_test.cpp
    sensor_layout_test.cpp
    time_zone_test.cpp
  LIBS insoled_core)
