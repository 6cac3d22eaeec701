// The clinic under faults, with real parts only: a real PostgreSQL, a real `insoled hub`, real
// home daemons (`insoled run`) uplinking over real sockets on 127.0.0.1. The
// homes replay simulated days at 30 times real time. The hub is killed (SIGKILL) in the middle, one home's link is cut
// and mended (a TCP relay the test controls), PostgreSQL is restarted; afterwards every home's episodes, gaps and daily
// summaries at the hub equal its own SQLite record exactly, with no duplicate and nothing missing.
#include <arpa/inet.h>
#include <chrono>
#include <cstdio>
#include <memory>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

#include <gtest/gtest.h>

#include "db/postgres/hub_records.hpp"
#include "db/postgres/pg_connection.hpp"
#include "tests/server/hub/hub_process.hpp"
#include "tests/server/hub/record_compare.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/eventually.hpp"
#include "tests/support/loopback_port.hpp"
#include "tests/support/process.hpp"
#include "tests/support/shared_postgres.hpp"
#include "tests/support/tcp_cutter.hpp"
#include "tests/support/temp_dir.hpp"

namespace insoled::test {
namespace {

using namespace std::chrono_literals;

std::unique_ptr<child_process> start_busy_hub(const std::string& db_url, std::uint16_t port) {
  return start_hub(db_url, port, {"http.web_root=" INSOLED_SOURCE_DIR "/web", "http.requests_per_s_per_token=10000"});
}

std::int64_t episodes_at_hub(const std::string& db_url, const std::string& wearer) {
  try {
    db::pg::connection c(db_url);
    return db::pg::count_record(c, wearer).episodes;
  } catch (const std::exception&) {
    return -1;  // PostgreSQL restarting
  }
}

TEST(hub_faults, every_homes_record_arrives_whole_through_hub_kills_link_cuts_and_a_database_restart) {
  auto& pg = shared_postgres();
  const auto db_url = fresh_database();
  temp_dir dir;
  const int homes = 3;
  // The hub's wearers and the homes' device tokens, through the admin commands.
  std::vector<std::string> tokens;
  for (int i = 0; i < homes; ++i) {
    const std::string id = "home-" + std::to_string(i);
    tokens.push_back(add_hub_wearer(db_url, id, "Home " + std::to_string(i)));
    ASSERT_FALSE(tokens.back().empty());
  }
  const auto hub_port = free_loopback_port();
  auto hub = start_busy_hub(db_url, hub_port);
  tcp_cutter link(hub_port);  // home 0 reaches the hub through this

  // Each home replays an hour of its own simulated day at 30 times real time.
  std::vector<std::unique_ptr<child_process>> daemons;
  std::vector<std::string> dbs;
  for (int i = 0; i < homes; ++i) {
    const auto rec = dir.file("day" + std::to_string(i) + ".csv");
    const auto sim = run_insoled({"simulate", "day", "--hours", "1", "--seed", std::to_string(10 + i), "--out", rec});
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
    dbs.push_back(dir.file("home" + std::to_string(i) + ".db"));
    const auto port = i == 0 ? link.port() : hub_port;
    daemons.push_back(
        std::make_unique<child_process>(insoled_argv({"run",
                                                      "--set",
                                                      "http.port=0",
                                                      "--set",
                                                      "storage.database=" + dbs.back(),
                                                      "--set",
                                                      "source.kind=replay",
                                                      "--set",
                                                      "source.path=" + rec,
                                                      "--set",
                                                      "source.replay_speed=30",
                                                      "--set",
                                                      "storage.checkpoint_interval_s=0.5",
                                                      "--set",
                                                      "summaries.valid_min_coverage_h=0",
                                                      "--set",
                                                      "wearer.id=home-" + std::to_string(i),
                                                      "--set",
                                                      "uplink.url=http://127.0.0.1:" + std::to_string(port),
                                                      "--set",
                                                      "uplink.token=" + tokens[static_cast<std::size_t>(i)],
                                                      "--set",
                                                      "uplink.retry_initial_s=0.1",
                                                      "--set",
                                                      "uplink.retry_max_s=0.5",
                                                      "--set",
                                                      "uplink.status_interval_s=0.2",
                                                      "--set",
                                                      "uplink.timeout_s=3"})));
  }
  for (auto& d : daemons) ASSERT_TRUE(d->wait_for_stderr("uplink to the hub", 30s)) << d->err();
  // Records arrive from every home.
  for (int i = 0; i < homes; ++i)
    ASSERT_TRUE(eventually([&] { return episodes_at_hub(db_url, "home-" + std::to_string(i)) >= 3; }, 90s))
        << daemons[static_cast<std::size_t>(i)]->err();

  // 1. The hub is killed and comes back a while later on the same port.
  hub->signal(SIGKILL);
  hub->wait(10s);
  link.cut();  // 2. home 0's link goes too, and stays cut longer
  for (auto& d : daemons) EXPECT_TRUE(d->wait_for_stderr("uplink: ", 30s));
  const auto before = episodes_at_hub(db_url, "home-1");
  hub = start_busy_hub(db_url, hub_port);
  ASSERT_TRUE(eventually([&] { return episodes_at_hub(db_url, "home-1") > before; }, 60s)) << daemons[1]->err();

  // 3. PostgreSQL restarts under the running hub.
  pg.stop();
  std::this_thread::sleep_for(1s);  // an outage of the database, not a wait for anything
  pg.start();
  const auto after_restart = episodes_at_hub(db_url, "home-2");
  ASSERT_TRUE(eventually([&] { return episodes_at_hub(db_url, "home-2") > after_restart; }, 60s)) << hub->err();

  // 2b. Home 0's link is mended.
  const auto cut_count = episodes_at_hub(db_url, "home-0");
  link.mend();
  ASSERT_TRUE(eventually([&] { return episodes_at_hub(db_url, "home-0") > cut_count; }, 60s)) << daemons[0]->err();

  // The homes stop (each sends what its outbox holds at the stop), then the copies are compared.
  for (auto& d : daemons) d->signal(SIGINT);
  for (auto& d : daemons) EXPECT_EQ(d->wait(30s), 0) << d->err();
  db::pg::connection c(db_url);
  std::size_t rows = 0;
  for (int i = 0; i < homes; ++i) {
    rows += expect_same_record(c, "home-" + std::to_string(i), dbs[static_cast<std::size_t>(i)]);
    // Nothing left behind at home.
    db::store_options o;
    o.read_only = true;
    db::episode_store s(dbs[static_cast<std::size_t>(i)], o);
    EXPECT_EQ(s.db().pragma("integrity_check"), "ok");
  }
  EXPECT_GT(rows, 10u);
  RecordProperty("rows_compared", static_cast<int>(rows));
  std::printf("compared %zu rows of %d homes\n", rows, homes);
  hub->signal(SIGTERM);
  EXPECT_EQ(hub->wait(20s), 0) << hub->err();
}

}  // namespace
}  // namespace insoled::test
