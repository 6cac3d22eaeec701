# The insole itself: where the ten sensors are, and ADC counts to newtons (PROTOCOL.md 1 and 4).
insoled_library(insoled_insole core/insole SOURCES calibration.cpp sensor_layout.cpp)
