// The home's uplink against a real hub over a real PostgreSQL: the outbox drains into the hub,
// the hub's copy equals the home's SQLite record, an outage is retried and loses nothing, a
// record written again while queued is sent again.
#include <arpa/inet.h>
#include <chrono>
#include <netinet/in.h>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

#include <gtest/gtest.h>

#include "db/episode_store.hpp"
#include "db/outbox.hpp"
#include "db/postgres/hub_records.hpp"
#include "server/base/host_clock.hpp"
#include "server/uplink/hub_url.hpp"
#include "server/uplink/uplink_batch.hpp"
#include "server/uplink/uplink_sender.hpp"
#include "tests/server/hub/hub_fixture.hpp"
#include "tests/server/hub/record_compare.hpp"
#include "tests/support/eventually.hpp"
#include "tests/support/loopback_port.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/test_episode.hpp"

namespace insoled::test {
namespace {

using namespace std::chrono_literals;
using server::uplink::parse_hub_url;

core::episode ep(core::state s, double start, double end, long steps) {
  return ::insoled::test::test_episode(s, start, end, steps, 0.625);
}

// A home's SQLite record of `n` episodes (with gaps and summaries), uplink on.
void store_day(const std::string& path, int n, double t0) {
  db::episode_store store(path);
  db::set_uplink(store.db(), true);
  std::vector<db::store_item> items;
  for (int i = 0; i < n; ++i) {
    items.emplace_back(ep(i % 3 == 0   ? core::state::walking
                          : i % 3 == 1 ? core::state::standing
                                       : core::state::off_feet,
                          t0 + 30.0 * i, t0 + 30.0 * i + 29.5, i % 3 == 0 ? 40 : 0));
    if (i % 50 == 49) items.emplace_back(core::gap{t0 + 30.0 * i + 29.5, t0 + 30.0 * i + 30});
  }
  store.write(items);
  store.recompute_summaries(core::time_zone::utc(), core::time_zone::utc().local_date(t0),
                            core::time_zone::utc().local_date(t0 + 30.0 * n));
}

config::uplink_config uplink_to(std::uint16_t port, const std::string& token) {
  config::uplink_config u;
  u.url = "http://127.0.0.1:" + std::to_string(port);
  u.token = token;
  u.retry_initial_s = 0.05;
  u.retry_max_s = 0.2;
  u.status_interval_s = 0.1;
  u.timeout_s = 5;
  u.max_batch_items = 200;
  u.max_batch_bytes = 60000;
  return u;
}

server::http::wearer_view home_view(const std::string& id) {
  server::http::wearer_view w;
  w.id = id;
  w.name = "home";
  w.group = "patient";
  w.lag_s = 0.69;
  w.max_lag_s = 2.79;
  return w;
}

void expect_same_record(hub_fixture& hub, const std::string& wearer, const std::string& path) {
  hub.pool().with([&](db::pg::connection& c) { return test::expect_same_record(c, wearer, path); });
}

TEST(hub_url, parses_what_the_uplink_can_reach) {
  auto u = parse_hub_url("http://127.0.0.1:8090");
  ASSERT_TRUE(u);
  EXPECT_EQ(u->host, "127.0.0.1");
  EXPECT_EQ(u->port, 8090);
  EXPECT_EQ(u->prefix, "");
  u = parse_hub_url("https://hub.clinic.example/insoled/");
  ASSERT_TRUE(u);
  EXPECT_TRUE(u->tls);
  EXPECT_EQ(u->port, 443);
  EXPECT_EQ(u->prefix, "/insoled");
  u = parse_hub_url("http://[::1]:9000");
  ASSERT_TRUE(u);
  EXPECT_EQ(u->host, "::1");
  for (const char* bad :
       {"ftp://x", "http://", "http://h:0", "http://h:70000", "http://h:12x", "hub:80", "http://h/?q"})
    EXPECT_FALSE(parse_hub_url(bad)) << bad;
}

TEST(uplink_batch, stays_within_its_bytes_and_reads_the_answer) {
  std::vector<db::outbox_entry> rows;
  for (int i = 0; i < 100; ++i) rows.push_back({i + 1, 3, ep(core::state::walking, 100.0 * i, 100.0 * i + 50, 9)});
  rows.push_back({200, 0, std::monostate{}});
  const auto b = server::uplink::build_batch(rows, std::nullopt, nullptr, 1.5, 8000);
  EXPECT_TRUE(b.full);
  EXPECT_LE(b.body.size(), 8000u);
  EXPECT_GT(b.sent.size(), 10u);
  EXPECT_LT(b.sent.size(), 100u);
  EXPECT_TRUE(b.vanished.empty());  // not reached
  const auto a = server::uplink::read_answer(R"({"stored":[1,2,999],"rejected":[{"id":3,"error":"bad"}]})", b.sent);
  ASSERT_EQ(a.stored.size(), 2u);
  EXPECT_EQ(a.stored[0], (server::uplink::row_version{1, 3}));
  ASSERT_EQ(a.rejected.size(), 1u);
  EXPECT_EQ(a.reasons[0], "bad");
  EXPECT_THROW(server::uplink::read_answer("<html>", b.sent), std::runtime_error);
  const auto all = server::uplink::build_batch(rows, std::nullopt, nullptr, 1.5, 1 << 20);
  EXPECT_FALSE(all.full);
  EXPECT_EQ(all.sent.size(), 100u);
  EXPECT_EQ(all.vanished.size(), 1u);
}

TEST(uplink, the_outbox_drains_into_the_hub_and_the_copies_are_equal) {
  hub_fixture hub;
  temp_dir dir;
  const auto path = dir.file("home.db");
  store_day(path, 1500, 1.7e9);
  server::status_board board(server::host_now_s(), "simulator", "ann");
  server::uplink::uplink_sender sender(uplink_to(hub.port(), hub.device_token["w-b"]), path, &board,
                                       home_view("home-1"), "test");
  ASSERT_TRUE(eventually([&] { return sender.counters().outbox_rows == 0; }, 60s)) << sender.counters().last_error;
  EXPECT_EQ(sender.counters().items_rejected, 0u);
  expect_same_record(hub, "w-b", path);
  // The live status arrives too.
  ASSERT_TRUE(eventually(
      [&] { return hub.pool().with([](db::pg::connection& c) { return db::pg::get_status(c, "w-b").has_value(); }); },
      10s));
  // A summary written again after it was sent goes again, and only the hub's copy changes.
  const auto sent_before = sender.counters().items_stored;
  {
    db::episode_store store(path);
    std::vector<db::store_item> more = {ep(core::state::walking, 1.7e9 + 30 * 1500, 1.7e9 + 30 * 1500 + 600, 900)};
    store.write(more);
    store.recompute_summaries(core::time_zone::utc(), core::time_zone::utc().local_date(1.7e9 + 30 * 1500),
                              core::time_zone::utc().local_date(1.7e9 + 30 * 1500));
  }
  ASSERT_TRUE(eventually(
      [&] {
        const auto u = sender.counters();
        return u.outbox_rows == 0 && u.items_stored >= sent_before + 2;  // the episode and the day again
      },
      30s));
  sender.stop();
  expect_same_record(hub, "w-b", path);
}

TEST(uplink, an_outage_is_retried_with_backoff_and_keeps_everything_queued) {
  const auto port = free_loopback_port();  // nothing listens there
  temp_dir dir;
  const auto path = dir.file("home.db");
  store_day(path, 300, 1.71e9);
  server::status_board board(server::host_now_s(), "simulator", "ann");
  server::uplink::uplink_sender sender(uplink_to(port, "insoled_dev_x"), path, &board, home_view("home-2"), "test");
  ASSERT_TRUE(eventually([&] { return sender.counters().posts_failed >= 3; }, 20s));
  EXPECT_TRUE(sender.counters().failing);
  EXPECT_NE(sender.counters().last_error.find("connect"), std::string::npos) << sender.counters().last_error;
  EXPECT_EQ(sender.counters().items_stored, 0u);
  {
    db::connection c(path);
    EXPECT_GT(db::outbox_size(c), 300);  // every record still queued
  }
  const auto t0 = std::chrono::steady_clock::now();
  sender.stop();  // bounded
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 6s);
}

TEST(uplink, a_hub_that_comes_back_gets_everything_once) {
  const auto port = free_loopback_port();
  auto cfg = hub_fixture::default_config();
  cfg.port = port;
  temp_dir dir;
  const auto path = dir.file("home.db");
  store_day(path, 400, 1.72e9);
  server::status_board board(server::host_now_s(), "simulator", "ann");
  auto hub = std::make_unique<hub_fixture>(cfg);
  const auto token = hub->device_token["w-a"];
  const auto url = hub->url();
  // Half the record arrives, then the hub's server goes away.
  auto u = uplink_to(port, token);
  u.max_batch_items = 50;
  auto sender = std::make_unique<server::uplink::uplink_sender>(u, path, &board, home_view("home-3"), "test");
  ASSERT_TRUE(eventually([&] { return sender->counters().items_stored >= 100; }, 30s));
  sender->stop();
  sender.reset();
  hub.reset();
  // More is stored meanwhile; the sender retries against nothing.
  {
    db::episode_store store(path);
    std::vector<db::store_item> more = {ep(core::state::walking, 1.72e9 + 30 * 400, 1.72e9 + 30 * 400 + 60, 90)};
    store.write(more);
  }
  sender = std::make_unique<server::uplink::uplink_sender>(u, path, &board, home_view("home-3"), "test");
  ASSERT_TRUE(eventually([&] { return sender->counters().posts_failed >= 2; }, 20s));
  // A hub on the same port over the same database (a restart of the hub).
  db::pg::pool pool(url, 2);
  server::hub::pg_gate gate(pool, cfg.auth);
  server::hub::pg_wearer_store store(pool);
  server::hub::ingest_handler ingest(pool, 5000);
  server::http::http_server again(cfg, {}, &gate, "test", 0.01, {&store, &ingest});
  again.start();
  ASSERT_TRUE(eventually([&] { return sender->counters().outbox_rows == 0 && !sender->counters().failing; }, 60s))
      << sender->counters().last_error;
  sender->stop();
  db::episode_store home(path);
  const auto n = pool.with([](db::pg::connection& c) { return db::pg::count_record(c, "w-a"); });
  EXPECT_EQ(n.episodes, static_cast<std::int64_t>(home.episodes_between(0, 1e12).size()));
  EXPECT_EQ(n.gaps, static_cast<std::int64_t>(home.gaps_between(0, 1e12).size()));
  again.stop();
}

}  // namespace
}  // namespace insoled::test
