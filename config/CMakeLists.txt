# config: the daemon's configuration (insoled.example.json documents every key) and its loader,
# and the file formats at the edge of core (model files, JSON reports). nlohmann-json lives here;
# nothing outside config/ sees it. (nlohmann_json is found at the top level, for the tests too.)
add_library(insoled_config STATIC
  config_loader.cpp
  config_options.cpp
  json_fields.cpp
  model_file.cpp
  report_json.cpp
)
target_include_directories(insoled_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(insoled_config PUBLIC insoled_core PRIVATE nlohmann_json::nlohmann_json
                      insoled_warnings)
