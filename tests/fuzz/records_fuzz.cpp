// libFuzzer target `records` (tests/fuzz/README.md): the items of a home's uplink batch as the
// hub's ingest reads them (server/records/record_json.hpp): JSON, then an episode, a gap or a daily
// summary, whichever byte 0 chooses. The transaction around them needs PostgreSQL and is tested
// in tests/server/hub; every field a peer sends goes through these three readers.
//
// Checked: a reader returns a record or throws record_error (one line naming the field); an
// accepted record keeps the store's contract (an episode ends no earlier than it starts, its gap
// is within it, its confidence in 0..1; a gap ends no earlier than it starts; a summary's date is
// a real date and its durations finite and non-negative); and it writes back (activity_json) to
// JSON that reads again to the same JSON: a retry of the same item stores the same row.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include <nlohmann/json.hpp>

#include "core/daily/civil_date.hpp"
#include "server/records/activity_json.hpp"
#include "server/records/record_json.hpp"
#include "tests/fuzz/fuzz_require.hpp"

using namespace insoled;
using fuzz::require;
using server::records::record_error;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const auto j = nlohmann::json::parse(data + 1, data + size, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return 0;
  try {
    switch (data[0] % 3) {
      case 0: {
        const auto e = server::records::episode_from_json(j);
        require(e.end_t_s >= e.start_t_s, "an episode ends no earlier than it starts");
        require(e.gap_s >= 0 && e.gap_s <= e.duration_s() + 1e-9, "its gap is within it");
        require(e.mean_confidence >= 0 && e.mean_confidence <= 1, "its confidence is 0..1");
        const auto written = server::records::episode_json(e);
        require(server::records::episode_json(server::records::episode_from_json(written)) == written,
                "an episode reads back as written");
        break;
      }
      case 1: {
        const auto g = server::records::gap_from_json(j);
        require(g.end_t_s >= g.start_t_s, "a gap ends no earlier than it starts");
        const auto written = server::records::gap_json(g);
        require(server::records::gap_json(server::records::gap_from_json(written)) == written,
                "a gap reads back as written");
        break;
      }
      default: {
        const auto d = server::records::summary_from_json(j);
        require(core::parse_civil_date(d.date).has_value(), "a summary's date is a real date");
        for (const double v : {d.coverage_s, d.walking_s, d.standing_s, d.off_feet_s})
          require(std::isfinite(v) && v >= 0, "durations finite and non-negative");
        const auto written = server::records::day_json(d);
        require(server::records::day_json(server::records::summary_from_json(written)) == written,
                "a summary reads back as written");
      }
    }
  } catch (const record_error& e) {
    require(std::string_view(e.what()).find('\n') == std::string_view::npos, "a record_error is one line");
  }
  return 0;
}
