#include "tests/server/hub/hub_fixture.hpp"

#include "db/postgres/hub_schema.hpp"
#include "server/base/host_clock.hpp"
#include "server/hub/hub_admin.hpp"
#include "tests/support/shared_postgres.hpp"

namespace insoled::test {

config::http_config hub_fixture::default_config() {
  config::http_config c;
  c.port = 0;
  c.web_root = std::string(INSOLED_SOURCE_DIR) + "/web";
  c.requests_per_s_per_token = 100000;
  c.max_body_bytes = 4 * 1024 * 1024;
  return c;
}

hub_fixture::hub_fixture(config::http_config cfg, std::size_t max_items)
    : url_(fresh_database()), cfg_(std::move(cfg)) {
  const double now = server::host_now_s();
  {
    db::pg::connection c(url_);
    db::pg::migrate_hub(c);
    server::hub::put_wearer_checked(c, {"w-a", "Anna", "patient", "Europe/Berlin", 1.64, "left+right 7", now});
    server::hub::put_wearer_checked(c, {"w-b", "Bert", "healthy", "UTC", 1.81, "", now});
    server::hub::put_wearer_checked(c, {"w-c", "Carla", "patient", "America/New_York", 1.58, "", now});
    server::hub::add_user_checked(c, "dr", "clinician", "dr-password", now, true);
    server::hub::add_user_checked(c, "nobody", "clinician", "nobody-password", now, true);
    server::hub::add_user_checked(c, "boss", "admin", "boss-password", now, true);
    server::hub::assign_checked(c, "dr", "w-a");
    clinician_token = server::hub::create_api_token(c, "dr", std::nullopt, now).token;
    stranger_token = server::hub::create_api_token(c, "nobody", std::nullopt, now).token;
    admin_token = server::hub::create_api_token(c, "boss", std::nullopt, now).token;
    for (const char* w : {"w-a", "w-b", "w-c"}) device_token[w] = server::hub::create_device_token(c, w, now);
  }
  pool_ = std::make_unique<db::pg::pool>(url_, 4);
  gate_ = std::make_unique<server::hub::pg_gate>(*pool_, cfg_.auth);
  store_ = std::make_unique<server::hub::pg_wearer_store>(*pool_);
  ingest_ = std::make_unique<server::hub::ingest_handler>(*pool_, max_items);
  server_ = std::make_unique<server::http::http_server>(cfg_, server::http::wearer_list{}, gate_.get(), "test-version",
                                                        0.01, server::http::hub_parts{store_.get(), ingest_.get()});
  server_->start();
}

hub_fixture::~hub_fixture() { server_->stop(); }

}  // namespace insoled::test
