# `insoled run`: the wiring of link, classifier set-up, storage and the clinicians' server,
# signals and the stop.
insoled_library(insoled_daemon server/daemon
  SOURCES
    classifier_setup.cpp
    daemon.cpp
    database_lock.cpp
    learnt_state_keeper.cpp
    storage_sink.cpp
  DEPS insoled_uplink insoled_http insoled_auth insoled_link insoled_server_base insoled_db insoled_config insoled_classify
       insoled_signal insoled_insole)
target_compile_definitions(insoled_daemon PRIVATE INSOLED_VERSION="${PROJECT_VERSION}" BOOST_BEAST_USE_STD_STRING_VIEW)
