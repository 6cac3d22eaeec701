#pragma once
// What the server knows of one wearer: identity, zone, live status and store. The home daemon
// serves one (its list, with the status board and the SQLite readers); the clinic hub makes one
// per request from PostgreSQL (server/hub), without board or readers.
//
// Built with designated initialisers (`{.id = ..., .name = ...}`) or member by member, never by
// position: a field added in the middle would shift the others silently (several are strings or
// doubles next to each other).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/daily/time_zone.hpp"
#include "db/episode_writer.hpp"
#include "db/reader_pool.hpp"
#include "server/link/status_board.hpp"

namespace insoled::server::http {

struct wearer_view {
  std::string id;     // in every path and export row
  std::string name;   // label
  std::string group;  // "healthy" or "patient"
  core::time_zone tz = core::time_zone::utc();
  double lag_s = 0;      // how far the live state lags the insole (the post-filter's hold-back)
  double max_lag_s = 0;  // the longest it lags: lag_s, or more while the step veto holds a pause
  // Lifetime: both must outlive the server. At home status is never null and store is null
  // without storage (sqlite_wearer_store reads through them); at the hub both are null.
  const status_board* status = nullptr;
  db::reader_pool* store = nullptr;
  double height_m = 0;  // 0: not known
  // The storage thread's state (the status's "storage"); empty at the hub and without storage.
  // Thread-safe, quick (a mutex, never SQLite).
  std::function<db::writer_stats()> storage{};
};

using wearer_list = std::vector<wearer_view>;

inline const wearer_view* find_wearer(const wearer_list& all, std::string_view id) {
  for (const auto& w : all)
    if (w.id == id) return &w;
  return nullptr;
}

}  // namespace insoled::server::http
