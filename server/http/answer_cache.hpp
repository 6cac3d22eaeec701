#pragma once
// Recent answer bodies by key, each reused for at most ttl_s after it was made: the daily
// summaries that every dashboard asks for again and again are read from SQLite and written as
// JSON once per ttl_s, not once per request (http.summaries_cache_s, default 1 s; 0: off). An
// answer is thus at most ttl_s older than the store, as if the request had come that much
// earlier. Authentication, rate limits and the access log happen before it, for every request.
//
// Bounded: at most max_entries keys (the keys hold peer-chosen dates); the oldest goes first.
// Threading: every method from any thread (one mutex, held for a map lookup).

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace insoled::server::http {

class answer_cache {
 public:
  answer_cache(double ttl_s, std::size_t max_entries) : ttl_s_(ttl_s), max_entries_(max_entries) {}

  // The body stored under `key` less than ttl_s before now_s, or null.
  std::shared_ptr<const std::string> find(const std::string& key, double now_s) const;
  void put(const std::string& key, std::shared_ptr<const std::string> body, double now_s);
  bool enabled() const { return ttl_s_ > 0; }

 private:
  struct entry {
    std::shared_ptr<const std::string> body;
    double made_s = 0;
  };
  const double ttl_s_;
  const std::size_t max_entries_;
  mutable std::mutex mutex_;
  std::map<std::string, entry> entries_;
};

}  // namespace insoled::server::http
