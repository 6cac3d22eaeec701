// `insoled run` stopped and started again keeps what its pipeline learnt about the wearer and the
// insole (the standing load of the off-feet rule, the swing zeros), read back
// through the database; a configuration of another wearer starts afresh.
#include <chrono>
#include <cstring>
#include <signal.h>

#include <gtest/gtest.h>

#include "core/recording/recording_writer.hpp"
#include "core/sim/sim_trial.hpp"
#include "db/connection.hpp"
#include "db/statement.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/resting_recording.hpp"
#include "tests/support/temp_dir.hpp"

using namespace insoled;
using namespace std::chrono_literals;

namespace {

// A simulated walk of 15 m with turns, read by an insole with a preload of 1 N on every sensor, of
// a wearer of 1.70 m (a replay takes its wearer from the header).
void write_walk(const std::string& path) {
  const auto cohort = core::make_cohort(core::sim_group::healthy, 1, 5);
  core::trial_params p;
  p.distance_m = 15;
  p.turn_every_m = 5;
  auto rec = core::simulate_trial(cohort.front(), 1, 5, core::clean_insole(), p);
  for (auto& s : rec.samples)
    for (auto& f : s.force_n) f += 1.0;
  rec.header.has_state_column = false;
  rec.header.height_m = 1.70;
  core::write_recording(path, rec);
}

std::string replay_to_end(const std::string& rec, const std::string& db_path) {
  test::child_process daemon(
      test::insoled_argv({"run", "--set", "http.port=0", "--set", "source.kind=replay", "--set", "source.path=" + rec,
                          "--set", "source.replay_speed=200", "--set", "storage.database=" + db_path}));
  EXPECT_TRUE(daemon.wait_for_stderr("link: finished", 60s)) << daemon.err();
  daemon.signal(SIGINT);
  EXPECT_EQ(daemon.wait(20s), 0) << daemon.err();
  return daemon.err();
}

struct stored_state {
  std::string identity;
  std::vector<std::byte> block_means, swing_zeros;
  bool has_zeros = false;
};

stored_state read_state(const std::string& db_path) {
  db::connection c(db_path);
  db::statement st(c, "SELECT identity, standing_block_means, swing_zero_n FROM learnt_state");
  stored_state out;
  if (!st.step()) return out;
  out.identity = st.column_text(0);
  out.block_means = st.column_blob(1);
  out.has_zeros = !st.column_is_null(2);
  if (out.has_zeros) out.swing_zeros = st.column_blob(2);
  return out;
}

std::vector<double> doubles(const std::vector<std::byte>& b) {
  std::vector<double> v(b.size() / sizeof(double));
  std::memcpy(v.data(), b.data(), v.size() * sizeof(double));
  return v;
}

}  // namespace

TEST(learnt_state, a_restarted_daemon_keeps_the_standing_load_and_the_swing_zeros) {
  test::temp_dir dir;
  const auto db_path = dir.file("insoled.db");
  const auto rec = dir.file("insole.csv");
  write_walk(rec);
  const auto first_log = replay_to_end(rec, db_path);
  EXPECT_NE(first_log.find("no learnt state for this wearer and insole"), std::string::npos) << first_log;
  const auto first = read_state(db_path);
  const auto means = doubles(first.block_means);
  ASSERT_GE(means.size(), 10u) << "seconds on the feet learnt from the walk";
  for (double m : means) EXPECT_GT(m, 20.0);
  ASSERT_TRUE(first.has_zeros);
  const auto zeros = doubles(first.swing_zeros);
  ASSERT_EQ(zeros.size(), 10u);
  for (double z : zeros) EXPECT_NEAR(z, 1.0, 0.3) << "the 1 N preload, learnt in the swings";

  // Restarted on the same wearer and insole, with nothing to learn from: the state is restored
  // (the log says so) and saved again as it was.
  test::write_resting_recording(rec);
  const auto second_log = replay_to_end(rec, db_path);
  EXPECT_NE(second_log.find("learnt state restored from " + db_path + " (" + std::to_string(means.size()) +
                            " s on the feet, swing zeros)"),
            std::string::npos)
      << second_log;
  const auto second = read_state(db_path);
  EXPECT_EQ(second.identity, first.identity);
  EXPECT_EQ(second.block_means, first.block_means);
  EXPECT_EQ(second.swing_zeros, first.swing_zeros);

  // Another wearer (another height) starts afresh and replaces the row.
  test::write_resting_recording(rec, 300, 1.85);
  const auto third_log = replay_to_end(rec, db_path);
  EXPECT_NE(third_log.find("no learnt state for this wearer and insole"), std::string::npos) << third_log;
  const auto third = read_state(db_path);
  EXPECT_NE(third.identity, first.identity);
  EXPECT_TRUE(third.block_means.empty());
  for (double z : doubles(third.swing_zeros)) EXPECT_EQ(z, 0.0);
}
