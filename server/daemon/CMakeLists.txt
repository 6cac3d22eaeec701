# `insoled run`: the wiring of link, classifier set-up and storage, signals and the stop.
insoled_library(insoled_daemon server/daemon
  SOURCES
    classifier_setup.cpp
    daemon.cpp
    storage_sink.cpp
  DEPS insoled_link insoled_server_base insoled_db insoled_config insoled_classify insoled_signal
       insoled_insole)
