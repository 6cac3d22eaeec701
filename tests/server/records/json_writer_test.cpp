// The text JSON writer of the exports (server/records/json_writer.hpp): what it writes,
// nlohmann-json reads back.
#include "server/records/json_writer.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace insoled::server::records;

TEST(json_writer, writes_what_nlohmann_reads_back) {
  std::string out;
  json_writer j(out);
  j.begin_object();
  j.key("a").begin_array().value(1.5).value(30.0).value(-0.0).value(1e20).value(0.1).value(std::nan("")).end_array();
  j.key("s").value(std::string_view("q\"b\\n\n\x01\xff\xc3\xa9"));
  j.key("t").value(true).key("n").null().key("i").value(-42L);
  j.key("o").begin_object().end_object();
  j.end_object();
  EXPECT_EQ(
      out,
      "{\"a\":[1.5,30,-0,1e+20,0.1,null],\"s\":\"q\\\"b\\\\n\\n\\u0001\xef\xbf\xbd\xc3\xa9\",\"t\":true,\"n\":null,"
      "\"i\":-42,\"o\":{}}");
  const auto back = nlohmann::json::parse(out);
  EXPECT_EQ(back["a"][1].get<double>(), 30.0);
  EXPECT_EQ(back["a"][3].get<double>(), 1e20);
  EXPECT_EQ(back["s"].get<std::string>(), "q\"b\\n\n\x01\xef\xbf\xbd\xc3\xa9");
  std::string n;
  append_number(n, 123456789012345.0);
  EXPECT_EQ(n, "123456789012345");
  n.clear();
  append_number(n, std::numeric_limits<double>::infinity());
  EXPECT_EQ(n, "");  // the CSV's empty cell
}
