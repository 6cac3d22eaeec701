#pragma once
// What the wearer routes read, over two stores: the home daemon's SQLite file and status board
// (sqlite_wearer_store.hpp) and the clinic hub's PostgreSQL (server/hub/pg_wearer_store.hpp).
// The routes, their parameters, their JSON and their exports are one piece of code over both.
//
// Who sees whom is the store's answer: find() and list() return only the wearers `who` may see
// (at home: the one wearer, to every user; at the hub: an admin sees all, a clinician the
// wearers assigned to them), so an unassigned wearer is a 404 exactly like an unknown one.
//
// Threading: every method from any I/O thread at once. Errors: anything but api_error thrown by
// a read means the store cannot be read (the routes answer 503 with Retry-After).

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/daily/civil_date.hpp"
#include "core/daily/daily_summary.hpp"
#include "core/daily/episode.hpp"
#include "db/store_reader.hpp"
#include "server/http/access_gate.hpp"
#include "server/http/wearer_view.hpp"

namespace insoled::server::http {

// The walking of a wearer's recent days against their own baseline, for the wearers list.
// Days are the wearer's local days; "week" is today-6 .. today, "baseline" today-13 .. today-7.
struct walking_overview {
  std::string today;                                       // local date, YYYY-MM-DD
  std::optional<double> today_walking_s;                   // today's (partial) summary
  std::array<std::optional<double>, 7> last_7d_walking_s;  // today-6 .. today; empty: no summary
  std::array<bool, 7> last_7d_valid{};                     // those days' `valid`
  std::optional<double> week_walking_s;                    // mean walking_s of the week's valid days
  std::optional<double> baseline_walking_s;                // mean walking_s of the baseline's valid days
  int invalid_days_7d = 0;                                 // of today-7 .. today-1: days missing or not valid
};

// The state of the moment, as the wearers list shows it.
struct live_summary {
  std::string link;                  // link_state's name; "unknown" when never heard of
  std::optional<std::string> state;  // the current state's name
  std::optional<double> last_sample_t_s;
  std::optional<double> status_age_s;  // hub: seconds since the home's last status; home: none
};

struct wearer_row {
  wearer_view wearer;
  live_summary live;
  walking_overview walking;
};

enum class wearer_sort { name, id, walking_today, today_vs_baseline, week_vs_baseline, invalid_days, last_sample };

// A row's place in the list's order, what a cursor holds (keyset paging: the next page is the
// rows after this place, however many came before).
struct list_position {
  std::optional<double> key;  // the numeric sorts' key; empty: missing (last either way)
  std::string name;           // sort by name
  std::string id;             // the tie-break (and the key of sort by id)
};

struct wearer_list_query {
  std::size_t limit = 100;  // 1..1000
  wearer_sort sort = wearer_sort::name;
  bool descending = false;             // ties and missing values: by id, missing values last either way
  std::optional<list_position> after;  // the cursor: rows strictly after this place
};

struct wearer_list_page {
  std::vector<wearer_row> rows;
  std::size_t total = 0;  // wearers `who` may see
  bool more = false;      // rows follow the page
};

class wearer_store {
 public:
  virtual ~wearer_store() = default;

  // The wearer with `id`, when `who` may see it.
  virtual std::optional<wearer_view> find(std::string_view id, const caller& who) = 0;
  // One page of the wearers `who` may see, sorted as asked, with `now_s` deciding "today".
  virtual wearer_list_page list(const wearer_list_query& q, const caller& who, double now_s) = 0;

  virtual std::vector<core::daily_summary> summaries(const wearer_view& w, core::civil_date first,
                                                     core::civil_date last) = 0;
  // Closed episodes matching q (q.limit of them at most), newest start first.
  virtual std::vector<core::episode> episodes(const wearer_view& w, const db::episode_page_query& q) = 0;
  virtual std::optional<core::episode> in_progress(const wearer_view& w) = 0;
  virtual std::vector<core::gap> gaps(const wearer_view& w, double from_t_s, double to_t_s) = 0;
  // The body of GET /wearers/{id}/status.
  virtual nlohmann::json status(const wearer_view& w, double now_s) = 0;
};

// The overview of `days` (any order; other days are ignored) for the local date `today`.
walking_overview overview_of(const std::vector<core::daily_summary>& days, core::civil_date today);
// The order of the wearers list; `a` before `b`. The numeric sorts' keys: walking_today (0 when
// missing), today_vs_baseline, week_vs_baseline, invalid_days, last_sample.
list_position position_of(const wearer_row& r, const wearer_list_query& q);
bool comes_before(const list_position& a, const list_position& b, const wearer_list_query& q);
bool comes_before(const wearer_row& a, const wearer_row& b, const wearer_list_query& q);
// today_walking_s / baseline, week / baseline; empty without a baseline (or a zero one).
std::optional<double> today_vs_baseline(const walking_overview& o);
std::optional<double> week_vs_baseline(const walking_overview& o);

}  // namespace insoled::server::http
