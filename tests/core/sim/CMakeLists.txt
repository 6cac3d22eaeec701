insoled_add_test(core_sim_tests
  SOURCES
    sensor_faults_real_test.cpp
    sensor_faults_test.cpp
    sim_initiation_dip_test.cpp
    sim_link_faults_test.cpp
    sim_parkinsonian_test.cpp
    sim_walk_plan_test.cpp
    simulator_fixture.cpp
    simulator_test.cpp
    simulator_trial_test.cpp
  LIBS insoled_sim insoled_signal insoled_recording)
