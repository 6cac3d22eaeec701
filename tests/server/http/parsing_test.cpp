// The server's pure parts: query strings, instants, the stream's averaging, the answer cache.
#include <random>

#include <gtest/gtest.h>

#include "server/http/answer_cache.hpp"
#include "server/http/api_error.hpp"
#include "server/http/query_params.hpp"
#include "server/http/sample_decimator.hpp"
#include "server/http/time_text.hpp"

using namespace insoled;
using namespace insoled::server::http;

TEST(query_params, decodes_escapes_and_plus) {
  const query_params q("a=1&b=x%20y+z&c=&d");
  EXPECT_EQ(q.get("a"), "1");
  EXPECT_EQ(q.get("b"), "x y z");
  EXPECT_EQ(q.get("c"), "");
  EXPECT_EQ(q.get("d"), "");
  EXPECT_FALSE(q.get("e"));
}

TEST(query_params, refuses_malformed_escapes_repeats_and_unknown_names) {
  for (const char* bad : {"a=%", "a=%2", "a=%zz", "a=1&a=2"}) EXPECT_THROW(query_params{bad}, api_error) << bad;
  const query_params q("from=1&extra=2");
  try {
    q.allow_only({"from", "to"});
    FAIL();
  } catch (const api_error& e) {
    EXPECT_EQ(e.status, boost::beast::http::status::bad_request);
    EXPECT_NE(e.detail.find("extra"), std::string::npos);
  }
}

TEST(time_text, reads_iso_8601_with_offsets_and_dates_in_the_zone) {
  const auto utc = core::time_zone::utc();
  const core::time_zone plus1("Test/Plus1", 3600, {});
  EXPECT_EQ(parse_instant("1970-01-01T00:00:00Z", utc), 0.0);
  EXPECT_EQ(parse_instant("1970-01-01T01:00:00+01:00", utc), 0.0);
  EXPECT_EQ(parse_instant("1970-01-01T00:00-01:30", utc), 5400.0);
  EXPECT_DOUBLE_EQ(*parse_instant("1970-01-01T00:00:01.250Z", utc), 1.25);
  EXPECT_EQ(parse_instant("1970-01-02", plus1), 86400.0 - 3600);
  EXPECT_EQ(parse_instant("1970-01-02", plus1, true), 2 * 86400.0 - 3600);
  for (const char* bad : {"", "1970-01-01T00:00:00", "1970-13-01", "1970-01-01T24:00Z", "1970-01-01T00:60Z",
                          "1970-01-01T00:00:00+1:00", "1970-01-01T00:00:00Zjunk", "1970-01-01 00:00:00Z", "x"})
    EXPECT_FALSE(parse_instant(bad, utc)) << bad;
}

TEST(time_text, writes_local_time_with_its_offset) {
  const core::time_zone minus("Test/Minus", -3 * 3600 - 1800, {});
  EXPECT_EQ(iso_local(0, core::time_zone::utc()), "1970-01-01T00:00:00.000+00:00");
  EXPECT_EQ(iso_local(1.5, minus), "1969-12-31T20:30:01.500-03:30");
}

namespace {
core::pipeline_sample sample_at(double t_s, double force, core::state st = core::state::walking) {
  core::pipeline_sample s;
  s.sample.t_s = t_s;
  s.sample.st = st;
  s.sample.confidence = 0.75;
  s.walking_probability = force / 100;
  s.force_n.fill(force);
  s.factors.grf_n = 10 * force;
  s.factors.cop_x_m = force / 1000;
  return s;
}
}  // namespace

TEST(sample_decimator, averages_four_samples_into_one_at_25_hz) {
  sample_decimator d(25, 0.01);
  std::vector<stream_sample> out;
  for (int i = 0; i < 40; ++i)
    if (auto s = d.push(sample_at(1000 + i * 0.01 + 0.001, i))) out.push_back(*s);
  ASSERT_EQ(out.size(), 10u);
  EXPECT_EQ(out[0].samples, 4u);
  EXPECT_DOUBLE_EQ(out[0].force_n[3], 1.5);  // mean of 0, 1, 2, 3: not a pick
  EXPECT_DOUBLE_EQ(out[0].grf_n, 15);
  EXPECT_NEAR(out[0].t_s, 1000.04, 1e-9);
  EXPECT_NEAR(out[9].t_s, 1000.40, 1e-9);
  EXPECT_DOUBLE_EQ(out[1].force_n[0], 5.5);
}

TEST(sample_decimator, a_hole_closes_the_interval_with_what_it_had) {
  sample_decimator d(25, 0.01);
  EXPECT_FALSE(d.push(sample_at(1000.001, 2)));
  const auto s = d.push(sample_at(1000.501, 4));  // far beyond: the first interval is done
  ASSERT_TRUE(s);
  EXPECT_EQ(s->samples, 1u);
  EXPECT_DOUBLE_EQ(s->force_n[0], 2);
}

// Found by bench_ws_load: with the samples' phase in the second half of each 10 ms against the
// 40 ms grid, two samples of an interval counted as its last and the stream sent 50 messages a
// second, every other one a single sample with the time of the one before.
TEST(sample_decimator, one_message_per_interval_at_any_phase_and_with_jitter) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter_s(-0.002, 0.002);
  for (int phase_tenth_ms = 0; phase_tenth_ms < 100; ++phase_tenth_ms) {
    for (const bool jittered : {false, true}) {
      sample_decimator d(25, 0.01);
      std::vector<stream_sample> out;
      const int n = 1000;  // 10 s
      for (int i = 0; i < n; ++i) {
        const double t = 1.8e9 + i * 0.01 + phase_tenth_ms * 1e-4 + (jittered ? jitter_s(rng) : 0);
        if (auto s = d.push(sample_at(t, 1))) out.push_back(*s);
      }
      SCOPED_TRACE(testing::Message() << "phase " << phase_tenth_ms * 0.1 << " ms, jitter " << jittered);
      ASSERT_GE(out.size(), 248u);
      ASSERT_LE(out.size(), 251u);
      std::size_t averaged = 0;
      for (std::size_t k = 0; k < out.size(); ++k) {
        averaged += out[k].samples;
        if (k > 0) {
          ASSERT_NEAR(out[k].t_s - out[k - 1].t_s, 0.04, 1e-6) << "at message " << k;
        }
      }
      EXPECT_GE(averaged, static_cast<std::size_t>(n - 5));  // all but the open interval's
      if (!jittered) {
        for (std::size_t k = 1; k + 1 < out.size(); ++k) {
          ASSERT_EQ(out[k].samples, 4u) << "at message " << k;
        }
      }
    }
  }
}

TEST(answer_cache, reuses_an_answer_for_ttl_then_makes_it_again) {
  answer_cache c(1.0, 2);
  auto body = std::make_shared<const std::string>("x");
  c.put("k", body, 100.0);
  EXPECT_EQ(c.find("k", 100.5), body);
  EXPECT_EQ(c.find("k", 101.0), nullptr);  // as old as ttl: made again
  EXPECT_EQ(c.find("k", 99.0), nullptr);   // the clock went back
  EXPECT_EQ(c.find("other", 100.5), nullptr);
  c.put("a", body, 100.1);
  c.put("b", body, 100.2);  // over 2 entries: the oldest ("k") goes
  EXPECT_EQ(c.find("k", 100.5), nullptr);
  EXPECT_EQ(c.find("b", 100.5), body);
  answer_cache off(0, 2);
  off.put("k", body, 100.0);
  EXPECT_EQ(off.find("k", 100.0), nullptr);
}
