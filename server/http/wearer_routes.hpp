#pragma once
// The wearer routes of REST API v1 (docs/api.md): /wearers, /wearers/{id}/status, /episodes,
// /gaps, /summaries/daily, over a wearer_store (the home's SQLite or the hub's PostgreSQL). Every
// read of a wearer's data is written to the access log. A wearer the caller may not see is a
// 404, as an unknown one.
//
// Threading: handle() from any I/O thread at once.
// Errors: api_error (400 naming the parameter, 404, 405, 406, 503 when the store cannot be read).

#include <string>
#include <string_view>
#include <vector>

#include "server/http/access_gate.hpp"
#include "server/http/answer_cache.hpp"
#include "server/http/http_types.hpp"
#include "server/http/wearer_store.hpp"

namespace insoled::server::http {

class wearer_routes {
 public:
  // Lifetime: `store` and `gate` must outlive this.
  // `summaries_cache_s`: how long a JSON answer of /summaries/daily is reused (answer_cache.hpp).
  wearer_routes(wearer_store& store, access_gate& gate, double summaries_cache_s = 0);

  // `segments`: the path after /api/v1/, split at '/' ("wearers", "{id}", ...).
  response handle(const request& req, const std::vector<std::string_view>& segments, std::string_view query,
                  const caller& who, std::string_view remote_address, double now_s);

 private:
  response wearers(const request& req, std::string_view query, const caller& who, double now_s);
  response status(const request& req, const wearer_view& w, std::string_view query, double now_s);
  response episodes(const request& req, const wearer_view& w, std::string_view query, double now_s);
  response gaps(const request& req, const wearer_view& w, std::string_view query, double now_s);
  response summaries(const request& req, const wearer_view& w, std::string_view query, double now_s);

  wearer_store& store_;
  access_gate& gate_;
  answer_cache summaries_cache_;
};

}  // namespace insoled::server::http
