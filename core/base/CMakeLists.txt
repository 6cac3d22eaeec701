# Small pieces every layer may use: the seeded random numbers, mean and SD, a text buffer.
insoled_library(insoled_base core/base SOURCES text_buffer.cpp)
