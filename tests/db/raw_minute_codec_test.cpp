// The raw samples' encoding (db/raw_minute_codec.hpp): round trips, the byte layout as documented,
// and rows that are not well formed.
#include "db/raw_minute_codec.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

using namespace insoled;
using db::raw_sample;

namespace {

constexpr double t0 = 1'780'000'020.0;

std::vector<std::byte> encode(const std::vector<raw_sample>& samples) {
  db::raw_minute_encoder e;
  for (const auto& s : samples) e.push(s.t_s, s.adc);
  return e.finish();
}

// A minute at 100 Hz: walking-like swings on every sensor plus noise, a few lost samples, a
// 2.5 s link gap and a clock 150 ppm slow.
std::vector<raw_sample> minute_of_samples() {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0, 3);
  std::vector<raw_sample> out;
  double t = t0 + 0.004;
  for (int i = 0; i < 6000; ++i) {
    if (i == 1000) t += 0.03;  // three lost samples
    if (i == 3000) t += 2.5;   // the link was down
    if (t >= t0 + 60) break;
    raw_sample s;
    s.t_s = t;
    for (std::size_t k = 0; k < s.adc.size(); ++k) {
      const double v =
          2000 + 1900 * std::sin(2 * std::numbers::pi * (i * 0.01 + 0.1 * static_cast<double>(k))) + noise(rng);
      s.adc[k] = static_cast<std::uint16_t>(std::clamp(v, 0.0, 4095.0));
    }
    s.adc[3] = 0;                     // an unloaded sensor
    if (i % 7 == 0) s.adc[9] = 4095;  // a saturated one
    out.push_back(s);
    t += 0.01 * (1 + 150e-6);
  }
  return out;
}

template <class T>
T at(const std::vector<std::byte>& d, std::size_t offset) {
  T v;
  std::memcpy(&v, d.data() + offset, sizeof v);
  return v;
}

}  // namespace

TEST(raw_minute_codec, a_minute_round_trips_counts_exactly_and_times_within_half_a_millisecond) {
  const auto samples = minute_of_samples();
  const auto data = encode(samples);
  const auto back = db::decode_raw_minute(data);
  ASSERT_TRUE(back);
  ASSERT_EQ(back->size(), samples.size());
  double worst_s = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    EXPECT_EQ((*back)[i].adc, samples[i].adc) << i;
    worst_s = std::max(worst_s, std::abs((*back)[i].t_s - samples[i].t_s));
  }
  EXPECT_LE(worst_s, (db::max_time_error_us + 1) * 1e-6);
  EXPECT_GT(worst_s, 0.0);  // drift is corrected in steps, not stored per sample
  // Compact: well under the 15 bytes a sample of ten 12-bit counts takes packed.
  EXPECT_LT(static_cast<double>(data.size()) / static_cast<double>(samples.size()), 15.0);
}

TEST(raw_minute_codec, the_header_is_laid_out_as_documented) {
  auto samples = minute_of_samples();
  samples.resize(40);
  const auto data = encode(samples);
  ASSERT_GE(data.size(), 41u);
  EXPECT_EQ(at<std::uint8_t>(data, 0), 1);
  EXPECT_EQ(at<double>(data, 1), samples[0].t_s);
  EXPECT_EQ(at<std::uint32_t>(data, 9), 40u);
  EXPECT_EQ(at<std::uint32_t>(data, 13), 10000u);
  EXPECT_EQ(at<std::uint32_t>(data, 17), 0u);  // 40 samples of drift: < 0.5 ms, no correction
  for (std::size_t k = 0; k < 10; ++k) EXPECT_EQ(at<std::uint16_t>(data, 21 + 2 * k), samples[0].adc[k]) << k;
  // 39 deltas: blocks of 16, 16 and 7 samples, each 5 bytes of widths and the packed values.
  std::size_t offset = 41;
  for (const std::size_t m : {16u, 16u, 7u}) {
    std::size_t values = 0;
    for (std::size_t k = 0; k < 10; ++k) {
      const unsigned w = (std::to_integer<unsigned>(data[offset + k / 2]) >> (k % 2 * 4)) & 0xf;
      EXPECT_LE(w, 13u);
      values += (m * w + 7) / 8;
    }
    offset += 5 + values;
  }
  EXPECT_EQ(offset, data.size());
}

TEST(raw_minute_codec, a_gap_is_one_correction_of_its_length) {
  std::vector<raw_sample> samples(3);
  samples[0].t_s = t0;
  samples[1].t_s = t0 + 0.01;
  samples[2].t_s = t0 + 5.01;  // 4.99 s later
  samples[2].adc.fill(4095);
  const auto data = encode(samples);
  EXPECT_EQ(at<std::uint32_t>(data, 17), 1u);
  EXPECT_EQ(at<std::uint32_t>(data, 41), 2u);        // at sample 2
  EXPECT_EQ(at<std::int32_t>(data, 45), 4'990'000);  // beyond the nominal period
  const auto back = db::decode_raw_minute(data);
  ASSERT_TRUE(back);
  EXPECT_NEAR((*back)[2].t_s, t0 + 5.01, 1e-6);
  EXPECT_EQ((*back)[2].adc[0], 4095);
}

TEST(raw_minute_codec, a_single_sample_and_constant_counts_are_tiny) {
  std::vector<raw_sample> one(1);
  one[0].t_s = t0;
  one[0].adc.fill(1234);
  EXPECT_EQ(encode(one).size(), 41u);
  std::vector<raw_sample> flat;
  for (int i = 0; i < 6000; ++i) flat.push_back({t0 + i * 0.01, one[0].adc});
  const auto data = encode(flat);
  EXPECT_EQ(data.size(), 41u + 375u * 5u);  // 5999 deltas: 375 blocks of widths 0
  ASSERT_TRUE(db::decode_raw_minute(data));
  EXPECT_EQ(db::decode_raw_minute(data)->back(), flat.back());
}

TEST(raw_minute_codec, counts_above_4095_are_stored_as_4095) {
  db::raw_minute_encoder e;
  core::adc_array a{};
  a[4] = 5000;
  e.push(t0, a);
  const auto back = db::decode_raw_minute(e.finish());
  ASSERT_TRUE(back);
  EXPECT_EQ((*back)[0].adc[4], 4095);
}

TEST(raw_minute_codec, rows_that_are_not_well_formed_decode_to_nothing) {
  auto samples = minute_of_samples();
  samples.resize(100);
  samples[50].t_s += 1;  // a correction
  for (std::size_t i = 51; i < samples.size(); ++i) samples[i].t_s += 1;
  const auto good = encode(samples);
  ASSERT_TRUE(db::decode_raw_minute(good));
  struct bad {
    const char* legend;
    std::vector<std::byte> data;
  };
  auto with = [&](std::size_t offset, std::byte v) {
    auto d = good;
    d[offset] = v;
    return d;
  };
  std::vector<bad> cases = {
      {"empty", {}},
      {"header only half there", std::vector<std::byte>(good.begin(), good.begin() + 20)},
      {"truncated by one byte", std::vector<std::byte>(good.begin(), good.end() - 1)},
      {"a trailing byte",
       [&] {
         auto d = good;
         d.push_back(std::byte{0});
         return d;
       }()},
      {"another format", with(0, std::byte{2})},
      {"no samples",
       [&] {
         auto d = good;
         std::memset(d.data() + 9, 0, 4);
         return d;
       }()},
      {"a first count above 4095", with(22, std::byte{0x10})},
      {"a correction index beyond the samples", with(41 + 2, std::byte{1})},
      {"a width above 13", with(41 + 8, std::byte{0xff})},
      {"a count of samples far beyond the bytes", with(12, std::byte{0x7f})},
  };
  for (const auto& c : cases) EXPECT_FALSE(db::decode_raw_minute(c.data)) << c.legend;
}

TEST(raw_minute_codec, corrupted_rows_decode_to_nothing_or_to_counts_in_range) {
  auto samples = minute_of_samples();
  samples.resize(500);
  const auto good = encode(samples);
  std::mt19937 rng(11);
  std::uniform_int_distribution<std::size_t> where(0, good.size() - 1);
  std::uniform_int_distribution<int> value(0, 255), how(0, 2);
  std::size_t decoded = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    auto d = good;
    switch (how(rng)) {
      case 0: d[where(rng)] = static_cast<std::byte>(value(rng)); break;                            // a byte changed
      case 1: d.resize(where(rng)); break;                                                          // truncated
      default: d.insert(d.begin() + static_cast<std::ptrdiff_t>(where(rng)), std::byte{0}); break;  // one more
    }
    const auto back = db::decode_raw_minute(d);
    if (!back) continue;
    ++decoded;
    for (const auto& s : *back)
      for (const auto c : s.adc) ASSERT_LE(c, 4095);
  }
  EXPECT_GT(decoded, 0u);  // a changed count or time can still be a well-formed row
}
