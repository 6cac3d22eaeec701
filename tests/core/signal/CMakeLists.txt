insoled_add_test(core_signal_tests
  SOURCES
    factors_test.cpp
    swing_zero_test.cpp
  LIBS insoled_signal)
