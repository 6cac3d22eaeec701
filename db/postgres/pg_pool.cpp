#include "db/postgres/pg_pool.hpp"

namespace insoled::db::pg {

pool::pool(std::string url, std::size_t max_size, double wait_s)
    : url_(std::move(url)), max_size_(max_size < 1 ? 1 : max_size), wait_s_(wait_s) {}

std::unique_ptr<connection> pool::take() {
  std::unique_lock lock(mutex_);
  const bool got = freed_.wait_for(lock, std::chrono::duration<double>(wait_s_),
                                   [&] { return !idle_.empty() || open_ < max_size_; });
  if (!got) throw pg_error("postgres: all " + std::to_string(max_size_) + " connections of the pool are busy", "53300");
  if (!idle_.empty()) {
    auto c = std::move(idle_.back());
    idle_.pop_back();
    if (c->ok()) return c;
    --open_;  // broken while idle (the server restarted): open a new one below
  }
  ++open_;
  lock.unlock();
  try {
    return std::make_unique<connection>(url_);
  } catch (...) {
    std::lock_guard relock(mutex_);
    --open_;
    freed_.notify_one();
    throw;
  }
}

void pool::give_back(std::unique_ptr<connection> c) {
  {
    std::lock_guard lock(mutex_);
    if (c && c->ok())
      idle_.push_back(std::move(c));
    else
      --open_;
  }
  freed_.notify_one();
}

}  // namespace insoled::db::pg
