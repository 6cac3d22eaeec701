// libFuzzer target `recording` (tests/fuzz/README.md): bytes read as a recording (PROTOCOL.md
// section 5) by the streaming reader, sample by sample, as `summarize`, `train` and `import` do.
//
// Checked: the reader ends (at most one sample per row, every row a line of the input), and what
// it delivers keeps its contract: t_s finite, >= 0 and increasing; forces finite, 0..max_force_n;
// a header it accepted has fs_hz > 0 and a height, when given, within the geometry's range; an
// error names a line no further than the last one read.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "core/insole/sensor_layout.hpp"
#include "core/recording/recording.hpp"
#include "core/recording/recording_reader.hpp"
#include "tests/fuzz/fuzz_require.hpp"

using namespace insoled;
using fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  core::recording_reader reader(in, "fuzz.csv");
  if (reader.read_header()) {
    const auto& h = reader.header();
    require(std::isfinite(h.fs_hz) && h.fs_hz > 0, "an accepted fs_hz is a positive number");
    if (h.height_m)
      require(*h.height_m >= core::min_height_m && *h.height_m <= core::max_height_m, "height within the geometry");
  }
  core::recorded_sample s;
  double last_t_s = -1;
  std::uint64_t samples = 0;
  while (reader.next(s)) {
    require(++samples <= size, "at most one sample per byte of input");
    require(std::isfinite(s.t_s) && s.t_s >= 0 && s.t_s > last_t_s, "t_s finite, >= 0, increasing");
    last_t_s = s.t_s;
    for (const double f : s.force_n) require(std::isfinite(f) && f >= 0 && f <= core::max_force_n, "forces bounded");
  }
  if (const auto& e = reader.error()) require(e->line <= reader.line() + 1, "an error names a line that was read");
  return 0;
}
