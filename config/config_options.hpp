#pragma once
// The table of every configuration key: how its JSON value is checked and stored. Internal to
// config/ (it exposes nlohmann-json).

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/daemon_config.hpp"

namespace insoled::config::detail {

struct option {
  std::string_view key;  // dotted: "wearer.height_m"
  // Checks `value` and stores it in `out`; throws config_error naming `key` otherwise.
  std::function<void(const nlohmann::json& value, daemon_config& out)> apply;
};

// Every key, grouped by section, in the order of insoled.example.json.
const std::vector<option>& options();

}  // namespace insoled::config::detail
