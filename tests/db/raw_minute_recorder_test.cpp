// Raw samples through the storage thread: rows per UTC minute, batched with the episodes, and a
// bound on the raw minutes a failing database can make the writer hold.
#include "db/raw_minute_recorder.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "db/episode_store.hpp"
#include "tests/db/writer_test_support.hpp"
#include "tests/support/temp_dir.hpp"

using namespace insoled;
using test::fast_options;
using test::wait_for;

namespace {

const double m0 = std::floor(1'780'000'000.0 / 60) * 60;  // a minute boundary

core::adc_array counts(int i) {
  core::adc_array a;
  for (std::size_t k = 0; k < a.size(); ++k)
    a[k] = static_cast<std::uint16_t>((i * 7 + static_cast<int>(k) * 300) % 4096);
  return a;
}

}  // namespace

TEST(raw_minute_recorder, stores_one_row_per_utc_minute_and_every_sample_reads_back) {
  test::temp_dir dir;
  const auto path = dir.file("a.db");
  test::log_lines log;
  const double start = m0 + 42.003;  // 2.5 minutes from the middle of one
  const int n = 15000;
  {
    db::episode_writer w(path, fast_options(log));
    db::raw_minute_recorder r(w);
    for (int i = 0; i < n; ++i) r.push(start + i * 0.01, counts(i));
    r.push(start, counts(0));  // out of order: dropped
    r.finish();
    EXPECT_EQ(r.dropped_samples(), 1u);
    EXPECT_EQ(r.refused_rows(), 0u);
    ASSERT_TRUE(w.flush(10));
  }
  db::episode_store s(path);
  const auto rows = s.raw_minutes_between(0, std::int64_t{1} << 40);
  ASSERT_EQ(rows.size(), 4u);  // 18 s, 60 s, 60 s and 12 s
  EXPECT_EQ(rows[0].minute_t_s, static_cast<std::int64_t>(m0));
  EXPECT_EQ(rows[0].samples, 1800);
  EXPECT_EQ(rows[1].samples, 6000);
  EXPECT_EQ(rows[1].first_t_s, start + 1800 * 0.01);
  const auto back = s.raw_samples_between(0, 1e12);
  ASSERT_EQ(back.size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    ASSERT_EQ(back[static_cast<std::size_t>(i)].adc, counts(i)) << i;
    ASSERT_NEAR(back[static_cast<std::size_t>(i)].t_s, start + i * 0.01, 5.1e-4) << i;
  }
}

TEST(raw_minute_recorder, a_failing_database_holds_a_bounded_number_of_raw_minutes) {
  test::temp_dir dir;
  const auto path = dir.file("a.db");
  test::log_lines log;
  auto o = fast_options(log);
  o.max_pending_raw_minutes = 3;
  db::episode_writer w(path, o);
  ASSERT_TRUE(w.submit(db::store_item{core::gap{m0, m0 + 1}}));
  ASSERT_TRUE(w.flush(10));
  db::connection other(path);  // another process holding the write lock
  other.exec("BEGIN EXCLUSIVE");
  db::raw_minute_recorder r(w);
  for (int i = 0; i < 6 * 60 * 100; ++i) r.push(m0 + 60 + i * 0.01, counts(i));  // 6 minutes
  r.finish();
  EXPECT_EQ(r.refused_rows(), 3u);
  EXPECT_EQ(w.stats().raw_pending, 3u);
  // Episodes are not refused because of raw minutes.
  EXPECT_TRUE(w.submit(db::store_item{core::gap{m0 + 500, m0 + 501}}));
  ASSERT_TRUE(wait_for([&] { return w.stats().failures >= 1; }));
  other.exec("ROLLBACK");
  ASSERT_TRUE(w.flush(10));
  EXPECT_EQ(w.stats().raw_pending, 0u);
  db::episode_store s(path);
  EXPECT_EQ(s.raw_minutes_between(0, std::int64_t{1} << 40).size(), 3u);
  EXPECT_EQ(s.gaps_between(0, 1e12).size(), 2u);
}
