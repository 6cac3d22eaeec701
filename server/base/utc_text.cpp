#include "server/base/utc_text.hpp"

#include <chrono>
#include <cmath>
#include <ctime>

namespace insoled::server {

std::string utc_text(double t_s) {
  const auto t = static_cast<std::time_t>(std::floor(t_s));
  std::tm tm{};
  gmtime_r(&t, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return b;
}

std::string utc_now() {
  return utc_text(std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count());
}

}  // namespace insoled::server
