#include "core/sim/sim_link_faults.hpp"

#include <vector>

#include <gtest/gtest.h>

#include "core/sim/sim_link.hpp"
#include "core/sim/sim_trial.hpp"
#include "core/wire/binary_frame_parser.hpp"

using namespace insoled::core;

TEST(sim_link_faults, parses_the_spec_table) {
  struct row {
    const char* spec;
    bool ok;
  };
  const row rows[] = {{"none", true},         {"bluetooth", true},    {"harsh", true},
                      {"drop=0.01", true},    {"drop=1.5", false},    {"garble=0.1,burst=0.2:8", true},
                      {"burst=0.1:0", false}, {"silence=30:2", true}, {"silence=30", false},
                      {"drift=-50", true},    {"drift=x", false},     {"jitter=1", false},
                      {"drop", false},        {"drop=0.1,,", false}};
  for (const auto& r : rows) {
    std::string why;
    EXPECT_EQ(parse_link_fault_spec(r.spec, &why).has_value(), r.ok) << r.spec;
    EXPECT_EQ(why.empty(), r.ok) << r.spec << ": " << why;
  }
  const auto f = parse_link_fault_spec("drop=0.25,burst=0.5:4,silence=10:1.5,drift=100", nullptr);
  ASSERT_TRUE(f);
  EXPECT_DOUBLE_EQ(f->drop_p, 0.25);
  EXPECT_EQ(f->burst_max_bytes, 4);
  EXPECT_DOUBLE_EQ(f->silence_s, 1.5);
  EXPECT_DOUBLE_EQ(f->drift_ppm, 100);
}

TEST(sim_link_faults, parser_sees_the_faults_the_link_made) {
  const auto w = make_cohort(sim_group::healthy, 1, 1).front();
  auto sim = make_trial_simulator(w, 1, 1);
  const auto spec = parse_link_fault_spec("drop=0.05,garble=0.02,burst=0.02:16,drift=1000", nullptr);
  simulated_link link(sim, wire_format::binary, *spec, 3);
  binary_frame_parser parser;
  std::vector<raw_frame> frames;
  std::size_t samples = 0;
  while (!link.done()) {
    const auto& b = link.next_bytes();
    ++samples;
    parser.feed({reinterpret_cast<const std::uint8_t*>(b.data()), b.size()}, frames);
  }
  const auto& c = parser.counters();
  EXPECT_GT(c.lost_samples, samples / 40);
  EXPECT_GT(c.crc_errors + c.bad_version + c.out_of_range, 0u);
  EXPECT_GT(c.bytes_skipped, 0u);
  EXPECT_LT(frames.size(), samples);
  EXPECT_GT(frames.size(), samples * 8 / 10);
  // Drift: 1000 ppm fast.
  const auto& last = frames.back();
  EXPECT_NEAR(static_cast<double>(last.t_ms), last.seq * 10.0 * 1.001, 1.5);
}

TEST(sim_link_faults, silence_loses_whole_seconds) {
  link_fault_spec f;
  f.silence_every_s = 5;
  f.silence_s = 2;
  link_faults faults(f, 11);
  int lost = 0, n = 0;
  for (int i = 0; i < 100 * 600; ++i, ++n) lost += !faults.delivered(i / 100.0);
  // About 2 s silent per 7 s.
  EXPECT_NEAR(static_cast<double>(lost) / n, 2.0 / 7.0, 0.08);
}
