# config: the daemon's configuration (insoled.example.json documents every key) and its loader,
# and the file formats at the edge of core (model files, JSON reports). nlohmann-json lives here;
# nothing outside config/ sees it. (nlohmann_json is found at the top level, for the tests too.)
insoled_library(insoled_config config
  SOURCES
  config_loader.cpp
  config_options.cpp
  json_fields.cpp
  model_file.cpp
  report_json.cpp
  DEPS insoled_classify insoled_daily
  PRIVATE_DEPS insoled_sim nlohmann_json::nlohmann_json)
