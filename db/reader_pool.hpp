#pragma once
// A few store_readers on one file, handed to one request at a time. A reader whose query threw is
// dropped (the next lease opens a fresh one), so a database that appears, vanishes or is replaced
// is picked up.
//
// Threading: lease() from any thread; a lease is used by its thread only and returns the reader
// when destroyed. Lifetime: leases must not outlive the pool.

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "db/store_reader.hpp"

namespace insoled::db {

class reader_pool {
 public:
  // `max_idle`: readers kept open between requests.
  explicit reader_pool(std::string path, std::size_t max_idle = 4);

  // Runs f(reader) with a reader of its own; rethrows what f throws (and then closes that
  // reader). Throws sqlite_error when no reader can be opened.
  template <class F>
  auto with_reader(F&& f) {
    auto r = take();
    auto result = f(*r);  // on a throw, r is destroyed: the reader is closed, not returned
    give_back(std::move(r));
    return result;
  }

  const std::string& path() const { return path_; }

 private:
  std::unique_ptr<store_reader> take();
  void give_back(std::unique_ptr<store_reader> r);

  std::string path_;
  std::size_t max_idle_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<store_reader>> idle_;
};

}  // namespace insoled::db
