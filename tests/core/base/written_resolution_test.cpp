#include "core/base/written_resolution.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/base/text_buffer.hpp"

namespace insoled::core {
namespace {

TEST(round_to_decimals, gives_the_double_nearest_to_the_rounded_decimal) {
  // The artefacts seen in the record before: float32 and epoch-second subtractions.
  EXPECT_EQ(shortest_decimal(round_to_ms(5.130000114440918)), "5.13");
  EXPECT_EQ(shortest_decimal(round_to_ms(1796886292.7029998)), "1796886292.703");
  EXPECT_EQ(shortest_decimal(round_to_ms(1796886297.833 - 1796886292.703)), "5.13");
  EXPECT_EQ(shortest_decimal(round_to_decimals(11.695906171834261, cadence_decimals)), "11.7");
  EXPECT_EQ(shortest_decimal(round_to_decimals(0.9973148625926722, probability_decimals)), "0.9973");
  EXPECT_EQ(round_to_decimals(1.8895000020662944, minutes_decimals), 1.8895);
}

TEST(round_to_decimals, rounds_halves_away_from_zero_and_never_writes_minus_zero) {
  EXPECT_EQ(round_to_decimals(2.5, 0), 3.0);
  EXPECT_EQ(round_to_decimals(-2.5, 0), -3.0);
  EXPECT_FALSE(std::signbit(round_to_ms(-0.0001)));
  EXPECT_EQ(round_to_ms(-0.0001), 0.0);
}

TEST(round_to_decimals, leaves_huge_and_non_finite_values_as_they_are) {
  EXPECT_EQ(round_to_ms(1e300), 1e300);
  EXPECT_EQ(round_to_ms(1e13 + 0.5), 1e13 + 0.5);  // 1e16 after scaling: every double is whole
  EXPECT_TRUE(std::isnan(round_to_ms(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_EQ(round_to_ms(std::numeric_limits<double>::infinity()), std::numeric_limits<double>::infinity());
}

TEST(round_to_decimals, clamps_the_places_to_0_through_9) {
  EXPECT_EQ(round_to_decimals(1.25, -3), 1.0);
  EXPECT_EQ(round_to_decimals(0.1234567891234, 12), round_to_decimals(0.1234567891234, 9));
}

}  // namespace
}  // namespace insoled::core
