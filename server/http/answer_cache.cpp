#include "server/http/answer_cache.hpp"

#include <algorithm>

namespace insoled::server::http {

std::shared_ptr<const std::string> answer_cache::find(const std::string& key, double now_s) const {
  if (!enabled()) return nullptr;
  std::lock_guard lock(mutex_);
  const auto it = entries_.find(key);
  if (it == entries_.end() || now_s - it->second.made_s >= ttl_s_ || now_s < it->second.made_s) return nullptr;
  return it->second.body;
}

void answer_cache::put(const std::string& key, std::shared_ptr<const std::string> body, double now_s) {
  if (!enabled()) return;
  std::lock_guard lock(mutex_);
  entries_[key] = {std::move(body), now_s};
  while (entries_.size() > max_entries_) {
    const auto oldest = std::min_element(entries_.begin(), entries_.end(), [](const auto& a, const auto& b) {
      return a.second.made_s < b.second.made_s;
    });
    entries_.erase(oldest);
  }
}

}  // namespace insoled::server::http
