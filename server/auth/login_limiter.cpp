#include "server/auth/login_limiter.hpp"

#include <algorithm>
#include <cmath>

namespace insoled::server::auth {

namespace {

std::string_view cut(std::string_view key) { return key.substr(0, max_limiter_key_bytes); }

}  // namespace

double forgotten_at_s(const failure_count& e, const config::auth_limits& limits) {
  return std::max(e.locked_until_s, e.failures > 0 ? e.window_start_s + limits.login_window_s : 0.0);
}

void count_failure(failure_count& e, double now_s, const config::auth_limits& limits) {
  if (now_s >= forgotten_at_s(e, limits)) e = failure_count{};
  if (now_s < e.locked_until_s) return;  // attempts while locked are refused before they count
  if (e.failures == 0 || now_s >= e.window_start_s + limits.login_window_s) {
    e.window_start_s = now_s;
    e.failures = 0;
  }
  if (++e.failures >= limits.login_max_failures) {
    e.locked_until_s = now_s + limits.login_lockout_s;
    e.failures = 0;
  }
}

std::int64_t blocked_for_s(const failure_count& e, double now_s) {
  if (now_s >= e.locked_until_s) return 0;
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(e.locked_until_s - now_s)));
}

login_limiter::login_limiter(const config::auth_limits& limits) : limits_(limits) {
  entries_.reserve(std::min<std::size_t>(limits_.login_tracked_max, 1024));
}

std::int64_t login_limiter::blocked_for_s(std::string_view key, double now_s) const {
  const auto it = entries_.find(std::string(cut(key)));
  return it == entries_.end() ? 0 : auth::blocked_for_s(it->second, now_s);
}

void login_limiter::make_room(double now_s) {
  std::erase_if(entries_, [&](const auto& kv) { return now_s >= forgotten_at_s(kv.second, limits_); });
  if (entries_.size() < limits_.login_tracked_max) return;
  const auto first = std::min_element(entries_.begin(), entries_.end(), [&](const auto& a, const auto& b) {
    return forgotten_at_s(a.second, limits_) < forgotten_at_s(b.second, limits_);
  });
  entries_.erase(first);
}

void login_limiter::failed(std::string_view key, double now_s) {
  std::string k(cut(key));
  auto it = entries_.find(k);
  if (it == entries_.end()) {
    if (entries_.size() >= limits_.login_tracked_max) make_room(now_s);
    it = entries_.emplace(std::move(k), entry{}).first;
  }
  count_failure(it->second, now_s, limits_);
}

void login_limiter::forget(std::string_view key) { entries_.erase(std::string(cut(key))); }

}  // namespace insoled::server::auth
