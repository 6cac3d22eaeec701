#include "bench/core/recording/recording_bench_data.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <random>
#include <sstream>

#include "core/recording/recording_writer.hpp"

namespace insoled::bench {

core::recording make_bench_recording(std::size_t rows, bool two_decimals) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.8);
  core::recording rec;
  rec.header.subject = "bench";
  rec.header.group = "healthy";
  rec.header.height_m = 1.75;
  rec.samples.reserve(rows);
  for (std::size_t i = 0; i < rows; ++i) {
    core::recorded_sample s;
    s.t_s = static_cast<double>(i) / 100;  // as a writer of 0.01 s steps computes it
    const double phase = 2 * 3.141592653589793 * static_cast<double>(i) / 110;
    for (std::size_t k = 0; k < core::sensor_count; ++k) {
      const double side = k < core::sensors_per_foot ? 0 : 3.141592653589793;
      double f = 8.0 * (1 + static_cast<double>(k % 5)) * std::max(0.0, std::sin(phase + side)) + noise(rng);
      f = std::max(0.0, f);
      s.force_n[k] = two_decimals ? std::round(f * 100) / 100 : f;
    }
    if ((i / 1000) % 3 != 2) s.reference = static_cast<core::state>((i / 1000) % 2);
    rec.samples.push_back(s);
  }
  return rec;
}

std::string to_text(const core::recording& rec) {
  std::ostringstream out;
  core::recording_writer w(out);
  w.write_header(rec.header);
  for (const auto& s : rec.samples) w.write(s);
  w.flush();
  return out.str();
}

std::string to_text_two_decimals(const core::recording& rec) {
  std::string text = to_text(core::recording{rec.name, rec.header, {}});
  char row[512];
  for (const auto& s : rec.samples) {
    char* p = std::to_chars(row, row + 32, s.t_s, std::chars_format::fixed, 2).ptr;
    for (const double f : s.force_n) {
      *p++ = ',';
      p = std::to_chars(p, p + 32, f, std::chars_format::fixed, 2).ptr;
    }
    *p++ = ',';
    if (s.reference) *p++ = static_cast<char>('0' + static_cast<int>(*s.reference));
    *p++ = '\n';
    text.append(row, p);
  }
  return text;
}

}  // namespace insoled::bench
