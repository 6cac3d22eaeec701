# config: the daemon's configuration (insoled.example.json documents every key) and its loader.
# Depends on core's value types and nlohmann-json; nothing else here sees JSON.
add_library(insoled_config STATIC
  config_loader.cpp
  config_options.cpp
)
target_include_directories(insoled_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(insoled_config PUBLIC insoled_core PRIVATE nlohmann_json::nlohmann_json
                      insoled_warnings)
