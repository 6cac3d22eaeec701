#include <gtest/gtest.h>

#include "tests/support/process.hpp"

using insoled::test::run_insoled;

TEST(command_line, help_lists_commands_and_exits_zero) {
  const auto r = run_insoled({"--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("insoled"), std::string::npos);
}

TEST(command_line, no_command_is_a_usage_error_on_one_line) {
  const auto r = run_insoled({});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(command_line, unknown_command_is_a_usage_error_on_one_line) {
  const auto r = run_insoled({"no-such-command"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}
