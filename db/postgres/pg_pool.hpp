#pragma once
// A bounded set of connections to one database for the hub's I/O threads: each caller gets a
// connection of its own for the length of one call. A connection whose call threw a lost-server
// error (pg_error::connection_lost) is closed, not returned, so that a restarted server is
// picked up by the next call.
//
// Threading: with() from any thread; at most `max_size` connections exist, further callers
// wait for one (up to wait_s, then pg_error "53300"). Lifetime: calls must end before the pool.

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "db/postgres/pg_connection.hpp"
#include "db/postgres/pg_error.hpp"

namespace insoled::db::pg {

class pool {
 public:
  pool(std::string url, std::size_t max_size = 8, double wait_s = 5);

  template <class F>
  auto with(F&& f) {
    auto c = take();
    try {
      auto r = f(*c);
      give_back(std::move(c));
      return r;
    } catch (const pg_error& e) {
      if (e.connection_lost() || !c->ok()) c.reset();
      give_back(std::move(c));
      throw;
    } catch (...) {
      give_back(std::move(c));
      throw;
    }
  }

  const std::string& url() const { return url_; }

 private:
  std::unique_ptr<connection> take();
  void give_back(std::unique_ptr<connection> c);  // null: one fewer open

  std::string url_;
  std::size_t max_size_;
  double wait_s_;
  std::mutex mutex_;
  std::condition_variable freed_;
  std::vector<std::unique_ptr<connection>> idle_;
  std::size_t open_ = 0;  // idle and leased
};

}  // namespace insoled::db::pg
