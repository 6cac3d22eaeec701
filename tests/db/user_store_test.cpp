// Schema version 5 (users, api_tokens, sessions, access_log) and its stores on real SQLite
// files: migration from version 3 keeps the data, concurrent migrations run each step once,
// rows round-trip, a user's removal takes its sessions and tokens with it.
#include "db/user_store.hpp"

#include <array>
#include <atomic>
#include <thread>

#include <gtest/gtest.h>

#include "db/access_log_store.hpp"
#include "db/connection.hpp"
#include "db/schema.hpp"
#include "db/session_store.hpp"
#include "db/sqlite_error.hpp"
#include "db/statement.hpp"
#include "db/token_store.hpp"
#include "tests/support/temp_dir.hpp"

using namespace insoled;

namespace {

std::array<std::byte, 32> hash_of(int n) {
  std::array<std::byte, 32> h{};
  h[0] = static_cast<std::byte>(n);
  return h;
}

std::int64_t count(db::connection& c, const std::string& table) {
  db::statement st(c, "SELECT COUNT(*) FROM " + table);
  return st.step() ? st.column_int64(0) : -1;
}

// A migrated database on a fresh file with every login store on it.
struct login_db {
  test::temp_dir dir;
  db::connection c{dir.file("db")};
  bool migrated = (db::migrate(c), true);  // before the stores prepare their statements
  db::user_store users{c};
  db::session_store sessions{c};
  db::token_store tokens{c};
  db::access_log_store log{c};
};

}  // namespace

TEST(user_store, version_5_adds_the_login_tables_to_a_version_3_file_and_keeps_its_data) {
  test::temp_dir dir;
  db::connection c(dir.file("db"));
  db::migrate(c, 3);
  c.exec("INSERT INTO gaps (start_t_s, end_t_s) VALUES (1, 2)");
  db::migrate(c, 5);
  EXPECT_EQ(c.user_version(), 5);
  EXPECT_EQ(count(c, "gaps"), 1);
  for (const char* t : {"users", "api_tokens", "sessions", "access_log"}) EXPECT_EQ(count(c, t), 0) << t;
}

TEST(user_store, connections_migrating_one_new_file_at_once_each_run_a_step_at_most_once) {
  for (int round = 0; round < 5; ++round) {
    test::temp_dir dir;
    const auto path = dir.file("db");
    std::vector<std::thread> threads;
    std::atomic<int> failures{0};
    for (int i = 0; i < 4; ++i)
      threads.emplace_back([&] {
        try {
          db::connection c(path, db::connection::open_mode::read_write_create, 5000);
          db::migrate(c);
        } catch (const std::exception&) {
          ++failures;
        }
      });
    for (auto& t : threads) t.join();
    EXPECT_EQ(failures, 0) << round;
    db::connection c(path);
    EXPECT_EQ(c.user_version(), db::schema_version);
  }
}

TEST(user_store, users_round_trip_and_names_are_unique) {
  login_db d;
  auto& users = d.users;
  const auto a = users.insert("carla", "clinician", "$argon2id$x", 10);
  ASSERT_TRUE(a);
  EXPECT_FALSE(users.insert("carla", "admin", "$argon2id$y", 11));
  EXPECT_TRUE(users.insert("root", "admin", "$argon2id$z", 12));
  const auto u = users.find("carla");
  ASSERT_TRUE(u);
  EXPECT_EQ(u->id, *a);
  EXPECT_EQ(u->role, "clinician");
  EXPECT_EQ(u->password_hash, "$argon2id$x");
  EXPECT_EQ(u->created_t_s, 10);
  EXPECT_FALSE(users.find("nobody"));
  EXPECT_EQ(users.count(), 2);
  EXPECT_EQ(users.count_with_role("admin"), 1);
  ASSERT_EQ(users.all().size(), 2u);
  EXPECT_EQ(users.all()[1].name, "root");
  EXPECT_TRUE(users.set_password_hash(*a, "$argon2id$new"));
  EXPECT_EQ(users.find("carla")->password_hash, "$argon2id$new");
  EXPECT_FALSE(users.set_password_hash(999, "h"));
  // The table's CHECK refuses other roles.
  EXPECT_THROW(users.insert("eve", "superuser", "h", 13), db::sqlite_error);
}

TEST(user_store, removing_a_user_removes_its_sessions_and_tokens_only) {
  login_db d;
  auto& users = d.users;
  auto& sessions = d.sessions;
  auto& tokens = d.tokens;
  const auto carla = *users.insert("carla", "clinician", "h", 0);
  const auto root = *users.insert("root", "admin", "h", 0);
  sessions.insert(hash_of(1), carla, "csrf-1", 100);
  sessions.insert(hash_of(2), root, "csrf-2", 100);
  tokens.insert(hash_of(3), carla, 100, std::nullopt);
  tokens.insert(hash_of(4), root, 100, 200.0);
  EXPECT_TRUE(users.remove(carla));
  EXPECT_FALSE(users.remove(carla));
  EXPECT_FALSE(sessions.find(hash_of(1)));
  EXPECT_TRUE(sessions.find(hash_of(2)));
  EXPECT_FALSE(tokens.find(hash_of(3)));
  ASSERT_EQ(tokens.all().size(), 1u);
  EXPECT_EQ(tokens.all()[0].expires_t_s, 200.0);
}

TEST(session_store, sessions_round_trip_touch_and_expire) {
  login_db d;
  auto& users = d.users;
  auto& sessions = d.sessions;
  const auto carla = *users.insert("carla", "clinician", "h", 0);
  sessions.insert(hash_of(1), carla, "csrf-1", 100);
  sessions.insert(hash_of(2), carla, "csrf-2", 50);
  auto s = sessions.find(hash_of(1));
  ASSERT_TRUE(s);
  EXPECT_EQ(s->user, "carla");
  EXPECT_EQ(s->role, "clinician");
  EXPECT_EQ(s->csrf_token, "csrf-1");
  EXPECT_EQ(s->created_t_s, 100);
  EXPECT_EQ(s->last_seen_t_s, 100);
  sessions.touch(s->id, 160);
  EXPECT_EQ(sessions.find(hash_of(1))->last_seen_t_s, 160);
  EXPECT_EQ(sessions.remove_expired(/*idle_before_s=*/60, /*created_before_s=*/0), 1);  // the one seen at 50
  EXPECT_FALSE(sessions.find(hash_of(2)));
  EXPECT_TRUE(sessions.remove(hash_of(1)));
  EXPECT_FALSE(sessions.remove(hash_of(1)));
}

TEST(token_store, revoking_keeps_the_first_time_and_unknown_ids_say_so) {
  login_db d;
  auto& users = d.users;
  auto& tokens = d.tokens;
  const auto id = tokens.insert(hash_of(1), *users.insert("carla", "clinician", "h", 0), 10, std::nullopt);
  EXPECT_FALSE(tokens.find(hash_of(1))->revoked_t_s);
  EXPECT_TRUE(tokens.revoke(id, 20));
  EXPECT_TRUE(tokens.revoke(id, 30));
  EXPECT_EQ(tokens.find(hash_of(1))->revoked_t_s, 20.0);
  EXPECT_FALSE(tokens.revoke(id + 1, 30));
  EXPECT_FALSE(tokens.find(hash_of(2)));
}

TEST(access_log_store, rows_come_back_newest_first_within_the_range_and_limit) {
  login_db d;
  auto& log = d.log;
  std::vector<db::access_row> rows(3);
  for (int i = 0; i < 3; ++i) {
    rows[i].t_s = 100 + i;
    rows[i].count = i + 1;
    rows[i].user_id = 7;
    rows[i].user = "carla";
    rows[i].action = "episodes";
    rows[i].wearer_id = "w";
    rows[i].remote_addr = "::1";
  }
  rows[1].token_id = 4;
  log.append(rows);
  const auto all = log.between(0, 1000, 10);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].t_s, 102);
  EXPECT_EQ(all[0].count, 3);
  EXPECT_EQ(all[1].token_id, 4);
  EXPECT_FALSE(all[2].token_id);
  EXPECT_EQ(all[2].remote_addr, "::1");
  EXPECT_EQ(log.between(101, 102, 10).size(), 1u);
  EXPECT_EQ(log.between(0, 1000, 2).size(), 2u);
}
