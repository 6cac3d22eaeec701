insoled_add_test(db_tests
  SOURCES
    episode_store_test.cpp
    episode_writer_test.cpp
    outbox_test.cpp
    learnt_state_store_test.cpp
    raw_minute_codec_test.cpp
    raw_minute_recorder_test.cpp
    user_store_test.cpp
  LIBS insoled_db)
add_subdirectory(postgres)
