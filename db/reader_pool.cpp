#include "db/reader_pool.hpp"

namespace insoled::db {

reader_pool::reader_pool(std::string path, std::size_t max_idle) : path_(std::move(path)), max_idle_(max_idle) {}

std::unique_ptr<store_reader> reader_pool::take() {
  {
    std::lock_guard lock(mutex_);
    if (!idle_.empty()) {
      auto r = std::move(idle_.back());
      idle_.pop_back();
      return r;
    }
  }
  return std::make_unique<store_reader>(path_);
}

void reader_pool::give_back(std::unique_ptr<store_reader> r) {
  std::lock_guard lock(mutex_);
  if (idle_.size() < max_idle_) idle_.push_back(std::move(r));
}

}  // namespace insoled::db
