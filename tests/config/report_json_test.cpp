#include "config/report_json.hpp"

#include <cmath>

#include <gtest/gtest.h>

using namespace insoled;

TEST(report_json, has_the_shape_of_the_issue) {
  core::evaluation_summary s;
  s.standing = 0.98;
  s.walking = 0.97;
  s.mean = 0.975;
  s.off_feet = std::nan("");
  s.delay_start_ms = {-11.8, 7.8, 3};
  s.missed_stop = 1;
  s.samples = 1000;
  s.recordings = 2;
  const auto j = config::evaluation_json({{"tam", false, s}});
  EXPECT_NE(j.find("{\"methods\":{\"tam\":{"), std::string::npos) << j;
  EXPECT_NE(j.find("\"standing\":0.98"), std::string::npos) << j;
  EXPECT_NE(j.find("\"delay_start_ms\":{\"count\":3,\"mean\":-11.8,\"sd\":7.8}"), std::string::npos) << j;
  EXPECT_NE(j.find("\"delay_stop_ms\":{\"count\":0,\"mean\":null,\"sd\":null}"), std::string::npos) << j;
  EXPECT_NE(j.find("\"missed\":1"), std::string::npos) << j;
  EXPECT_NE(j.find("\"off_feet\":null"), std::string::npos) << j;
  EXPECT_NE(j.find("\"recordings\":2,\"samples\":1000}"), std::string::npos) << j;
  EXPECT_EQ(j.find('\n'), std::string::npos);
}
