#include "server/http/connection_limits.hpp"

namespace insoled::server::http {

std::optional<connection_ticket> connection_limits::admit(const std::string& address) {
  std::lock_guard lock(mutex_);
  auto& mine = per_address_[address];
  if (total_ >= max_total_ || mine >= max_per_address_) {
    if (mine == 0) per_address_.erase(address);
    return std::nullopt;
  }
  ++total_;
  ++mine;
  return connection_ticket(shared_from_this(), address);
}

std::size_t connection_limits::open() const {
  std::lock_guard lock(mutex_);
  return total_;
}

void connection_limits::release(const std::string& address) {
  std::lock_guard lock(mutex_);
  --total_;
  const auto it = per_address_.find(address);
  if (it != per_address_.end() && --it->second == 0) per_address_.erase(it);
}

}  // namespace insoled::server::http
