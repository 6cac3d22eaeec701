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

TEST(command_line, unknown_command_is_a_usage_error_on_one_line_that_names_it) {
  const auto r = run_insoled({"no-such-command"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("insoled: unknown command \"no-such-command\" (commands: run, decode, ", 0), 0u) << r.err;
}

TEST(command_line, a_usage_error_of_a_nested_command_points_to_its_own_help) {
  const auto r = run_insoled({"simulate", "trials"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("(see insoled simulate trials --help)"), std::string::npos) << r.err;
}
