#pragma once
// Open connections counted in all and per remote address (http.max_connections,
// http.max_connections_per_address); a connection holds its ticket for as long as it lives.
// Thread-safe.

#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>

namespace insoled::server::http {

class connection_limits;

// Releases its place when destroyed (move-only).
class connection_ticket {
 public:
  connection_ticket() = default;
  connection_ticket(std::shared_ptr<connection_limits> owner, std::string address)
      : owner_(std::move(owner)), address_(std::move(address)) {}
  connection_ticket(connection_ticket&&) noexcept = default;
  connection_ticket& operator=(connection_ticket&& o) noexcept {
    release();
    owner_ = std::move(o.owner_);
    address_ = std::move(o.address_);
    return *this;
  }
  ~connection_ticket() { release(); }
  const std::string& address() const { return address_; }

 private:
  void release();
  std::shared_ptr<connection_limits> owner_;
  std::string address_;
};

class connection_limits : public std::enable_shared_from_this<connection_limits> {
 public:
  connection_limits(std::size_t max_total, std::size_t max_per_address)
      : max_total_(max_total), max_per_address_(max_per_address) {}

  // A ticket, or nothing when a limit is reached. REQUIRES: made with make_shared.
  std::optional<connection_ticket> admit(const std::string& address);
  std::size_t open() const;

 private:
  friend class connection_ticket;
  void release(const std::string& address);

  std::size_t max_total_, max_per_address_;
  mutable std::mutex mutex_;
  std::size_t total_ = 0;
  std::unordered_map<std::string, std::size_t> per_address_;
};

inline void connection_ticket::release() {
  if (owner_) owner_->release(address_);
  owner_.reset();
}

}  // namespace insoled::server::http
