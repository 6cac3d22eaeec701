insoled_add_test(config_tests
  SOURCES
    config_loader_test.cpp
    model_file_test.cpp
    report_json_test.cpp
    rules_config_test.cpp
  LIBS insoled_config nlohmann_json::nlohmann_json)
