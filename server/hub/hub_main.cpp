#include "server/hub/hub_main.hpp"

#include <signal.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>

#include "db/postgres/hub_schema.hpp"
#include "db/postgres/pg_pool.hpp"
#include "server/base/host_clock.hpp"
#include "server/base/log.hpp"
#include "server/http/http_server.hpp"
#include "server/hub/hub_admin.hpp"
#include "server/hub/ingest_handler.hpp"
#include "server/hub/pg_gate.hpp"
#include "server/hub/pg_wearer_store.hpp"

namespace insoled::server::hub {

namespace {

std::string url_of(const config::http_config& h, std::uint16_t port) {
  const bool v6 = h.bind.find(':') != std::string::npos;
  return (h.tls_cert.empty() ? "http://" : "https://") + (v6 ? "[" + h.bind + "]" : h.bind) + ":" +
         std::to_string(port) + "/";
}

}  // namespace

int run_hub(const config::daemon_config& c) {
  set_log_level(c.logging.level);
  ::signal(SIGPIPE, SIG_IGN);
  if (c.hub.database_url.empty())
    throw std::runtime_error(
        "hub.database_url must be set (a libpq URI such as postgresql://insoled@127.0.0.1/insoled)");
  db::pg::pool pool(c.hub.database_url, c.hub.pool_size);
  std::optional<std::string> first_password;
  std::int64_t wearers = 0;
  try {
    db::pg::connection conn(c.hub.database_url);
    db::pg::migrate_hub(conn);
    first_password = ensure_hub_admin(conn, host_now_s());
    wearers = conn.run("SELECT count(*) FROM wearers").integer(0, 0);
  } catch (const db::pg::pg_error& e) {
    throw std::runtime_error("hub: " + std::string(e.what()));
  }
  pg_gate gate(pool, c.http.auth);
  pg_wearer_store store(pool);
  ingest_handler ingest(pool, c.hub.max_batch_items);
  http::http_server server(c.http, {}, &gate, INSOLED_VERSION, 0.01, http::hub_parts{&store, &ingest});
  server.start();
  log(log_level::info, "hub: ", wearers, " wearers in PostgreSQL, schema version ", db::pg::hub_schema_version,
      "; dashboard and ingest at ", url_of(c.http, server.port()));
  if (first_password)
    log(log_level::warning, "dashboard: ", url_of(c.http, server.port()), " — log in as admin with password ",
        *first_password);

  boost::asio::io_context io(1);
  boost::asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([](const boost::system::error_code& ec, int signal_number) {
    if (!ec) log(log_level::info, "hub: ", signal_number == SIGINT ? "SIGINT" : "SIGTERM", ", stopping");
  });
  io.run();
  server.stop();
  gate.flush();
  log(log_level::info, "hub: stopped");
  return 0;
}

}  // namespace insoled::server::hub
