# What every part of the daemon uses: the log, the host clock, UTC time text.
insoled_library(insoled_server_base server/base SOURCES host_clock_watch.cpp log.cpp utc_text.cpp
  DEPS insoled_config insoled_base)
