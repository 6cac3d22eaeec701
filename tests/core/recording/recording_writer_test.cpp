#include "core/recording/recording_writer.hpp"

#include <bit>
#include <cstdint>
#include <filesystem>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "core/recording/recording_reader.hpp"
#include "tests/core/recording/recording_test_text.hpp"

using namespace insoled::core;
using namespace insoled::core::test;

namespace {

std::string written(const recording& rec) {
  std::ostringstream out;
  recording_writer w(out);
  w.write_header(rec.header);
  for (const auto& s : rec.samples) w.write(s);
  w.flush();
  return out.str();
}

recording read_back(const std::string& text) {
  std::istringstream in(text);
  return read_recording(in, "written.csv");
}

void expect_bit_identical(const recording& a, const recording& b) {
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a.samples[i].t_s), std::bit_cast<std::uint64_t>(b.samples[i].t_s)) << i;
    for (std::size_t k = 0; k < sensor_count; ++k)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(a.samples[i].force_n[k]),
                std::bit_cast<std::uint64_t>(b.samples[i].force_n[k]))
          << i << " " << k;
    ASSERT_EQ(a.samples[i].reference, b.samples[i].reference) << i;
  }
}

// Samples with doubles of every kind a force can be: zero, tiny, subnormal, huge, full precision.
recording random_recording(std::size_t n) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> uniform(0.0, 200.0);
  std::uniform_int_distribution<int> kind(0, 9);
  recording rec;
  rec.header.has_state_column = true;
  double t = 0;
  for (std::size_t i = 0; i < n; ++i) {
    recorded_sample s;
    t += 0.01 * (1 + uniform(rng) / 1000);
    s.t_s = t;
    for (auto& f : s.force_n) {
      switch (kind(rng)) {
        case 0: f = 0; break;
        case 1: f = 4.9e-324 * static_cast<double>(rng() % 1000); break;
        case 2: f = uniform(rng) * 500; break;  // up to 100000 N: the largest a recording may hold is 102350 N
        case 3: f = uniform(rng) * 1e-300; break;
        case 4: f = static_cast<double>(rng() % 10000) / 100; break;
        default: f = uniform(rng); break;
      }
    }
    if (const auto code = rng() % 4; code < 3) s.reference = static_cast<state>(code);  // 3: no reference
    rec.samples.push_back(s);
  }
  return rec;
}

}  // namespace

TEST(recording_writer, writes_header_lines_in_protocol_order) {
  recording rec;
  rec.header.subject = "S07";
  rec.header.group = "patient";
  rec.header.height_m = 1.67;
  rec.header.fs_hz = 100;
  rec.header.extra = {{"source", "rig 3"}, {"b_note", "x"}};
  rec.samples.push_back({0.0, {6.12, 9.8, 4.33, 3.1, 22.4, 5.95, 10.2, 4.01, 2.88, 21.7}, state::standing});
  rec.samples.push_back({0.01, {0, 0, 0, 0, 0, 0, 0, 0, 0, 0.5}, std::nullopt});
  EXPECT_EQ(written(rec),
            "# insole-recording: 1\n# subject: S07\n# group: patient\n# height_m: 1.67\n# fs_hz: 100\n"
            "# b_note: x\n# source: rig 3\n" +
                header_row_with_state +
                "0,6.12,9.8,4.33,3.1,22.4,5.95,10.2,4.01,2.88,21.7,0\n"
                "0.01,0,0,0,0,0,0,0,0,0,0.5,\n");
}

TEST(recording_writer, leaves_out_what_is_not_set) {
  recording rec;
  rec.header.has_state_column = false;
  rec.header.fs_hz = 50;
  rec.samples.push_back({0.02, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, state::walking});
  EXPECT_EQ(written(rec),
            "# insole-recording: 1\n# fs_hz: 50\n" + header_row_without_state + "0.02,1,2,3,4,5,6,7,8,9,10\n");
}

TEST(recording_writer, writes_the_shortest_text_that_reads_back) {
  recording rec;
  rec.header.has_state_column = false;
  rec.samples.push_back({1.0 / 3, {0.1, 1e-7, 123456789012.0, 2.5e300, 0, 0, 0, 0, 0, 0}, std::nullopt});
  EXPECT_EQ(written(rec), "# insole-recording: 1\n# fs_hz: 100\n" + header_row_without_state +
                              "0.3333333333333333,0.1,1e-07,123456789012,2.5e+300,0,0,0,0,0,0\n");
}

TEST(recording_writer, round_trip_is_bit_exact) {
  auto rec = random_recording(30000);  // several MB: crosses every buffer boundary
  rec.header.subject = "round trip";
  rec.header.height_m = 1.0 / 3 + 1;
  rec.header.fs_hz = 99.999999999;
  rec.header.extra = {{"source", "random: seed 42"}};
  const auto back = read_back(written(rec));
  expect_bit_identical(rec, back);
  EXPECT_EQ(back.header.subject, rec.header.subject);
  EXPECT_EQ(back.header.height_m, rec.header.height_m);
  EXPECT_EQ(back.header.fs_hz, rec.header.fs_hz);
  EXPECT_EQ(back.header.extra, rec.header.extra);
  EXPECT_TRUE(back.header.has_state_column);
}

TEST(recording_writer, round_trip_without_state_column_drops_states) {
  auto rec = random_recording(100);
  rec.header.has_state_column = false;
  const auto back = read_back(written(rec));
  for (auto& s : rec.samples) s.reference.reset();
  expect_bit_identical(rec, back);
}

TEST(recording_writer, round_trips_a_real_recording_through_a_file) {
  const auto rec = read_recording(INSOLED_SHARED_DIR "/data/real/moticon/230927_102114.csv");
  const auto path =
      (std::filesystem::temp_directory_path() /
       ("insoled_writer_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + ".csv"))
          .string();
  write_recording(path, rec);
  const auto back = read_recording(path);
  std::filesystem::remove(path);
  expect_bit_identical(rec, back);
  EXPECT_EQ(back.header.subject, rec.header.subject);
  EXPECT_EQ(back.header.group, rec.header.group);
  EXPECT_EQ(back.header.height_m, rec.header.height_m);
  EXPECT_EQ(back.header.extra, rec.header.extra);
}

TEST(recording_writer, write_recording_throws_when_the_file_cannot_be_written) {
  EXPECT_THROW(write_recording("/nonexistent/dir/rec.csv", recording{}), std::runtime_error);
}

TEST(recording_writer, destructor_flushes) {
  std::ostringstream out;
  {
    recording_writer w(out);
    w.write_header(recording_header{});
  }
  EXPECT_EQ(out.str(), "# insole-recording: 1\n# fs_hz: 100\n" + header_row_with_state);
}
