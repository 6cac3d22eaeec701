#include "db/learnt_state_store.hpp"

#include <gtest/gtest.h>

#include "db/connection.hpp"
#include "db/schema.hpp"
#include "tests/support/temp_dir.hpp"

using namespace insoled;

TEST(learnt_state_store, keeps_one_state_per_file_under_its_identity) {
  test::temp_dir dir;
  db::connection c(dir.file("db"));
  db::migrate(c);
  EXPECT_FALSE(db::load_learnt_state(c, "wearer a"));
  core::wearer_learnt l;
  l.off_feet.block_means_n = {70.5, 68.25, 71};
  l.swing_zero_n = core::force_array{0, 0.5, 1, 1.5, 2, 0, 0, 0, 0, 3};
  l.sensor_faults.fault[4] = core::sensor_fault::dead;
  l.sensor_faults.since_t_s[4] = 1797459000.25;
  l.sensor_faults.fault[7] = core::sensor_fault::erratic;
  l.sensor_faults.since_t_s[7] = 1797459100.5;
  l.sensor_faults.fault[0] = l.sensor_faults.fault[5] = core::sensor_fault::swapped;  // the last code
  l.sensor_faults.since_t_s[0] = l.sensor_faults.since_t_s[5] = 1797459200.75;
  db::save_learnt_state(c, "wearer a", l, 100);
  EXPECT_EQ(db::load_learnt_state(c, "wearer a"), l);
  EXPECT_FALSE(db::load_learnt_state(c, "wearer b"));  // another wearer or insole: afresh
  core::wearer_learnt none;
  db::save_learnt_state(c, "wearer b", none, 200);  // replaces the row
  EXPECT_FALSE(db::load_learnt_state(c, "wearer a"));
  EXPECT_EQ(db::load_learnt_state(c, "wearer b"), none);
}

TEST(learnt_state_store, a_damaged_row_is_not_restored) {
  test::temp_dir dir;
  db::connection c(dir.file("db"));
  db::migrate(c);
  c.exec(
      "INSERT INTO learnt_state (id, identity, saved_t_s, standing_block_means, swing_zero_n) "
      "VALUES (1, 'w', 0, x'0102030405', NULL)");  // 5 bytes: no doubles
  EXPECT_FALSE(db::load_learnt_state(c, "w"));
  c.exec("UPDATE learnt_state SET standing_block_means = x'', swing_zero_n = x'00000000000000000000000000000000'");
  EXPECT_FALSE(db::load_learnt_state(c, "w"));  // 2 zeros, not 10
  c.exec("UPDATE learnt_state SET swing_zero_n = NULL");
  EXPECT_TRUE(db::load_learnt_state(c, "w"));  // no sensor faults saved (a row of schema 7): all sound
  c.exec("UPDATE learnt_state SET sensor_faults = x'0102'");
  EXPECT_FALSE(db::load_learnt_state(c, "w"));  // not ten codes and ten times
  c.exec("UPDATE learnt_state SET sensor_faults = zeroblob(90)");
  EXPECT_TRUE(db::load_learnt_state(c, "w"));
  c.exec("UPDATE learnt_state SET sensor_faults = x'09' || zeroblob(89)");
  EXPECT_FALSE(db::load_learnt_state(c, "w"));  // code 9 is no fault
  c.exec("UPDATE learnt_state SET sensor_faults = x'06' || zeroblob(89)");
  EXPECT_FALSE(db::load_learnt_state(c, "w"));  // nor 6, one past core::last_sensor_fault (swapped)
}
