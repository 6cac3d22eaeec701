#pragma once
// The hub's wearer_store over PostgreSQL (db/postgres/hub_records.hpp): every wearer the hub
// holds, their records as the homes sent them, their last status. Who sees whom: an admin all
// wearers, a clinician those assigned to them (table assignments); anyone else none.
//
// The wearers list is one query: the page, its order (today's and the week's walking against the
// wearer's baseline, computed in SQL with the same definitions as overview_of in
// server/http/wearer_store.hpp) and the total.
//
// Threading: any I/O thread at once (a connection of the pool each). Lifetime: `pool` outlives
// this. Errors: pg_error (the routes answer 503).

#include <map>
#include <mutex>
#include <string>

#include "core/daily/time_zone.hpp"
#include "db/postgres/pg_pool.hpp"
#include "server/http/wearer_store.hpp"

namespace insoled::server::hub {

class pg_wearer_store final : public http::wearer_store {
 public:
  explicit pg_wearer_store(db::pg::pool& pool) : pool_(pool) {}

  std::optional<http::wearer_view> find(std::string_view id, const http::caller& who) override;
  http::wearer_list_page list(const http::wearer_list_query& q, const http::caller& who, double now_s) override;
  std::vector<core::daily_summary> summaries(const http::wearer_view& w, core::civil_date first,
                                             core::civil_date last) override;
  std::vector<core::episode> episodes(const http::wearer_view& w, const db::episode_page_query& q) override;
  std::optional<core::episode> in_progress(const http::wearer_view& w) override;
  std::vector<core::gap> gaps(const http::wearer_view& w, double from_t_s, double to_t_s) override;
  // The home's last status document with "uplink": {"received_t_s", "age_s"}; without one, the
  // same shape with link.state "unknown".
  nlohmann::json status(const http::wearer_view& w, double now_s) override;

 private:
  // The zone by name, loaded once (UTC for a name that cannot be loaded).
  core::time_zone zone(const std::string& name);

  db::pg::pool& pool_;
  std::mutex zones_mutex_;
  std::map<std::string, core::time_zone> zones_;
};

}  // namespace insoled::server::hub
