#pragma once
// A few threads of their own for the requests that take CPU for long (Argon2id: a login, a
// password set by an admin, ~0.2 s and 64 MiB each), so that the I/O threads keep answering every
// other request meanwhile. The queue is bounded: submit() refuses a job when `queue_max` wait
// already (the session answers 503 with Retry-After).
//
// Threading: submit() from any thread; jobs run on the worker's threads, one at a time per
// thread, in the order submitted. Lifetime: stop() (or the destructor) drops the jobs still
// waiting and joins the threads after the running ones end; a job must hand its result back
// (post to a strand) and keep alive what it uses.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace insoled::server::http {

class slow_worker {
 public:
  // REQUIRES: threads >= 1.
  slow_worker(std::size_t threads, std::size_t queue_max);
  ~slow_worker();
  slow_worker(const slow_worker&) = delete;
  slow_worker& operator=(const slow_worker&) = delete;

  // False (and `job` dropped) when the queue is full or the worker stopped.
  bool submit(std::function<void()> job);
  void stop();

  // Jobs waiting plus running (any thread; for tests and the log).
  std::size_t load() const;

 private:
  void run();

  const std::size_t queue_max_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> queue_;
  std::size_t running_ = 0;
  bool stopped_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace insoled::server::http
