# config: file formats at the edge of core (model files, JSON reports). nlohmann-json lives here.
find_package(nlohmann_json 3 REQUIRED)
add_library(insoled_config STATIC
  json_fields.cpp
  model_file.cpp
  report_json.cpp
)
target_include_directories(insoled_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(insoled_config PUBLIC insoled_core PRIVATE nlohmann_json::nlohmann_json insoled_warnings)
