#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "db/postgres/hub_schema.hpp"
#include "db/postgres/pg_error.hpp"
#include "db/postgres/pg_pool.hpp"
#include "db/postgres/pg_transaction.hpp"
#include "tests/support/shared_postgres.hpp"

namespace insoled::db::pg {
namespace {

TEST(PgConnection, ParametersTravelAsValuesNeverAsSql) {
  connection c(test::fresh_database());
  c.exec("CREATE TABLE t (s text, d float8)");
  const std::string evil = "x'); DROP TABLE t; --";
  c.run("INSERT INTO t VALUES ($1, $2)", evil, 0.1);
  const auto r = c.run("SELECT s, d FROM t");
  ASSERT_EQ(r.rows(), 1);
  EXPECT_EQ(r.text(0, 0), evil);
  EXPECT_EQ(r.real(0, 1), 0.1);  // %.17g: the same double comes back
  const double odd = 1781234567.1234567;
  EXPECT_EQ(c.run("SELECT $1::float8", odd).real(0, 0), odd);
}

TEST(PgConnection, ErrorsCarryTheSqlState) {
  connection c(test::fresh_database());
  c.exec("CREATE TABLE t (k int PRIMARY KEY)");
  c.run("INSERT INTO t VALUES ($1)", 1);
  try {
    c.run("INSERT INTO t VALUES ($1)", 1);
    FAIL() << "a duplicate key must throw";
  } catch (const pg_error& e) {
    EXPECT_EQ(e.sqlstate(), "23505");
    EXPECT_FALSE(e.connection_lost());
  }
  try {
    c.exec("SELEC nonsense");
    FAIL();
  } catch (const pg_error& e) {
    EXPECT_EQ(e.sqlstate(), "42601");
  }
  EXPECT_THROW(connection("host=127.0.0.1 port=1 user=nobody connect_timeout=2"), pg_error);
}

TEST(PgConnection, TransactionRollsBackUnlessCommitted) {
  connection c(test::fresh_database());
  c.exec("CREATE TABLE t (k int)");
  {
    transaction tx(c);
    c.run("INSERT INTO t VALUES ($1)", 1);
  }
  EXPECT_EQ(c.run("SELECT count(*) FROM t").integer(0, 0), 0);
  {
    transaction tx(c);
    c.run("INSERT INTO t VALUES ($1)", 1);
    tx.commit();
  }
  EXPECT_EQ(c.run("SELECT count(*) FROM t").integer(0, 0), 1);
}

TEST(PgConnection, ArrayLiteralsQuoteText) {
  connection c(test::fresh_database());
  const std::vector<std::string> v = {"a", "b\"c", "d\\e", "", "{x,y}"};
  const auto r = c.run("SELECT x FROM unnest($1::text[]) AS x", array_literal(v));
  ASSERT_EQ(r.rows(), 5);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(r.text(i, 0), v[static_cast<std::size_t>(i)]);
}

TEST(HubSchema, MigratesOnceEvenWhenHubsStartTogether) {
  const auto url = test::fresh_database();
  std::vector<std::thread> hubs;
  std::atomic<int> failures{0};
  for (int i = 0; i < 4; ++i)
    hubs.emplace_back([&] {
      try {
        connection c(url);
        migrate_hub(c);
      } catch (const std::exception&) {
        ++failures;
      }
    });
  for (auto& t : hubs) t.join();
  EXPECT_EQ(failures, 0);
  connection c(url);
  EXPECT_EQ(hub_version(c), hub_schema_version);
  EXPECT_EQ(c.run("SELECT count(*) FROM schema_migrations").integer(0, 0), hub_schema_version);
  migrate_hub(c);  // nothing to do
  EXPECT_EQ(c.run("SELECT count(*) FROM schema_migrations").integer(0, 0), hub_schema_version);
}

TEST(HubSchema, RefusesADatabaseNewerThanTheProgram) {
  connection c(test::fresh_database());
  migrate_hub(c);
  c.run("INSERT INTO schema_migrations (version) VALUES ($1)", hub_schema_version + 1);
  EXPECT_THROW(migrate_hub(c), std::runtime_error);
}

TEST(PgPool, BoundsConnectionsAndSurvivesAServerRestart) {
  const auto url = test::fresh_database();
  pool p(url, 2, 0.5);
  EXPECT_EQ(p.with([](connection& c) { return c.run("SELECT 1").integer(0, 0); }), 1);
  // Two held, a third waits and gives up with 53300.
  std::atomic<bool> release{false};
  std::atomic<int> held{0};
  std::vector<std::thread> holders;
  for (int i = 0; i < 2; ++i)
    holders.emplace_back([&] {
      p.with([&](connection&) {
        ++held;
        while (!release) std::this_thread::yield();
        return 0;
      });
    });
  while (held < 2) std::this_thread::yield();
  try {
    p.with([](connection&) { return 0; });
    ADD_FAILURE() << "a third caller must not get a connection";
  } catch (const pg_error& e) {
    EXPECT_EQ(e.sqlstate(), "53300");
  }
  release = true;
  for (auto& t : holders) t.join();

  test::shared_postgres().stop();
  test::shared_postgres().start();
  // The idle connections are broken now; the first call after the restart may fail, the next works.
  int ok = 0;
  for (int i = 0; i < 4 && ok == 0; ++i) {
    try {
      ok = static_cast<int>(p.with([](connection& c) { return c.run("SELECT 1").integer(0, 0); }));
    } catch (const pg_error& e) {
      EXPECT_TRUE(e.connection_lost()) << e.what();
    }
  }
  EXPECT_EQ(ok, 1);
}

}  // namespace
}  // namespace insoled::db::pg
