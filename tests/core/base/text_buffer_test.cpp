#include "core/base/text_buffer.hpp"

#include <limits>
#include <sstream>

#include <gtest/gtest.h>

namespace insoled::core {
namespace {

TEST(shortest_decimal, reads_back_to_the_same_double_in_the_fewest_digits) {
  EXPECT_EQ(shortest_decimal(0.01), "0.01");
  EXPECT_EQ(shortest_decimal(50.0), "50");
  EXPECT_EQ(shortest_decimal(4294967295.0), "4294967295");
  EXPECT_EQ(shortest_decimal(-2.5), "-2.5");
  EXPECT_EQ(std::stod(shortest_decimal(0.1 + 0.2)), 0.1 + 0.2);
}

TEST(rounded_decimal, rounds_to_the_places_and_drops_trailing_zeros) {
  EXPECT_EQ(rounded_decimal(3.2100000000000364, 2), "3.21");
  EXPECT_EQ(rounded_decimal(30.0, 2), "30");
  EXPECT_EQ(rounded_decimal(0.5, 2), "0.5");
  EXPECT_EQ(rounded_decimal(2.999, 2), "3");
  EXPECT_EQ(rounded_decimal(1234.5678, 0), "1235");
  EXPECT_EQ(rounded_decimal(-0.001, 2), "0");
  EXPECT_EQ(rounded_decimal(-1.25, 1), "-1.2");  // round half to even on the exact binary value
}

TEST(rounded_decimal, falls_back_to_the_shortest_form_where_fixed_does_not_fit) {
  EXPECT_EQ(rounded_decimal(1e300, 2), "1e+300");
  EXPECT_EQ(rounded_decimal(std::numeric_limits<double>::infinity(), 2), "inf");
}

TEST(text_buffer, writes_numbers_and_text_in_order_when_flushed) {
  std::ostringstream out;
  {
    text_buffer b(out, 8);
    b.put("t_s,");
    b.put_number(0.25);
    b.put('\n');
  }
  EXPECT_EQ(out.str(), "t_s,0.25\n");
}

}  // namespace
}  // namespace insoled::core
