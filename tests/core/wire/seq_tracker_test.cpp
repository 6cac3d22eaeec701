#include "core/wire/seq_tracker.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

using insoled::core::seq_tracker;

namespace {

struct step {
  std::uint16_t seq;
  std::uint32_t t_ms;
  std::uint32_t lost;  // expected
};

struct seq_case {
  std::string legend;
  std::vector<step> steps;
};

const std::vector<seq_case> cases = {
    {"first frame has no loss", {{500, 7, 0}}},
    {"consecutive frames lose nothing", {{1, 10, 0}, {2, 20, 0}, {3, 30, 0}}},
    {"a gap counts the missing samples", {{10, 100, 0}, {13, 130, 2}, {14, 140, 0}}},
    {"seq wraps 65535 to 0 without loss", {{65534, 0, 0}, {65535, 10, 0}, {0, 20, 0}, {1, 30, 0}}},
    {"a gap across the seq wrap", {{65534, 0, 0}, {2, 40, 3}}},
    {"t_ms wraps without counting a restart", {{7, 0xFFFFFFF6u, 0}, {8, 0, 0}, {10, 20, 1}}},
    {"a duplicate seq is not a loss of 65535", {{5, 50, 0}, {5, 50, 0}, {6, 60, 0}}},
    {"the clock going back is a restart, not a loss", {{40000, 400000, 0}, {0, 0, 0}, {1, 10, 0}, {3, 30, 1}}},
    {"a gap longer than a whole seq cycle is recovered from the clock",
     {{100, 0, 0}, {110, (65536 + 10) * 10, 65536 + 9}}},
    {"the clock adds no cycle when it is only a little ahead", {{100, 0, 0}, {110, 30000 * 10, 9}}},
    {"a slow clock never subtracts loss", {{100, 0, 0}, {200, 10, 99}}},
};

}  // namespace

TEST(seq_tracker, follows_the_table_of_edge_cases) {
  for (const auto& c : cases) {
    seq_tracker t;
    for (std::size_t i = 0; i < c.steps.size(); ++i) {
      const auto& s = c.steps[i];
      EXPECT_EQ(t.on_frame(s.seq, s.t_ms), s.lost) << c.legend << ", step " << i;
    }
  }
}

TEST(seq_tracker, reset_makes_the_next_frame_the_first) {
  seq_tracker t;
  EXPECT_EQ(t.on_frame(10, 100), 0u);
  t.reset();
  EXPECT_EQ(t.on_frame(300, 3000), 0u);
  EXPECT_EQ(t.on_frame(302, 3020), 1u);
}
