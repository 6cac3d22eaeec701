#pragma once
// Failed logins counted per key (a user name, or a peer address), with a lockout, in bounded
// memory. Pure logic: time is passed in.
//
// Policy: a key's failures are counted in a window that starts at its first failure and lasts
// login_window_s; the login_max_failures-th failure inside it locks the key for login_lockout_s,
// after which its count starts from zero. A key whose window and lockout have both passed is
// forgotten. At most login_tracked_max keys are held: a new key when full first drops the
// forgotten ones, then the key that would be forgotten first (so a locked key goes only after
// every key that is not). Keys are cut to 256 bytes.
//
// Threading: not thread-safe (auth_service holds it under its lock).

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>

#include "config/auth_limits.hpp"

namespace insoled::server::auth {

class login_limiter {
 public:
  explicit login_limiter(const config::auth_limits& limits);

  // Whole seconds (rounded up) until `key` may try again; 0 when it may now.
  std::int64_t blocked_for_s(std::string_view key, double now_s) const;
  // Counts one failure of `key`.
  void failed(std::string_view key, double now_s);
  // Forgets `key` (after a successful login of that user).
  void forget(std::string_view key);
  std::size_t tracked() const { return entries_.size(); }

 private:
  struct entry {
    double window_start_s = 0;
    int failures = 0;
    double locked_until_s = 0;
  };
  double forgotten_at_s(const entry& e) const;
  void make_room(double now_s);

  config::auth_limits limits_;
  std::unordered_map<std::string, entry> entries_;
};

}  // namespace insoled::server::auth
