insoled_add_test(core_base_tests
  SOURCES
    text_buffer_test.cpp
    written_resolution_test.cpp
  LIBS insoled_base)
