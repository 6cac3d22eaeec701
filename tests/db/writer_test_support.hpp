#pragma once
// For tests of the storage thread: its log collected, options that make it retry and give up
// fast, and a bounded wait on a condition.

#include <chrono>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "db/episode_writer.hpp"

namespace insoled::test {

// Collects log lines from the writer thread.
struct log_lines {
  std::mutex m;
  std::vector<std::string> lines;
  db::log_sink sink() {
    return [this](db::log_level, const std::string& l) {
      std::lock_guard g(m);
      lines.push_back(l);
    };
  }
  bool contains(const std::string& s) {
    std::lock_guard g(m);
    for (const auto& l : lines)
      if (l.find(s) != std::string::npos) return true;
    return false;
  }
};

inline db::writer_options fast_options(log_lines& log) {
  db::writer_options o;
  o.max_batch_delay_s = 0.01;
  o.retry_initial_s = 0.02;
  o.retry_max_s = 0.1;
  o.shutdown_timeout_s = 0.3;
  o.store.busy_timeout_ms = 20;
  o.log = log.sink();
  return o;
}

// Polls `pred` every 5 ms until it holds (true) or `seconds` pass (false).
inline bool wait_for(const std::function<bool()>& pred, double seconds = 10) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<int>(seconds * 1000));
  while (std::chrono::steady_clock::now() < until) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return pred();
}

}  // namespace insoled::test
