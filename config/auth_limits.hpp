#pragma once
// The limits of the clinicians' logins, sessions and failed-login tracking: the `http.*` keys
// named on each field (config/insoled.example.json documents them). Plain values; the server's
// auth_service (server/auth/auth_service.hpp) enforces them.

#include <cstddef>
#include <cstdint>

namespace insoled::config {

struct auth_limits {
  double session_idle_min = 30;           // http.session_idle_min: a session unused this long ends
  double session_max_h = 12;              // http.session_max_h: a session ends this long after login
  int login_max_failures = 5;             // http.login_max_failures: failed logins per user name and
                                          // per address within the window before a lockout
  double login_window_s = 900;            // http.login_window_s: the window failures are counted in
  double login_lockout_s = 900;           // http.login_lockout_s: how long a locked key gets 429
  std::size_t login_tracked_max = 10000;  // http.login_tracked_max: user names and addresses
                                          // tracked at most, each (bounds the limiter's memory)
};

}  // namespace insoled::config
