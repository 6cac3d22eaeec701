#pragma once
// Requests per second per key (a token or a session): a token bucket of `burst` requests
// refilled at `rate_per_s`. Thread-safe; memory bounded by `max_keys` (the stalest go first).

#include <cstddef>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>

namespace insoled::server::http {

class rate_limiter {
 public:
  // REQUIRES: rate_per_s > 0, burst >= 1.
  rate_limiter(double rate_per_s, double burst, std::size_t max_keys = 10000);

  // Takes one request for `key` at now_s; nothing when allowed, else the seconds until it would be.
  std::optional<double> take(const std::string& key, double now_s);

 private:
  struct bucket {
    double tokens;
    double t_s;
  };
  double rate_per_s_, burst_;
  std::size_t max_keys_;
  std::mutex mutex_;
  std::unordered_map<std::string, bucket> buckets_;
};

}  // namespace insoled::server::http
