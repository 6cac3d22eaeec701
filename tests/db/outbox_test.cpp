#include "db/outbox.hpp"

#include <gtest/gtest.h>

#include "db/episode_store.hpp"
#include "db/schema.hpp"
#include "db/summary_table.hpp"
#include "db/transaction.hpp"
#include "tests/support/temp_dir.hpp"

namespace insoled {
namespace {

core::episode ep(double start, double end) {
  core::episode e;
  e.st = core::state::walking;
  e.start_t_s = start;
  e.end_t_s = end;
  e.steps = 10;
  e.classifier = "ann";
  e.mean_confidence = 0.5;
  return e;
}

TEST(outbox, queues_nothing_while_the_uplink_is_off) {
  test::temp_dir dir;
  db::episode_store store(dir.file("db"));
  const std::vector<db::store_item> items = {ep(100, 110), core::gap{110, 120}};
  store.write(items);
  EXPECT_EQ(db::outbox_size(store.db()), 0);
}

TEST(outbox, turning_on_queues_the_stored_record_and_every_write_after_it) {
  test::temp_dir dir;
  db::episode_store store(dir.file("db"));
  std::vector<db::store_item> items = {ep(100, 110), core::gap{110, 120}};
  store.write(items);
  EXPECT_EQ(db::set_uplink(store.db(), true), 2);
  EXPECT_EQ(db::set_uplink(store.db(), true), 0);  // already on
  items = {ep(200, 230)};
  store.write(items);
  const auto days = store.recompute_summaries(core::time_zone::utc(), {1970, 1, 1}, {1970, 1, 1});
  ASSERT_EQ(days.size(), 1u);
  auto out = db::read_outbox(store.db(), 100);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(std::get<core::episode>(out[0].item).start_t_s, 100);
  EXPECT_EQ(std::get<core::gap>(out[1].item).end_t_s, 120);
  EXPECT_EQ(std::get<core::episode>(out[2].item).end_t_s, 230);
  EXPECT_EQ(std::get<core::daily_summary>(out[3].item).date, "1970-01-01");
  EXPECT_EQ(db::read_outbox(store.db(), 2).size(), 2u);

  // The summary written again while its row waits: the row's version moves on, so deleting the
  // version that was sent keeps it queued.
  store.recompute_summaries(core::time_zone::utc(), {1970, 1, 1}, {1970, 1, 1});
  EXPECT_EQ(db::outbox_size(store.db()), 4);
  std::vector<std::pair<std::int64_t, std::int64_t>> sent;
  for (const auto& e : out) sent.emplace_back(e.id, e.version);
  EXPECT_EQ(db::remove_outbox(store.db(), sent), 3);
  out = db::read_outbox(store.db(), 100);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<core::daily_summary>(out[0].item));
  EXPECT_EQ(db::remove_outbox(store.db(), {{out[0].id, out[0].version}}), 1);
  EXPECT_EQ(db::outbox_size(store.db()), 0);

  db::set_uplink(store.db(), false);
  items = {ep(300, 330)};
  store.write(items);
  EXPECT_EQ(db::outbox_size(store.db()), 0);
}

TEST(outbox, a_write_rolled_back_leaves_no_row_and_a_vanished_record_reads_as_nothing) {
  test::temp_dir dir;
  db::episode_store store(dir.file("db"));
  db::set_uplink(store.db(), true);
  {
    db::transaction tx(store.db());
    store.db().exec("INSERT INTO gaps (start_t_s, end_t_s) VALUES (5, 6)");
  }  // rolled back
  EXPECT_EQ(db::outbox_size(store.db()), 0);
  store.db().exec("INSERT INTO gaps (start_t_s, end_t_s) VALUES (7, 8)");
  store.db().exec("DELETE FROM gaps");
  const auto out = db::read_outbox(store.db(), 10);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(out[0].item));
}

TEST(outbox, version_6_adds_the_outbox_to_a_version_5_file) {
  test::temp_dir dir;
  db::connection c(dir.file("db"));
  db::migrate(c, 5);
  c.exec("INSERT INTO gaps (start_t_s, end_t_s) VALUES (1, 2)");
  db::migrate(c, 6);
  EXPECT_EQ(c.user_version(), 6);
  EXPECT_EQ(db::set_uplink(c, true), 1);
}

}  // namespace
}  // namespace insoled
