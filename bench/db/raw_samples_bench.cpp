// Raw samples (storage.raw_samples): the real-time cost per sample of encoding them
// (db/raw_minute_codec.hpp, db/raw_minute_recorder.hpp) and what a day of them costs in the
// database. The counts are the built-in simulator's (a day at home, the daemon's clean insole).
// Results in BENCHMARKS.md.
#include <cmath>
#include <filesystem>
#include <unistd.h>

#include <benchmark/benchmark.h>

#include "core/sim/sim_day.hpp"
#include "core/sim/simulator.hpp"
#include "db/episode_store.hpp"
#include "db/raw_minute_recorder.hpp"

namespace {

using namespace insoled;

constexpr double day_t0_s = 1'780'012'800.0;  // a UTC midnight (2026-05-29)

// `samples` of the simulated day's counts, from its start.
std::vector<core::adc_array> simulated_counts(long samples, std::uint64_t seed = 2) {
  core::seeded_rng rng(1);
  const auto w = core::make_wearer(core::sim_group::healthy, "B01", rng);
  core::simulator sim(w, core::make_day_source(w), core::clean_insole(), seed, 100,
                      static_cast<std::uint64_t>(samples));
  std::vector<core::adc_array> out;
  out.reserve(static_cast<std::size_t>(samples));
  while (!sim.done()) out.push_back(sim.next().adc);
  return out;
}

std::string temp_db(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string(name) + "-" + std::to_string(::getpid()) + ".db"))
      .string();
}

void remove_db(const std::string& path) {
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
}

// One sample into the encoder, a row finished every 6000 samples (a minute): the work the
// daemon's real-time thread does per sample with raw samples on, apart from the hand-over.
void bm_raw_encode_sample(benchmark::State& st) {
  static const auto counts = simulated_counts(360'000);  // an hour
  db::raw_minute_encoder e;
  std::size_t i = 0, bytes = 0, rows = 0;
  for (auto _ : st) {
    e.push(day_t0_s + static_cast<double>(i) * 0.01, counts[i % counts.size()]);
    if (++i % 6000 == 0) {
      bytes += e.finish().size();
      ++rows;
    }
  }
  st.counters["bytes_per_sample"] = rows ? static_cast<double>(bytes) / static_cast<double>(rows * 6000) : 0;
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(bm_raw_encode_sample);

// The recorder on the real-time thread, handing rows to a real storage thread and file.
void bm_raw_recorder_sample(benchmark::State& st) {
  static const auto counts = simulated_counts(360'000);
  const auto path = temp_db("insoled-bench-raw-recorder");
  remove_db(path);
  {
    db::writer_options o;
    o.store.synchronous_full = true;
    db::episode_writer w(path, o);
    db::raw_minute_recorder r(w);
    std::size_t i = 0;
    for (auto _ : st) {
      r.push(day_t0_s + static_cast<double>(i) * 0.01, counts[i % counts.size()]);
      ++i;
    }
    r.finish();
    w.flush(60);
    st.counters["refused_rows"] = static_cast<double>(r.refused_rows());
  }
  remove_db(path);
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(bm_raw_recorder_sample);

// A whole simulated day of raw samples (8.64 million, 1440 rows) written as the storage thread
// writes them (a row per batch), and the size of the database file it makes (WAL folded in).
void bm_raw_day_db_size(benchmark::State& st) {
  const auto counts = simulated_counts(8'640'000);
  std::vector<db::raw_minute> rows;
  db::raw_minute_encoder e;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    e.push(day_t0_s + static_cast<double>(i) * 0.01, counts[i]);
    if ((i + 1) % 6000 == 0) {
      const auto first_t_s = e.first_t_s();
      const auto n = static_cast<std::int32_t>(e.samples());
      rows.push_back({static_cast<std::int64_t>(std::floor(first_t_s / 60)) * 60, first_t_s, n, e.finish()});
    }
  }
  const auto path = temp_db("insoled-bench-raw-day");
  double file_bytes = 0, blob_bytes = 0;
  for (const auto& r : rows) blob_bytes += static_cast<double>(r.data.size());
  for (auto _ : st) {
    remove_db(path);
    {
      db::episode_store store(path);
      const auto empty = static_cast<double>(std::filesystem::file_size(path));
      for (const auto& r : rows) store.write(std::vector<db::store_item>{r});
      store.db().exec("PRAGMA wal_checkpoint(TRUNCATE)");
      file_bytes = static_cast<double>(std::filesystem::file_size(path)) - empty;
    }
  }
  remove_db(path);
  st.counters["db_bytes_per_day"] = file_bytes;
  st.counters["blob_bytes_per_day"] = blob_bytes;
  st.counters["bytes_per_sample"] = file_bytes / static_cast<double>(counts.size());
  st.counters["rows"] = static_cast<double>(rows.size());
}
BENCHMARK(bm_raw_day_db_size)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
