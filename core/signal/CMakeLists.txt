# The signal: the factors of METHOD.md section 1 and the swing zero taken off before them.
insoled_library(insoled_signal core/signal SOURCES factors.cpp sensor_fault_guard.cpp sensor_faults.cpp swing_zero.cpp
  DEPS insoled_recording insoled_insole)
