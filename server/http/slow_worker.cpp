#include "server/http/slow_worker.hpp"

#include "server/base/log.hpp"

namespace insoled::server::http {

slow_worker::slow_worker(std::size_t threads, std::size_t queue_max) : queue_max_(queue_max) {
  for (std::size_t i = 0; i < threads; ++i) threads_.emplace_back([this] { run(); });
}

slow_worker::~slow_worker() { stop(); }

bool slow_worker::submit(std::function<void()> job) {
  {
    std::lock_guard lock(mutex_);
    if (stopped_ || queue_.size() >= queue_max_) return false;
    queue_.push_back(std::move(job));
  }
  wake_.notify_one();
  return true;
}

void slow_worker::stop() {
  std::deque<std::function<void()>> dropped;
  {
    std::lock_guard lock(mutex_);
    if (stopped_ && threads_.empty()) return;
    stopped_ = true;
    dropped.swap(queue_);
  }
  wake_.notify_all();
  for (auto& t : threads_)
    if (t.joinable()) t.join();
  threads_.clear();
  // `dropped` goes here, outside the lock (a job's captures may be sessions).
}

std::size_t slow_worker::load() const {
  std::lock_guard lock(mutex_);
  return queue_.size() + running_;
}

void slow_worker::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] { return stopped_ || !queue_.empty(); });
    if (stopped_) return;
    auto job = std::move(queue_.front());
    queue_.pop_front();
    ++running_;
    lock.unlock();
    try {
      job();
    } catch (const std::exception& e) {
      log(log_level::error, "http: a slow request failed: ", e.what());
    }
    job = nullptr;  // its captures go before the lock is taken again
    lock.lock();
    --running_;
  }
}

}  // namespace insoled::server::http
