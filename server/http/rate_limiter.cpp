#include "server/http/rate_limiter.hpp"

#include <algorithm>

namespace insoled::server::http {

rate_limiter::rate_limiter(double rate_per_s, double burst, std::size_t max_keys)
    : rate_per_s_(rate_per_s), burst_(burst), max_keys_(max_keys) {}

std::optional<double> rate_limiter::take(const std::string& key, double now_s) {
  std::lock_guard lock(mutex_);
  auto it = buckets_.find(key);
  if (it == buckets_.end()) {
    if (buckets_.size() >= max_keys_) {
      // Full buckets hold nothing worth keeping; drop them, or everything if none is full.
      std::erase_if(buckets_,
                    [&](const auto& kv) { return kv.second.tokens + (now_s - kv.second.t_s) * rate_per_s_ >= burst_; });
      if (buckets_.size() >= max_keys_) buckets_.clear();
    }
    it = buckets_.emplace(key, bucket{burst_, now_s}).first;
  }
  auto& b = it->second;
  b.tokens = std::min(burst_, b.tokens + std::max(0.0, now_s - b.t_s) * rate_per_s_);
  b.t_s = std::max(b.t_s, now_s);
  if (b.tokens >= 1) {
    b.tokens -= 1;
    return std::nullopt;
  }
  return (1 - b.tokens) / rate_per_s_;
}

}  // namespace insoled::server::http
