// The home's HTTPS uplink, with real parts only: real `insoled hub` processes serving TLS with
// certificates the test makes (a test CA signs them: tests/support/test_certificate.hpp), real
// `insoled run` homes over real sockets on 127.0.0.1 and a real PostgreSQL. A home that trusts
// the CA and names the hub as its certificate does gets its whole record there, equal to its
// SQLite copy. The refusals: a home that trusts another CA, one that reaches the hub under a name
// its certificate does not carry, one whose hub shows an expired certificate: each logs one line
// saying why, keeps retrying with backoff, stops cleanly, and keeps every record in its outbox.
#include <chrono>
#include <memory>
#include <signal.h>

#include <gtest/gtest.h>

#include "db/connection.hpp"
#include "db/outbox.hpp"
#include "db/postgres/pg_connection.hpp"
#include "db/statement.hpp"
#include "tests/server/hub/hub_process.hpp"
#include "tests/server/hub/record_compare.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/eventually.hpp"
#include "tests/support/loopback_port.hpp"
#include "tests/support/process.hpp"
#include "tests/support/shared_postgres.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/test_certificate.hpp"

namespace insoled::test {
namespace {

using namespace std::chrono_literals;

std::unique_ptr<child_process> start_tls_hub(const std::string& db_url, std::uint16_t port, const pem_pair& cert) {
  return start_hub(db_url, port, {"http.tls.cert=" + cert.cert, "http.tls.key=" + cert.key});
}

// A home replaying `recording` at 60 times real time, uplinking to `url` and trusting `ca_file`.
std::unique_ptr<child_process> start_home(const std::string& wearer, const std::string& database,
                                          const std::string& recording, const std::string& url,
                                          const std::string& token, const std::string& ca_file) {
  return std::make_unique<child_process>(insoled_argv({"run",
                                                       "--set",
                                                       "http.port=0",
                                                       "--set",
                                                       "storage.database=" + database,
                                                       "--set",
                                                       "source.kind=replay",
                                                       "--set",
                                                       "source.path=" + recording,
                                                       "--set",
                                                       "source.replay_speed=60",
                                                       "--set",
                                                       "storage.checkpoint_interval_s=0.5",
                                                       "--set",
                                                       "summaries.valid_min_coverage_h=0",
                                                       "--set",
                                                       "wearer.id=" + wearer,
                                                       "--set",
                                                       "uplink.url=" + url,
                                                       "--set",
                                                       "uplink.token=" + token,
                                                       "--set",
                                                       "uplink.ca_file=" + ca_file,
                                                       "--set",
                                                       "uplink.retry_initial_s=0.1",
                                                       "--set",
                                                       "uplink.retry_max_s=0.4",
                                                       "--set",
                                                       "uplink.status_interval_s=0.2",
                                                       "--set",
                                                       "uplink.timeout_s=3",
                                                       "--set",
                                                       "logging.level=debug"}));
}

// Every episode, gap and daily summary the home stored, and its outbox's rows.
std::pair<std::int64_t, std::int64_t> records_and_outbox(const std::string& database) {
  db::connection c(database);
  db::statement s(c,
                  "SELECT (SELECT count(*) FROM episodes) + (SELECT count(*) FROM gaps) + "
                  "(SELECT count(*) FROM daily_summaries)");
  EXPECT_TRUE(s.step());
  return {s.column_int64(0), db::outbox_size(c)};
}

std::int64_t episodes_at_hub(const std::string& db_url, const std::string& wearer) {
  db::pg::connection c(db_url);
  return db::pg::count_record(c, wearer).episodes;
}

TEST(uplink_tls, a_verified_hub_gets_the_record_and_every_refusal_says_why_and_keeps_it) {
  shared_postgres();
  const auto db_url = fresh_database();
  temp_dir dir;
  // The clinic's CA signs the hub's certificates; another CA that nobody here uses.
  const auto ca = make_certificate(dir, "clinic-ca", "DNS:clinic-ca", 30);
  const auto other_ca = make_certificate(dir, "other-ca", "DNS:other-ca", 30);
  const auto good = make_certificate(dir, "hub", "IP:127.0.0.1", 30, &ca);
  const auto expired = make_certificate(dir, "hub-expired", "IP:127.0.0.1", -1, &ca);

  const std::vector<std::string> homes = {"good", "wrong-ca", "wrong-name", "expired"};
  std::vector<std::string> tokens;
  for (const auto& id : homes) {
    tokens.push_back(add_hub_wearer(db_url, id, id));
    ASSERT_FALSE(tokens.back().empty());
  }
  const auto port = free_loopback_port(), expired_port = free_loopback_port();
  auto hub = start_tls_hub(db_url, port, good);
  auto stale_hub = start_tls_hub(db_url, expired_port, expired);

  const auto rec = dir.file("day.csv");
  const auto sim = run_insoled({"simulate", "day", "--hours", "0.25", "--seed", "21", "--out", rec});
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const auto https = [](std::uint16_t p, const char* host) {
    return std::string("https://") + host + ":" + std::to_string(p);
  };
  const std::vector<std::string> urls = {https(port, "127.0.0.1"), https(port, "127.0.0.1"), https(port, "localhost"),
                                         https(expired_port, "127.0.0.1")};
  const std::vector<std::string> cas = {ca.cert, other_ca.cert, ca.cert, ca.cert};
  // What each refused home's log says, once, when it starts failing.
  const std::vector<std::string> why = {"", "the hub's certificate is refused: unable to get local issuer certificate",
                                        "the hub's certificate is refused: hostname mismatch",
                                        "the hub's certificate is refused: certificate has expired"};
  std::vector<std::string> dbs;
  std::vector<std::unique_ptr<child_process>> daemons;
  for (std::size_t i = 0; i < homes.size(); ++i) {
    dbs.push_back(dir.file(homes[i] + ".db"));
    daemons.push_back(start_home(homes[i], dbs[i], rec, urls[i], tokens[i], cas[i]));
  }
  for (auto& d : daemons) ASSERT_TRUE(d->wait_for_stderr("uplink to the hub", 30s)) << d->err();

  // The verified home's records arrive.
  ASSERT_TRUE(eventually([&] { return episodes_at_hub(db_url, "good") >= 3; }, 60s)) << daemons[0]->err();
  // Each refused home says why, and retries with backoff (a debug line per further failure).
  for (std::size_t i = 1; i < homes.size(); ++i) {
    auto& d = *daemons[i];
    ASSERT_TRUE(d.wait_for_stderr(why[i], 30s)) << homes[i] << ":\n" << d.err();
    EXPECT_NE(d.err().find("the outbox keeps the record, retrying"), std::string::npos) << d.err();
    EXPECT_TRUE(d.wait_for_stderr("uplink: failed again", 2, 30s)) << homes[i] << ":\n" << d.err();
    // A few records kept in its outbox before the stop (waited on: slow under the sanitizers).
    EXPECT_TRUE(eventually([&] { return records_and_outbox(dbs[i]).first > 3; }, 60s)) << homes[i];
  }
  for (auto& d : daemons) d->signal(SIGINT);
  for (std::size_t i = 0; i < homes.size(); ++i) EXPECT_EQ(daemons[i]->wait(30s), 0) << daemons[i]->err();

  // Nothing reached the hub from a refused home, and nothing left its outbox.
  for (std::size_t i = 1; i < homes.size(); ++i) {
    EXPECT_EQ(episodes_at_hub(db_url, homes[i]), 0) << homes[i];
    const auto [records, queued] = records_and_outbox(dbs[i]);
    EXPECT_GT(records, 3) << homes[i];
    EXPECT_EQ(queued, records) << homes[i];
    EXPECT_EQ(daemons[i]->err().find("terminate"), std::string::npos) << daemons[i]->err();
  }
  // The verified home's copy at the hub equals its record.
  db::pg::connection c(db_url);
  EXPECT_GT(expect_same_record(c, "good", dbs[0]), 3u);
  EXPECT_EQ(records_and_outbox(dbs[0]).second, 0);
  for (auto* h : {hub.get(), stale_hub.get()}) {
    h->signal(SIGTERM);
    EXPECT_EQ(h->wait(20s), 0) << h->err();
  }
}

}  // namespace
}  // namespace insoled::test
