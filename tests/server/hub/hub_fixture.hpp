#pragma once
// A real hub in the test process: a private PostgreSQL (tests/support/shared_postgres.hpp), a
// fresh database migrated to the hub's schema, the hub's gate, store and ingest behind the real
// HTTP server on an ephemeral 127.0.0.1 port. Three wearers (w-a, w-b, w-c), a clinician "dr"
// following w-a only, another clinician "nobody" following none, an admin "boss", each with an API
// token, and a device token per wearer.

#include <map>
#include <memory>
#include <string>

#include "db/postgres/pg_pool.hpp"
#include "server/http/http_server.hpp"
#include "server/hub/ingest_handler.hpp"
#include "server/hub/pg_gate.hpp"
#include "server/hub/pg_wearer_store.hpp"

namespace insoled::test {

class hub_fixture {
 public:
  explicit hub_fixture(config::http_config cfg = default_config(), std::size_t max_items = 5000);
  ~hub_fixture();
  static config::http_config default_config();

  std::uint16_t port() const { return server_->port(); }
  const std::string& url() const { return url_; }
  db::pg::pool& pool() { return *pool_; }
  server::hub::pg_gate& gate() { return *gate_; }

  std::string clinician_token, stranger_token, admin_token;
  std::map<std::string, std::string> device_token;  // by wearer id

 private:
  std::string url_;
  config::http_config cfg_;
  std::unique_ptr<db::pg::pool> pool_;
  std::unique_ptr<server::hub::pg_gate> gate_;
  std::unique_ptr<server::hub::pg_wearer_store> store_;
  std::unique_ptr<server::hub::ingest_handler> ingest_;
  std::unique_ptr<server::http::http_server> server_;
};

}  // namespace insoled::test
