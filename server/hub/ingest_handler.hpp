#pragma once
// POST /api/v1/ingest at the hub (docs/hub.md, "The ingest protocol"): a home's batch of
// episodes, gaps and daily summaries (each with the home's outbox id), its episode in progress
// and its status, written for the device token's wearer in one PostgreSQL transaction of
// idempotent upserts. The answer names the ids stored (the home deletes exactly those from its
// outbox) and the ids rejected as malformed, each with the reason (the home counts and drops
// them: they would never be stored).
//
// Bounded: the body by http.max_body_bytes (413 before this runs), the items by
// hub.max_batch_items (413). Errors: api_error 400 (not a batch), 413, 503 with Retry-After when
// PostgreSQL cannot be written (nothing was stored; the home retries the same batch).
//
// Threading: handle() from any I/O thread at once. Lifetime: `pool` outlives this.

#include <cstddef>

#include "db/postgres/pg_pool.hpp"
#include "server/http/ingest_route.hpp"

namespace insoled::server::hub {

class ingest_handler final : public http::ingest_route {
 public:
  ingest_handler(db::pg::pool& pool, std::size_t max_items) : pool_(pool), max_items_(max_items) {}
  http::response handle(const http::request& req, const http::caller& who, std::string_view remote_address,
                        double now_s) override;

 private:
  db::pg::pool& pool_;
  std::size_t max_items_;
};

}  // namespace insoled::server::hub
