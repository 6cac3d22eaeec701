insoled_add_test(config_tests
  SOURCES
    model_file_test.cpp
    report_json_test.cpp
  LIBS insoled_config)
