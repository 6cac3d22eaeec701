#pragma once
// The home daemon's wearer_store: the wearers it serves (one), their status boards, and their
// SQLite files read through each wearer's db::reader_pool (read-only connections beside the
// storage thread). Every user sees every wearer here (the home has no assignments).
//
// Threading: any I/O thread at once. Lifetime: `wearers` (their boards and pools) outlive this.
// Errors: api_error 503 for a wearer without storage; sqlite_error from a read.

#include <string>

#include "server/http/wearer_store.hpp"

namespace insoled::server::http {

class sqlite_wearer_store final : public wearer_store {
 public:
  sqlite_wearer_store(const wearer_list& wearers, std::string version)
      : wearers_(wearers), version_(std::move(version)) {}

  std::optional<wearer_view> find(std::string_view id, const caller& who) override;
  wearer_list_page list(const wearer_list_query& q, const caller& who, double now_s) override;
  std::vector<core::daily_summary> summaries(const wearer_view& w, core::civil_date first,
                                             core::civil_date last) override;
  std::vector<core::episode> episodes(const wearer_view& w, const db::episode_page_query& q) override;
  std::optional<core::episode> in_progress(const wearer_view& w) override;
  std::vector<core::gap> gaps(const wearer_view& w, double from_t_s, double to_t_s) override;
  nlohmann::json status(const wearer_view& w, double now_s) override;

 private:
  const wearer_list& wearers_;
  std::string version_;
};

}  // namespace insoled::server::http
