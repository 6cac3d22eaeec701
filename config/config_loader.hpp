#pragma once
// Loads the daemon's configuration: the defaults, then the file (JSON, `//` comments allowed),
// then each `--set key=value` in order. Unknown keys, wrong types, out-of-range values and
// inconsistent combinations throw config_error naming the key, the value and what is allowed.

#include <optional>
#include <string>
#include <vector>

#include "config/daemon_config.hpp"

namespace insoled::config {

// `overrides` are "key=value" with a dotted key ("wearer.height_m=1.8"); the value is read as
// JSON when it parses as JSON, otherwise as a string ("source.kind=tcp"). Throws config_error.
daemon_config load_config(const std::optional<std::string>& path, const std::vector<std::string>& overrides = {});

// "localhost", 127.0.0.0/8 or ::1 (as http.bind or a url's host): this computer only.
bool is_loopback_host(const std::string& host);

}  // namespace insoled::config
