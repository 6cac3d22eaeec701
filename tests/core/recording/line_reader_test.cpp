#include "core/recording/line_reader.hpp"

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

using namespace insoled::core;

namespace {

// Every line of `text`, read with a small buffer so that lines cross block boundaries.
std::vector<std::string> lines_of(const std::string& text, std::size_t max_line_bytes) {
  std::istringstream in(text);
  line_reader reader(in, max_line_bytes);
  std::vector<std::string> out;
  while (const auto line = reader.next()) out.emplace_back(*line);
  EXPECT_FALSE(reader.problem());
  EXPECT_EQ(reader.line(), out.size());
  return out;
}

}  // namespace

TEST(line_reader, splits_lines_across_block_boundaries) {
  std::string text;
  std::vector<std::string> expected;
  for (int i = 0; i < 200; ++i) {
    expected.push_back(std::string(static_cast<std::size_t>(i % 9), 'a') + std::to_string(i));
    text += expected.back() + (i % 3 == 0 ? "\r\n" : "\n");
  }
  for (const std::size_t max : {11u, 12u, 13u, 64u, 1000u}) EXPECT_EQ(lines_of(text, max), expected);
}

TEST(line_reader, keeps_empty_lines_and_a_last_line_without_newline) {
  EXPECT_EQ(lines_of("a\n\n\r\nb", 16), (std::vector<std::string>{"a", "", "", "b"}));
  EXPECT_EQ(lines_of("", 16), (std::vector<std::string>{}));
  EXPECT_EQ(lines_of("\n", 16), (std::vector<std::string>{""}));
}

TEST(line_reader, accepts_lines_of_exactly_the_limit) {
  EXPECT_EQ(lines_of("12345678\r\n12345678\n12345678", 8),
            (std::vector<std::string>{"12345678", "12345678", "12345678"}));
}

TEST(line_reader, refuses_a_line_over_the_limit) {
  for (const std::string text : {"ok\n123456789\nok\n", "ok\n123456789\r\nok\n", "ok\n123456789"}) {
    std::istringstream in(text);
    line_reader reader(in, 8);
    EXPECT_EQ(reader.next(), "ok");
    EXPECT_FALSE(reader.next());
    ASSERT_TRUE(reader.problem());
    EXPECT_EQ(reader.line(), 2u);
    EXPECT_EQ(reader.problem()->message, "expected a line of at most 8 bytes, got a longer one");
    EXPECT_FALSE(reader.next());
  }
}

TEST(line_reader, grows_its_buffer_for_lines_longer_than_a_block) {
  const std::string longer(300000, 'y');
  EXPECT_EQ(lines_of("a\n" + longer + "\nb\n", 400000), (std::vector<std::string>{"a", longer, "b"}));
}
