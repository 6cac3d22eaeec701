// The failed-login limiter: counting in a window, lockout and recovery with an injected clock,
// and its bounded memory under many keys.
#include "server/auth/login_limiter.hpp"

#include <string>

#include <gtest/gtest.h>

using insoled::config::auth_limits;
using insoled::server::auth::login_limiter;

namespace {

auth_limits limits(int failures = 3, double window_s = 60, double lockout_s = 300, std::size_t tracked = 100) {
  auth_limits l;
  l.login_max_failures = failures;
  l.login_window_s = window_s;
  l.login_lockout_s = lockout_s;
  l.login_tracked_max = tracked;
  return l;
}

}  // namespace

TEST(login_limiter, locks_a_key_at_its_last_allowed_failure_and_frees_it_after_the_lockout) {
  login_limiter l(limits());
  l.failed("bob", 1000);
  l.failed("bob", 1001);
  EXPECT_EQ(l.blocked_for_s("bob", 1002), 0);
  l.failed("bob", 1002);
  EXPECT_EQ(l.blocked_for_s("bob", 1002), 300);
  EXPECT_EQ(l.blocked_for_s("bob", 1101.5), 201);  // rounded up
  EXPECT_EQ(l.blocked_for_s("alice", 1002), 0);    // per key
  EXPECT_EQ(l.blocked_for_s("bob", 1302), 0);
  // The count starts again after a lockout.
  l.failed("bob", 1302);
  EXPECT_EQ(l.blocked_for_s("bob", 1302), 0);
}

TEST(login_limiter, failures_outside_the_window_do_not_add_up) {
  login_limiter l(limits());
  l.failed("bob", 0);
  l.failed("bob", 30);
  l.failed("bob", 61);  // the window of the first failure has passed: a new window
  l.failed("bob", 100);
  EXPECT_EQ(l.blocked_for_s("bob", 100), 0);
  l.failed("bob", 110);
  EXPECT_GT(l.blocked_for_s("bob", 110), 0);
}

TEST(login_limiter, attempts_while_locked_do_not_extend_the_lockout) {
  login_limiter l(limits());
  for (int i = 0; i < 3; ++i) l.failed("bob", 0);
  l.failed("bob", 100);
  EXPECT_EQ(l.blocked_for_s("bob", 100), 200);
}

TEST(login_limiter, forget_clears_a_key) {
  login_limiter l(limits());
  l.failed("bob", 0);
  l.failed("bob", 1);
  l.forget("bob");
  l.failed("bob", 2);
  EXPECT_EQ(l.blocked_for_s("bob", 2), 0);
}

TEST(login_limiter, many_keys_stay_within_the_bound_and_a_locked_key_outlives_the_others) {
  login_limiter l(limits(3, 60, 300, 100));
  for (int i = 0; i < 3; ++i) l.failed("victim", 0);
  ASSERT_GT(l.blocked_for_s("victim", 0), 0);
  for (int i = 0; i < 100000; ++i) l.failed("10.0." + std::to_string(i / 256) + "." + std::to_string(i % 256), 1);
  EXPECT_LE(l.tracked(), 100u);
  EXPECT_GT(l.blocked_for_s("victim", 2), 0);
}

TEST(login_limiter, forgotten_keys_make_room_first) {
  login_limiter l(limits(3, 60, 300, 100));
  for (int i = 0; i < 100; ++i) l.failed("a" + std::to_string(i), 0);
  EXPECT_EQ(l.tracked(), 100u);
  l.failed("late", 1000);  // every old window has passed
  EXPECT_EQ(l.tracked(), 1u);
}

TEST(login_limiter, long_keys_are_cut) {
  login_limiter l(limits());
  const std::string a(300, 'x');
  const std::string b = std::string(256, 'x') + "different tail";
  for (int i = 0; i < 3; ++i) l.failed(a, 0);
  EXPECT_GT(l.blocked_for_s(b, 0), 0);
}
