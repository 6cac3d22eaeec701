// Reading recordings (target: >= 150 MB/s, so that a day of 600 MB reads in a few seconds) and
// writing them. Bytes processed are the bytes of CSV text.
#include <istream>
#include <ostream>

#include <benchmark/benchmark.h>

#include "bench/core/recording/recording_bench_data.hpp"
#include "core/recording/recording_reader.hpp"
#include "core/recording/recording_writer.hpp"

namespace {

using namespace insoled;

constexpr std::size_t bench_rows = 100000;

void read_all(benchmark::State& st, const std::string& text) {
  for (auto _ : st) {
    bench::memory_buffer buf(text);
    std::istream in(&buf);
    core::recording_reader reader(in, "bench.csv");
    core::recorded_sample s;
    std::size_t n = 0;
    while (reader.next(s)) ++n;
    if (reader.error() || n != bench_rows) st.SkipWithError("the recording did not read back");
    benchmark::DoNotOptimize(s);
  }
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * text.size()));
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations() * bench_rows));
}

void bm_read_recording_two_decimals(benchmark::State& st) {
  static const auto text = bench::to_text_two_decimals(bench::make_bench_recording(bench_rows, true));
  read_all(st, text);
}
BENCHMARK(bm_read_recording_two_decimals)->Unit(benchmark::kMillisecond);

void bm_read_recording_full_precision(benchmark::State& st) {
  static const auto text = bench::to_text(bench::make_bench_recording(bench_rows, false));
  read_all(st, text);
}
BENCHMARK(bm_read_recording_full_precision)->Unit(benchmark::kMillisecond);

void write_all(benchmark::State& st, const core::recording& rec) {
  std::size_t bytes = 0;
  for (auto _ : st) {
    bench::null_buffer buf;
    std::ostream out(&buf);
    core::recording_writer w(out);
    w.write_header(rec.header);
    for (const auto& s : rec.samples) w.write(s);
    w.flush();
    bytes = buf.bytes;
  }
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * bytes));
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations() * rec.samples.size()));
}

void bm_write_recording_two_decimals(benchmark::State& st) {
  static const auto rec = bench::make_bench_recording(bench_rows, true);
  write_all(st, rec);
}
BENCHMARK(bm_write_recording_two_decimals)->Unit(benchmark::kMillisecond);

void bm_write_recording_full_precision(benchmark::State& st) {
  static const auto rec = bench::make_bench_recording(bench_rows, false);
  write_all(st, rec);
}
BENCHMARK(bm_write_recording_full_precision)->Unit(benchmark::kMillisecond);

}  // namespace
