# What every part of the daemon uses: the log and the host clock.
insoled_library(insoled_server_base server/base SOURCES log.cpp DEPS insoled_config)
