// The authentication core on a real SQLite file, with an injected clock: logins and their rate
// limits, sessions and their expiries, API tokens, admin operations and roles, the access log and
// the first start.
#include "server/auth/auth_service.hpp"

#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "tests/support/temp_dir.hpp"

using namespace insoled::server::auth;
using insoled::config::auth_limits;
using outcome = login_result::outcome;

namespace {

constexpr double t0 = 1.8e9;  // 2027-01-15, seconds since the epoch

auth_limits test_limits() {
  auth_limits l;
  l.session_idle_min = 30;
  l.session_max_h = 12;
  l.login_max_failures = 3;
  l.login_window_s = 600;
  l.login_lockout_s = 900;
  return l;
}

// A service on a fresh file in its own directory, with fast password hashes.
struct fixture {
  insoled::test::temp_dir dir;
  std::string path = dir.file("insoled.db");
  auth_service auth{path, test_limits(), password_cost::minimal};

  fixture() {
    auth.add_user("admin", role::admin, "admin-password", t0);
    auth.add_user("carla", role::clinician, "carla-password", t0);
  }
  // Everything written to the directory (the database and its WAL), as one string.
  std::string files_text() {
    std::string all;
    for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
      std::ifstream in(e.path(), std::ios::binary);
      all.append(std::istreambuf_iterator<char>(in), {});
    }
    return all;
  }
};

login_result login_ok(auth_service& a, const std::string& user, const std::string& password, double now_s) {
  auto r = a.login(user, password, "192.0.2.1", now_s);
  EXPECT_EQ(r.result, outcome::ok) << user;
  return r;
}

// The kind of the auth_error `call` throws (a test failure when it throws none).
template <class F>
auth_error::kind kind_of(F&& call) {
  try {
    call();
  } catch (const auth_error& e) {
    return e.code();
  }
  ADD_FAILURE() << "no auth_error";
  return auth_error::kind::invalid_value;
}

}  // namespace

TEST(auth_service, login_opens_a_session_that_names_the_user_and_role) {
  fixture f;
  const auto r = login_ok(f.auth, "carla", "carla-password", t0);
  EXPECT_EQ(r.session_id.size(), 43u);
  EXPECT_EQ(r.csrf_token.size(), 43u);
  EXPECT_NE(r.session_id, r.csrf_token);
  ASSERT_TRUE(r.who);
  EXPECT_EQ(r.who->user, "carla");
  EXPECT_EQ(r.who->r, role::clinician);
  EXPECT_FALSE(r.who->token_id);
  EXPECT_EQ(r.who->csrf_token, r.csrf_token);

  const auto p = f.auth.session(r.session_id, t0 + 1);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->user, "carla");
  EXPECT_EQ(p->user_id, r.who->user_id);
  EXPECT_EQ(p->csrf_token, r.csrf_token);
  EXPECT_FALSE(is_admin(*p));
  EXPECT_TRUE(is_admin(*f.auth.session(login_ok(f.auth, "admin", "admin-password", t0).session_id, t0)));
}

TEST(auth_service, unknown_user_and_wrong_password_get_the_same_answer) {
  fixture f;
  const auto wrong = f.auth.login("carla", "not-her-password", "192.0.2.1", t0);
  const auto unknown = f.auth.login("nobody", "not-her-password", "192.0.2.2", t0);
  const auto malformed = f.auth.login("No Body!", "x", "192.0.2.3", t0);
  for (const auto* r : {&wrong, &unknown, &malformed}) {
    EXPECT_EQ(r->result, outcome::bad_credentials);
    EXPECT_EQ(r->session_id, "");
    EXPECT_EQ(r->csrf_token, "");
    EXPECT_EQ(r->retry_after_s, 0);
    EXPECT_FALSE(r->who);
  }
}

TEST(auth_service, failed_logins_lock_the_user_name_from_any_address_then_it_recovers) {
  fixture f;
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(f.auth.login("carla", "guess" + std::to_string(i), "198.51.100." + std::to_string(i), t0 + i).result,
              outcome::bad_credentials);
  // Locked: even the right password from a fresh address is refused, without a check; the
  // server asks beforehand (login_blocked_for_s) to answer it without a password worker.
  EXPECT_EQ(f.auth.login_blocked_for_s("carla", "203.0.113.9", t0 + 10), 892);
  EXPECT_EQ(f.auth.login_blocked_for_s("admin", "203.0.113.9", t0 + 10), 0);
  const auto locked = f.auth.login("carla", "carla-password", "203.0.113.9", t0 + 10);
  EXPECT_EQ(locked.result, outcome::rate_limited);
  EXPECT_EQ(locked.retry_after_s, 892);  // locked at t0 + 2 for 900 s
  EXPECT_TRUE(locked.session_id.empty());
  // Other users are not affected.
  login_ok(f.auth, "admin", "admin-password", t0 + 10);
  // After the lockout the right password works again.
  EXPECT_EQ(f.auth.login("carla", "carla-password", "203.0.113.9", t0 + 2 + 900).result, outcome::ok);
}

TEST(auth_service, failed_logins_lock_the_address_for_every_user_name_then_it_recovers) {
  fixture f;
  for (const char* name : {"a1", "b2", "c3"})
    EXPECT_EQ(f.auth.login(name, "x", "198.51.100.7", t0).result, outcome::bad_credentials);
  EXPECT_EQ(f.auth.login_blocked_for_s("anyone", "198.51.100.7", t0 + 1), 899);
  EXPECT_EQ(f.auth.login_blocked_for_s("anyone", "198.51.100.8", t0 + 1), 0);
  const auto locked = f.auth.login("carla", "carla-password", "198.51.100.7", t0 + 1);
  EXPECT_EQ(locked.result, outcome::rate_limited);
  EXPECT_EQ(locked.retry_after_s, 899);
  // Another address is not affected.
  EXPECT_EQ(f.auth.login("carla", "carla-password", "198.51.100.8", t0 + 1).result, outcome::ok);
  EXPECT_EQ(f.auth.login("carla", "carla-password", "198.51.100.7", t0 + 900).result, outcome::ok);
}

TEST(auth_service, unknown_user_names_are_limited_like_known_ones) {
  fixture f;
  for (int i = 0; i < 3; ++i) f.auth.login("nobody", "x", "198.51.100." + std::to_string(i), t0);
  EXPECT_EQ(f.auth.login("nobody", "x", "203.0.113.1", t0).result, outcome::rate_limited);
}

TEST(auth_service, a_successful_login_clears_the_users_failures) {
  fixture f;
  f.auth.login("carla", "x", "198.51.100.1", t0);
  f.auth.login("carla", "x", "198.51.100.2", t0);
  login_ok(f.auth, "carla", "carla-password", t0 + 1);
  f.auth.login("carla", "x", "198.51.100.3", t0 + 2);
  f.auth.login("carla", "x", "198.51.100.4", t0 + 2);
  EXPECT_EQ(f.auth.login("carla", "carla-password", "198.51.100.5", t0 + 3).result, outcome::ok);
}

TEST(auth_service, a_session_ends_after_its_idle_time) {
  fixture f;
  const auto id = login_ok(f.auth, "carla", "carla-password", t0).session_id;
  // Used every 29 minutes, it lives on.
  for (int i = 1; i <= 5; ++i) EXPECT_TRUE(f.auth.session(id, t0 + i * 29 * 60)) << i;
  // Then 30 minutes unused: gone, and gone for good.
  EXPECT_FALSE(f.auth.session(id, t0 + 5 * 29 * 60 + 30 * 60));
  EXPECT_FALSE(f.auth.session(id, t0 + 5 * 29 * 60 + 1));
}

TEST(auth_service, a_session_ends_at_its_absolute_expiry_however_often_it_is_used) {
  fixture f;
  const auto id = login_ok(f.auth, "carla", "carla-password", t0).session_id;
  double t = t0;
  for (; t < t0 + 12 * 3600 - 600; t += 600) ASSERT_TRUE(f.auth.session(id, t)) << t - t0;
  EXPECT_FALSE(f.auth.session(id, t0 + 12 * 3600));
}

TEST(auth_service, logout_ends_the_session_once) {
  fixture f;
  const auto id = login_ok(f.auth, "carla", "carla-password", t0).session_id;
  EXPECT_TRUE(f.auth.logout(id));
  EXPECT_FALSE(f.auth.session(id, t0 + 1));
  EXPECT_FALSE(f.auth.logout(id));
}

TEST(auth_service, forged_and_unknown_session_ids_are_refused) {
  fixture f;
  auto id = login_ok(f.auth, "carla", "carla-password", t0).session_id;
  EXPECT_FALSE(f.auth.session("", t0));
  EXPECT_FALSE(f.auth.session(std::string(100000, 'a'), t0));
  std::string forged = id;
  forged[10] = forged[10] == 'A' ? 'B' : 'A';
  EXPECT_FALSE(f.auth.session(forged, t0));
  // A token is not a session id, nor a session id a token.
  const auto token = f.auth.create_token("carla", std::nullopt, t0).token;
  EXPECT_FALSE(f.auth.session(token, t0));
  EXPECT_FALSE(f.auth.bearer(id, t0));
  EXPECT_TRUE(f.auth.session(id, t0));
}

TEST(auth_service, sessions_survive_a_restart_of_the_service) {
  insoled::test::temp_dir dir;
  std::string id;
  {
    auth_service a(dir.file("db"), test_limits(), password_cost::minimal);
    a.add_user("carla", role::clinician, "carla-password", t0);
    id = login_ok(a, "carla", "carla-password", t0).session_id;
  }
  auth_service b(dir.file("db"), test_limits(), password_cost::minimal);
  EXPECT_TRUE(b.session(id, t0 + 60));
}

TEST(auth_service, a_token_acts_as_its_user_until_it_expires) {
  fixture f;
  const auto t = f.auth.create_token("carla", 2, t0);
  EXPECT_TRUE(t.token.starts_with("insoled_"));
  EXPECT_EQ(t.token.size(), 8u + 43u);
  ASSERT_TRUE(t.expires_t_s);
  EXPECT_EQ(*t.expires_t_s, t0 + 2 * 86400);
  const auto p = f.auth.bearer(t.token, t0 + 86400);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->user, "carla");
  EXPECT_EQ(p->r, role::clinician);
  EXPECT_EQ(p->token_id, t.id);
  EXPECT_EQ(p->csrf_token, "");
  EXPECT_FALSE(f.auth.bearer(t.token, t0 + 2 * 86400));
  // Without expiry it lasts.
  EXPECT_TRUE(f.auth.bearer(f.auth.create_token("carla", std::nullopt, t0).token, t0 + 3650 * 86400.0));
}

TEST(auth_service, a_revoked_token_is_refused_at_once_and_listed_as_revoked) {
  fixture f;
  const auto keep = f.auth.create_token("admin", std::nullopt, t0);
  const auto gone = f.auth.create_token("carla", 30, t0);
  f.auth.revoke_token(gone.id, t0 + 5);
  EXPECT_FALSE(f.auth.bearer(gone.token, t0 + 6));
  EXPECT_TRUE(f.auth.bearer(keep.token, t0 + 6));
  const auto list = f.auth.tokens();
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].id, keep.id);
  EXPECT_EQ(list[0].user, "admin");
  EXPECT_FALSE(list[0].expires_t_s);
  EXPECT_FALSE(list[0].revoked_t_s);
  EXPECT_EQ(list[1].user, "carla");
  EXPECT_EQ(list[1].revoked_t_s, t0 + 5);
  // Revoking again keeps the first time; an unknown id is an error.
  f.auth.revoke_token(gone.id, t0 + 50);
  EXPECT_EQ(f.auth.tokens()[1].revoked_t_s, t0 + 5);
  try {
    f.auth.revoke_token(999, t0);
    ADD_FAILURE();
  } catch (const auth_error& e) {
    EXPECT_EQ(e.code(), auth_error::kind::not_found);
  }
}

TEST(auth_service, forged_tokens_are_refused) {
  fixture f;
  const auto t = f.auth.create_token("carla", std::nullopt, t0).token;
  for (std::size_t i : {std::size_t{8}, std::size_t{30}, t.size() - 1}) {
    std::string forged = t;
    forged[i] = forged[i] == 'A' ? 'B' : 'A';
    EXPECT_FALSE(f.auth.bearer(forged, t0)) << i;
  }
  EXPECT_FALSE(f.auth.bearer(t.substr(0, t.size() - 1), t0));
  EXPECT_FALSE(f.auth.bearer(t + "x", t0));
  EXPECT_FALSE(f.auth.bearer(t.substr(8), t0));                        // without its prefix
  EXPECT_FALSE(f.auth.bearer("insoled_" + std::string(43, '='), t0));  // not base64url: refused unhashed
  EXPECT_FALSE(f.auth.bearer("", t0));
  EXPECT_TRUE(f.auth.bearer(t, t0));
}

TEST(auth_service, tokens_need_a_user_and_a_sane_expiry) {
  fixture f;
  EXPECT_EQ(kind_of([&] { f.auth.create_token("nobody", 1, t0); }), auth_error::kind::not_found);
  EXPECT_EQ(kind_of([&] { f.auth.create_token("carla", 0, t0); }), auth_error::kind::invalid_value);
  EXPECT_EQ(kind_of([&] { f.auth.create_token("carla", 3651, t0); }), auth_error::kind::invalid_value);
}

TEST(auth_service, secrets_are_stored_only_as_hashes) {
  fixture f;
  const auto session = login_ok(f.auth, "carla", "carla-password", t0);
  const auto token = f.auth.create_token("carla", std::nullopt, t0).token;
  const auto text = f.files_text();
  ASSERT_NE(text.find("carla"), std::string::npos);  // the files were read
  EXPECT_EQ(text.find(session.session_id), std::string::npos);
  EXPECT_EQ(text.find(token.substr(8)), std::string::npos);
  EXPECT_EQ(text.find("carla-password"), std::string::npos);
}

TEST(auth_service, removing_a_user_ends_its_sessions_and_tokens) {
  fixture f;
  const auto id = login_ok(f.auth, "carla", "carla-password", t0).session_id;
  const auto token = f.auth.create_token("carla", std::nullopt, t0).token;
  f.auth.remove_user("carla");
  EXPECT_FALSE(f.auth.session(id, t0 + 1));
  EXPECT_FALSE(f.auth.bearer(token, t0 + 1));
  EXPECT_TRUE(f.auth.tokens().empty());
  ASSERT_EQ(f.auth.users().size(), 1u);
  EXPECT_EQ(f.auth.users()[0].name, "admin");
  EXPECT_EQ(f.auth.login("carla", "carla-password", "192.0.2.1", t0 + 2).result, outcome::bad_credentials);
}

TEST(auth_service, a_new_password_ends_the_users_sessions_and_replaces_the_old_one) {
  fixture f;
  const auto id = login_ok(f.auth, "carla", "carla-password", t0).session_id;
  const auto token = f.auth.create_token("carla", std::nullopt, t0).token;
  f.auth.set_password("carla", "a-new-password");
  EXPECT_FALSE(f.auth.session(id, t0 + 1));
  EXPECT_TRUE(f.auth.bearer(token, t0 + 1));  // tokens are not passwords
  EXPECT_EQ(f.auth.login("carla", "carla-password", "192.0.2.1", t0 + 2).result, outcome::bad_credentials);
  login_ok(f.auth, "carla", "a-new-password", t0 + 3);
}

TEST(auth_service, admin_operations_refuse_bad_input_with_its_kind) {
  fixture f;
  using k = auth_error::kind;
  EXPECT_EQ(kind_of([&] { f.auth.add_user("Carla", role::clinician, "long enough", t0); }), k::invalid_name);
  EXPECT_EQ(kind_of([&] { f.auth.add_user("", role::clinician, "long enough", t0); }), k::invalid_name);
  EXPECT_EQ(kind_of([&] { f.auth.add_user(".hidden", role::clinician, "long enough", t0); }), k::invalid_name);
  EXPECT_EQ(kind_of([&] { f.auth.add_user(std::string(65, 'a'), role::clinician, "long enough", t0); }),
            k::invalid_name);
  EXPECT_EQ(kind_of([&] { f.auth.add_user("dora", role::clinician, "short", t0); }), k::weak_password);
  EXPECT_EQ(kind_of([&] { f.auth.add_user("dora", role::clinician, std::string(1025, 'p'), t0); }), k::weak_password);
  EXPECT_EQ(kind_of([&] { f.auth.add_user("carla", role::admin, "long enough", t0); }), k::already_exists);
  EXPECT_EQ(kind_of([&] { f.auth.remove_user("nobody"); }), k::not_found);
  EXPECT_EQ(kind_of([&] { f.auth.set_password("nobody", "long enough"); }), k::not_found);
  EXPECT_EQ(kind_of([&] { f.auth.set_password("carla", "short"); }), k::weak_password);
  EXPECT_EQ(kind_of([&] { f.auth.remove_user("admin"); }), k::last_admin);
  // With a second admin the first may go.
  f.auth.add_user("j.smith-2", role::admin, "long enough", t0);
  f.auth.remove_user("admin");
  ASSERT_EQ(f.auth.users().size(), 2u);
}

TEST(auth_service, users_are_listed_by_id_with_their_roles) {
  fixture f;
  const auto u = f.auth.users();
  ASSERT_EQ(u.size(), 2u);
  EXPECT_EQ(u[0].name, "admin");
  EXPECT_EQ(u[0].r, role::admin);
  EXPECT_EQ(u[0].created_t_s, t0);
  EXPECT_EQ(u[1].name, "carla");
  EXPECT_EQ(u[1].r, role::clinician);
  EXPECT_LT(u[0].id, u[1].id);
}

TEST(auth_service, roles_parse_from_and_print_as_their_names) {
  EXPECT_EQ(parse_role("clinician"), role::clinician);
  EXPECT_EQ(parse_role("admin"), role::admin);
  EXPECT_FALSE(parse_role("Admin"));
  EXPECT_FALSE(parse_role(""));
  EXPECT_EQ(role_name(role::clinician), "clinician");
  EXPECT_EQ(role_name(role::admin), "admin");
}

TEST(auth_service, the_csrf_token_is_checked_for_sessions_only) {
  fixture f;
  const auto s = login_ok(f.auth, "carla", "carla-password", t0);
  const auto p = *f.auth.session(s.session_id, t0);
  EXPECT_TRUE(csrf_ok(p, s.csrf_token));
  EXPECT_FALSE(csrf_ok(p, ""));
  EXPECT_FALSE(csrf_ok(p, s.session_id));
  const auto b = *f.auth.bearer(f.auth.create_token("carla", std::nullopt, t0).token, t0);
  EXPECT_TRUE(csrf_ok(b, ""));
  EXPECT_FALSE(csrf_ok(principal{}, ""));  // neither session nor token
}

TEST(auth_service, the_access_log_folds_a_batch_and_lists_newest_first) {
  fixture f;
  const auto s = *f.auth.session(login_ok(f.auth, "carla", "carla-password", t0).session_id, t0);
  const auto b = *f.auth.bearer(f.auth.create_token("admin", std::nullopt, t0).token, t0);
  for (int i = 0; i < 5; ++i) f.auth.record_access(s, "episodes", "w-1", "192.0.2.1", t0 + 0.1 * i);
  f.auth.record_access(b, "export.csv", "w-1", "192.0.2.9", t0 + 0.5);
  f.auth.record_access(s, "episodes", "w-1", "192.0.2.1", t0 + 2);  // a later batch
  const auto log = f.auth.access_log(t0 - 1, t0 + 10, 100);
  ASSERT_EQ(log.size(), 3u);
  EXPECT_EQ(log[0].t_s, t0 + 2);
  EXPECT_EQ(log[0].count, 1);
  EXPECT_EQ(log[1].action, "export.csv");
  EXPECT_EQ(log[1].user, "admin");
  EXPECT_EQ(log[1].token_id, b.token_id);
  EXPECT_EQ(log[1].remote_addr, "192.0.2.9");
  EXPECT_EQ(log[2].t_s, t0);
  EXPECT_EQ(log[2].count, 5);
  EXPECT_EQ(log[2].user, "carla");
  EXPECT_EQ(log[2].wearer_id, "w-1");
  EXPECT_FALSE(log[2].token_id);
  EXPECT_EQ(f.auth.access_log(t0 - 1, t0 + 10, 1).size(), 1u);
  EXPECT_EQ(f.auth.access_log(t0 + 1, t0 + 10, 100).size(), 1u);
}

TEST(auth_service, the_access_log_is_written_at_destruction_and_outlives_its_user) {
  insoled::test::temp_dir dir;
  {
    auth_service a(dir.file("db"), test_limits(), password_cost::minimal);
    a.add_user("admin", role::admin, "admin-password", t0);
    a.add_user("carla", role::clinician, "carla-password", t0);
    const auto p = *a.session(login_ok(a, "carla", "carla-password", t0).session_id, t0);
    a.record_access(p, "status", "w-1", "192.0.2.1", t0);
    a.remove_user("carla");
  }
  auth_service b(dir.file("db"), test_limits(), password_cost::minimal);
  const auto log = b.access_log(0, t0 + 1, 10);
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log[0].user, "carla");
}

TEST(auth_service, the_first_start_creates_admin_once_with_a_password_that_logs_in) {
  insoled::test::temp_dir dir;
  auth_service a(dir.file("db"), test_limits(), password_cost::minimal);
  const auto password = a.ensure_admin(t0);
  ASSERT_TRUE(password);
  EXPECT_EQ(password->size(), 20u);
  EXPECT_FALSE(a.ensure_admin(t0 + 1));
  const auto u = a.users();
  ASSERT_EQ(u.size(), 1u);
  EXPECT_EQ(u[0].name, "admin");
  EXPECT_EQ(u[0].r, role::admin);
  EXPECT_EQ(a.login("admin", *password, "127.0.0.1", t0 + 2).result, outcome::ok);
}

TEST(auth_service, no_admin_is_made_when_any_user_exists) {
  insoled::test::temp_dir dir;
  auth_service a(dir.file("db"), test_limits(), password_cost::minimal);
  a.add_user("carla", role::clinician, "carla-password", t0);
  EXPECT_FALSE(a.ensure_admin(t0));
  EXPECT_EQ(a.users().size(), 1u);
}
