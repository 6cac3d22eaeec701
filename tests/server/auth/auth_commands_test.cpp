// `insoled user ...` and `insoled token ...` end to end with the real executable on a real
// database file (passwords on stdin), checked through the auth service the daemon uses; and the
// first start of `insoled run`, which creates `admin` and logs its password once.
#include <regex>
#include <signal.h>

#include <gtest/gtest.h>

#include "server/auth/auth_service.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/process.hpp"
#include "tests/support/temp_dir.hpp"

using namespace insoled;
using namespace std::chrono_literals;
using server::auth::auth_service;
using test::last_line;
using outcome = server::auth::login_result::outcome;

namespace {

double now_s() { return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count(); }

// `insoled ARGS... --set storage.database=<the test's file>`, with stdin.
struct database_cli {
  test::temp_dir dir;
  std::string db = dir.file("insoled.db");

  test::process_result run(std::vector<std::string> args, const std::string& in = {}) {
    args.push_back("--set");
    args.push_back("storage.database=" + db);
    return test::run_insoled(args, in, 60s);
  }
};

}  // namespace

TEST(auth_commands, user_add_list_passwd_remove_with_the_password_on_stdin) {
  database_cli c;
  auto r = c.run({"user", "add", "carla", "--role", "clinician"}, "carla-password\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "added user carla (clinician)\n");
  r = c.run({"user", "add", "root", "--role", "admin"}, "root-password\r\n");  // a CRLF line too
  ASSERT_EQ(r.exit_code, 0) << r.err;

  r = c.run({"user", "list"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::regex_match(r.out, std::regex("1\tcarla\tclinician\t20[0-9-]+T[0-9:]+Z\n"
                                                 "2\troot\tadmin\t20[0-9-]+T[0-9:]+Z\n")))
      << r.out;
  {
    auth_service a(c.db);
    EXPECT_EQ(a.login("carla", "carla-password", "127.0.0.1", now_s()).result, outcome::ok);
    EXPECT_EQ(a.login("root", "root-password", "127.0.0.1", now_s()).result, outcome::ok);
  }

  r = c.run({"user", "passwd", "carla"}, "another-password\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "password of carla changed\n");
  {
    auth_service a(c.db);
    EXPECT_EQ(a.login("carla", "carla-password", "127.0.0.1", now_s()).result, outcome::bad_credentials);
    EXPECT_EQ(a.login("carla", "another-password", "127.0.0.2", now_s()).result, outcome::ok);
  }

  r = c.run({"user", "remove", "carla"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "removed user carla\n");
  r = c.run({"user", "list"});
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
}

TEST(auth_commands, user_failures_exit_1_with_one_line) {
  database_cli c;
  ASSERT_EQ(c.run({"user", "add", "root", "--role", "admin"}, "root-password\n").exit_code, 0);
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"user", "add", "root", "--role", "admin"}, "insoled user add: user 'root' exists already\n"},
      {{"user", "add", "Root"},
       "insoled user add: user name 'Root' is not 1-64 characters of a-z, 0-9, '.', '_', '-' starting with a "
       "letter or digit\n"},
      {{"user", "passwd", "nobody"}, "insoled user passwd: no user 'nobody'\n"},
      {{"user", "remove", "root"},
       "insoled user remove: 'root' is the only admin; add another admin before removing it\n"},
      {{"token", "create", "--user", "nobody"}, "insoled token create: no user 'nobody'\n"},
      {{"token", "revoke", "99"}, "insoled token revoke: no token 99\n"},
  };
  for (const auto& [args, line] : cases) {
    const auto r = c.run(args, "some-password\n");
    EXPECT_EQ(r.exit_code, 1) << args[1];
    EXPECT_EQ(r.err, line);
  }
  // A short password and an empty stdin.
  auto r = c.run({"user", "add", "dora"}, "short\n");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "insoled user add: a password has 8 to 1024 characters, this one has 5\n");
  r = c.run({"user", "add", "dora"}, "");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "insoled user add: no password: standard input ended\n");
}

TEST(auth_commands, usage_errors_exit_2) {
  database_cli c;
  for (const auto& args :
       std::vector<std::vector<std::string>>{{"user"},
                                             {"user", "add"},
                                             {"user", "add", "dora", "--role", "boss"},
                                             {"token"},
                                             {"token", "create"},
                                             {"token", "create", "--user", "x", "--expires-days", "0"},
                                             {"token", "revoke", "seven"}}) {
    const auto r = c.run(args, "some-password\n");
    EXPECT_EQ(r.exit_code, 2) << args.back() << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(auth_commands, without_a_database_there_are_no_users) {
  const auto r = test::run_insoled({"user", "list", "--set", "storage.database="}, {}, 30s);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "insoled user list: storage.database is empty (store nothing): there is no database to keep users in\n");
}

TEST(auth_commands, the_database_comes_from_the_configuration_file_as_for_run) {
  database_cli c;
  const auto config = c.dir.write("insoled.json", R"({"storage": {"database": ")" + c.db + R"("}})");
  auto r = test::run_insoled({"user", "add", "carla", "--config", config}, "carla-password\n", 60s);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auth_service a(c.db);
  ASSERT_EQ(a.users().size(), 1u);
  EXPECT_EQ(a.users()[0].name, "carla");
}

TEST(auth_commands, token_create_prints_a_token_on_its_last_line_that_bearer_accepts_until_revoked) {
  database_cli c;
  ASSERT_EQ(c.run({"user", "add", "carla"}, "carla-password\n").exit_code, 0);
  auto r = c.run({"token", "create", "--user", "carla", "--expires-days", "7"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string token = last_line(r.out);
  EXPECT_TRUE(std::regex_match(token, std::regex("insoled_[A-Za-z0-9_-]{43}"))) << r.out;
  EXPECT_NE(r.out.find("token 1 for carla, expires 20"), std::string::npos) << r.out;
  {
    auth_service a(c.db);
    const auto p = a.bearer(token, now_s());
    ASSERT_TRUE(p);
    EXPECT_EQ(p->user, "carla");
    EXPECT_EQ(p->token_id, 1);
    EXPECT_FALSE(a.bearer(token, now_s() + 8 * 86400.0));
  }
  r = c.run({"token", "create", "--user", "carla"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("never expires"), std::string::npos) << r.out;

  r = c.run({"token", "list"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::regex_match(r.out, std::regex("1\tcarla\t[0-9TZ:-]+\t20[0-9TZ:-]+\tactive\n"
                                                 "2\tcarla\t[0-9TZ:-]+\tnever\tactive\n")))
      << r.out;
  EXPECT_EQ(r.out.find(token), std::string::npos);

  r = c.run({"token", "revoke", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "revoked token 1\n");
  auth_service a(c.db);
  EXPECT_FALSE(a.bearer(token, now_s()));
  r = c.run({"token", "list"});
  EXPECT_NE(r.out.find("\trevoked\n"), std::string::npos) << r.out;
}

TEST(auth_commands, the_first_run_creates_admin_and_logs_its_password_once) {
  test::temp_dir dir;
  const std::string db = dir.file("insoled.db");
  // The port is the one the kernel chose (http.port=0), so that parallel tests never collide.
  const std::regex line(
      "dashboard: http://127\\.0\\.0\\.1:[0-9]+/ — log in as admin with password ([A-Za-z0-9_-]{20})\n");
  std::string password;
  {
    test::child_process daemon(test::insoled_argv({"run", "--set", "http.port=0", "--set", "storage.database=" + db}));
    ASSERT_TRUE(daemon.wait_for_stderr("link: up", 30s)) << daemon.err();
    daemon.signal(SIGTERM);
    EXPECT_EQ(daemon.wait(20s), 0) << daemon.err();
    std::smatch m;
    const std::string err = daemon.err();
    ASSERT_TRUE(std::regex_search(err, m, line)) << err;
    password = m[1];
  }
  {
    auth_service a(db);
    EXPECT_EQ(a.login("admin", password, "127.0.0.1", now_s()).result, outcome::ok);
  }
  test::child_process again(test::insoled_argv({"run", "--set", "http.port=0", "--set", "storage.database=" + db}));
  ASSERT_TRUE(again.wait_for_stderr("link: up", 30s)) << again.err();
  again.signal(SIGTERM);
  EXPECT_EQ(again.wait(20s), 0) << again.err();
  EXPECT_EQ(again.err().find("log in as admin"), std::string::npos) << again.err();
}
