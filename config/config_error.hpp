#pragma once
// A configuration that cannot start the daemon. what() is the one line to print, e.g.
// "config: wearer.height_m must be between 0.5 and 2.5, got 17".

#include <stdexcept>
#include <string>

namespace insoled::config {

class config_error : public std::runtime_error {
 public:
  // `message` without the "config: " prefix, which is added here.
  explicit config_error(const std::string& message) : std::runtime_error("config: " + message) {}
};

}  // namespace insoled::config
