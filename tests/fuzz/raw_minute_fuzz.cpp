// libFuzzer target `raw_minute` (tests/fuzz/README.md): bytes decoded as a raw-minute row
// (db/raw_minute_codec.hpp, format 1), as the store decodes what is in raw_minutes.data.
//
// Checked: the decoder refuses the bytes or returns samples with counts within 12 bits and finite
// times; and a row it accepted, encoded again, decodes to the same counts with every time within
// the codec's promise (max_time_error_us, plus 1 us of rounding).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "db/raw_minute_codec.hpp"
#include "tests/fuzz/fuzz_require.hpp"

using namespace insoled;
using fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto samples = db::decode_raw_minute(std::as_bytes(std::span(data, size)));
  if (!samples) return 0;
  require(!samples->empty(), "an accepted row has samples");
  for (const auto& s : *samples) {
    require(std::isfinite(s.t_s), "times are finite");
    for (const auto count : s.adc) require(count <= 4095, "counts within 12 bits");
  }
  // Re-encoding needs what the encoder requires: increasing times, a few microseconds to 2000 s
  // apart.
  for (std::size_t i = 1; i < samples->size(); ++i) {
    const double step_s = (*samples)[i].t_s - (*samples)[i - 1].t_s;
    if (!(step_s > 2e-6 && step_s < 2000)) return 0;
  }
  if (std::abs(samples->front().t_s) > 1e10 || std::abs(samples->back().t_s) > 1e10) return 0;
  db::raw_minute_encoder enc;
  for (const auto& s : *samples) enc.push(s.t_s, s.adc);
  const auto bytes = enc.finish();
  const auto again = db::decode_raw_minute(bytes);
  require(again && again->size() == samples->size(), "a re-encoded row decodes");
  for (std::size_t i = 0; i < samples->size(); ++i) {
    require((*again)[i].adc == (*samples)[i].adc, "counts survive a round trip");
    require(std::abs((*again)[i].t_s - (*samples)[i].t_s) <= (db::max_time_error_us + 1) * 1e-6 + 1e-9,
            "times survive a round trip within max_time_error_us");
  }
  return 0;
}
