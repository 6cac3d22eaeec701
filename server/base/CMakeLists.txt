# What every part of the daemon uses: the log and the host clock.
insoled_library(insoled_server_base server/base SOURCES host_clock_watch.cpp log.cpp DEPS insoled_config insoled_base)
