insoled_add_test(core_insole_tests
  SOURCES
    calibration_test.cpp
    sensor_layout_test.cpp
  LIBS insoled_insole)
