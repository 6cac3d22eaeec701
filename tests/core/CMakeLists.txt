insoled_add_test(core_tests
  SOURCES
    calibration_test.cpp
    factors_test.cpp
    sensor_layout_test.cpp
    sim_link_faults_test.cpp
    simulator_fixture.cpp
    simulator_test.cpp
    simulator_trial_test.cpp
  LIBS insoled_core)
