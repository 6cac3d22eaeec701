#include "server/auth/login_limiter.hpp"

#include <algorithm>
#include <cmath>

namespace insoled::server::auth {

namespace {

constexpr std::size_t max_key_bytes = 256;

std::string_view cut(std::string_view key) { return key.substr(0, max_key_bytes); }

}  // namespace

login_limiter::login_limiter(const config::auth_limits& limits) : limits_(limits) {
  entries_.reserve(std::min<std::size_t>(limits_.login_tracked_max, 1024));
}

double login_limiter::forgotten_at_s(const entry& e) const {
  return std::max(e.locked_until_s, e.failures > 0 ? e.window_start_s + limits_.login_window_s : 0.0);
}

std::int64_t login_limiter::blocked_for_s(std::string_view key, double now_s) const {
  const auto it = entries_.find(std::string(cut(key)));
  if (it == entries_.end() || now_s >= it->second.locked_until_s) return 0;
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(it->second.locked_until_s - now_s)));
}

void login_limiter::make_room(double now_s) {
  std::erase_if(entries_, [&](const auto& kv) { return now_s >= forgotten_at_s(kv.second); });
  if (entries_.size() < limits_.login_tracked_max) return;
  const auto first = std::min_element(entries_.begin(), entries_.end(), [&](const auto& a, const auto& b) {
    return forgotten_at_s(a.second) < forgotten_at_s(b.second);
  });
  entries_.erase(first);
}

void login_limiter::failed(std::string_view key, double now_s) {
  std::string k(cut(key));
  auto it = entries_.find(k);
  if (it != entries_.end() && now_s >= forgotten_at_s(it->second)) it->second = entry{};
  if (it == entries_.end()) {
    if (entries_.size() >= limits_.login_tracked_max) make_room(now_s);
    it = entries_.emplace(std::move(k), entry{}).first;
  }
  entry& e = it->second;
  if (now_s < e.locked_until_s) return;  // attempts while locked are refused before they count
  if (e.failures == 0 || now_s >= e.window_start_s + limits_.login_window_s) {
    e.window_start_s = now_s;
    e.failures = 0;
  }
  if (++e.failures >= limits_.login_max_failures) {
    e.locked_until_s = now_s + limits_.login_lockout_s;
    e.failures = 0;
  }
}

void login_limiter::forget(std::string_view key) { entries_.erase(std::string(cut(key))); }

}  // namespace insoled::server::auth
