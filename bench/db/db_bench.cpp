// Issue 6's storage numbers: a day of samples into episodes and summaries, a year of summaries
// read back, and what a day of episodes costs on disk. Results in BENCHMARKS.md.
#include <filesystem>
#include <unistd.h>

#include <benchmark/benchmark.h>

#include "bench/core/sim/simulated_day.hpp"
#include "core/daily/activity_record.hpp"
#include "db/episode_store.hpp"
#include "db/summary_table.hpp"
#include "db/time_zone_file.hpp"
#include "db/transaction.hpp"

namespace {

using namespace insoled;

const core::civil_date bench_day{2026, 3, 29};  // Berlin's 23-hour day

core::activity_record ingest_day(const core::time_zone& tz) {
  bench::simulated_day day(tz.day_start_t_s(bench_day));
  core::record_builder b({}, "ann");
  for (long i = 0; i < bench::simulated_day::samples_per_day; ++i) b.push(day.next());
  return b.finish(tz);
}

std::string temp_file(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string(name) + "-" + std::to_string(::getpid()) + ".db"))
      .string();
}

void remove_db(const std::string& path) {
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
}

// 8.64 million classified samples (generated on the fly, included in the time) through the
// episode builder, then the daily summaries of the days they touch (core::record_builder).
void bm_ingest_day(benchmark::State& st) {
  const auto tz = db::load_time_zone("Europe/Berlin");
  std::size_t episodes = 0, gaps = 0;
  for (auto _ : st) {
    auto day = ingest_day(tz);
    benchmark::DoNotOptimize(day.days);
    episodes = day.episodes.size();
    gaps = day.gaps.size();
  }
  st.counters["episodes"] = static_cast<double>(episodes);
  st.counters["gaps"] = static_cast<double>(gaps);
  st.SetItemsProcessed(st.iterations() * bench::simulated_day::samples_per_day);
}
BENCHMARK(bm_ingest_day)->Unit(benchmark::kMillisecond)->Iterations(3);

// A year (365 rows) of stored summaries read back through the store.
void bm_read_year_of_summaries(benchmark::State& st) {
  const auto path = temp_file("insoled-bench-year");
  remove_db(path);
  {
    db::episode_store store(path);
    std::vector<core::daily_summary> year;
    core::civil_date d{2026, 1, 1};
    for (int i = 0; i < 365; ++i, d = core::next_day(d)) {
      core::daily_summary s;
      s.date = core::to_string(d);
      s.tz = "Europe/Berlin";
      s.walking_s = 3600 + i;
      s.walking_min_by_hour[10] = 30;
      year.push_back(s);
    }
    db::transaction tx(store.db());
    db::put_summaries(store.db(), year);
    tx.commit();
  }
  db::store_options ro;
  ro.read_only = true;
  db::episode_store store(path, ro);
  for (auto _ : st) {
    auto year = store.summaries_between({2026, 1, 1}, {2026, 12, 31});
    if (year.size() != 365) st.SkipWithError("expected 365 days");
    benchmark::DoNotOptimize(year);
  }
  remove_db(path);
}
BENCHMARK(bm_read_year_of_summaries)->Unit(benchmark::kMicrosecond);

// The database file that one simulated day of episodes, gaps and summaries makes (WAL folded in).
void bm_day_of_episodes_db_size(benchmark::State& st) {
  const auto tz = db::load_time_zone("Europe/Berlin");
  const auto day = ingest_day(tz);
  std::vector<db::store_item> items;
  for (const auto& e : day.episodes) items.emplace_back(e);
  for (const auto& g : day.gaps) items.emplace_back(g);
  const auto path = temp_file("insoled-bench-day");
  double bytes = 0;
  for (auto _ : st) {
    remove_db(path);
    {
      db::episode_store store(path);
      store.write(items);
      store.recompute_summaries(tz, bench_day, core::next_day(bench_day));
      store.db().exec("PRAGMA wal_checkpoint(TRUNCATE)");
    }
    bytes = static_cast<double>(std::filesystem::file_size(path));
  }
  remove_db(path);
  st.counters["db_bytes"] = bytes;
  st.counters["episodes"] = static_cast<double>(day.episodes.size());
  st.counters["bytes_per_episode"] = bytes / static_cast<double>(day.episodes.size());
}
BENCHMARK(bm_day_of_episodes_db_size)->Unit(benchmark::kMillisecond)->Iterations(1);

// A busy day: 4000 episodes (a change every 22 s around the clock) and 400 gaps, written as the
// storage thread would, in batches of 20.
void bm_busy_day_db_size(benchmark::State& st) {
  const auto path = temp_file("insoled-bench-busy");
  double bytes = 0;
  for (auto _ : st) {
    remove_db(path);
    {
      db::episode_store store(path);
      std::vector<db::store_item> batch;
      const double t0 = 1'780'000'000.0;
      for (int i = 0; i < 4000; ++i) {
        core::episode e;
        e.st = static_cast<core::state>(i % 3);
        e.start_t_s = t0 + i * 21.6;
        e.end_t_s = e.start_t_s + 21.6;
        e.steps = e.st == core::state::walking ? 37 : 0;
        e.classifier = "ann";
        e.mean_confidence = 0.93;
        batch.emplace_back(e);
        if (i % 10 == 0) batch.emplace_back(core::gap{e.start_t_s + 1, e.start_t_s + 1.5});
        if (batch.size() >= 20) {
          store.write(batch);
          batch.clear();
        }
      }
      store.write(batch);
      store.db().exec("PRAGMA wal_checkpoint(TRUNCATE)");
    }
    bytes = static_cast<double>(std::filesystem::file_size(path));
  }
  remove_db(path);
  st.counters["db_bytes"] = bytes;
  st.counters["bytes_per_episode"] = bytes / 4000;
}
BENCHMARK(bm_busy_day_db_size)->Unit(benchmark::kMillisecond)->Iterations(1);

// One sample through the builder: the cost on the daemon's real-time path.
void bm_builder_push(benchmark::State& st) {
  bench::simulated_day day(1'780'000'000.0);
  core::episode_builder b({}, "ann");
  std::size_t closed = 0;
  for (auto _ : st) {
    auto s = b.push(day.next());
    closed += s.closed ? 1 : 0;
    benchmark::DoNotOptimize(s);
  }
  st.counters["closed"] = static_cast<double>(closed);
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(bm_builder_push);

}  // namespace
