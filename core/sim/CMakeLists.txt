# The gait simulator (docs/simulator.md): wearers, gait, a day at home, trials, the link and its
# faults. Uses the wire format, the insole and recordings; nothing classifies here.
insoled_library(insoled_sim core/sim
  SOURCES
    sim_body.cpp
    sim_day.cpp
    sim_episodes.cpp
    sim_gait.cpp
    sim_link.cpp
    sim_link_faults.cpp
    sim_measurement.cpp
    sim_off_feet.cpp
    sim_rollover.cpp
    sim_sensor_fault.cpp
    sim_source.cpp
    sim_standing.cpp
    sim_trial.cpp
    sim_walk_plan.cpp
    sim_wearer.cpp
    simulator.cpp
  DEPS insoled_wire insoled_recording insoled_insole insoled_base)
