insoled_add_test(db_tests
  SOURCES
    episode_store_test.cpp
    episode_writer_test.cpp
  LIBS insoled_db)
