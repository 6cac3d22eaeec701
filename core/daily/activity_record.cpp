#include "core/daily/activity_record.hpp"

#include <utility>

#include "core/daily/day_summarizer.hpp"

namespace insoled::core {

void record_builder::take(const builder_step& s) {
  if (s.closed) record_.episodes.push_back(*s.closed);
  if (s.hole) record_.gaps.push_back(*s.hole);
}

activity_record record_builder::finish(const time_zone& tz, const summary_rules& rules) {
  take(builder_.finish());
  if (!record_.episodes.empty()) {
    const auto first = tz.local_date(record_.episodes.front().start_t_s);
    // The last episode ends at an instant that already belongs to the next day when it ends at
    // midnight exactly: summarize the day of its last covered instant.
    const auto last = tz.local_date(record_.episodes.back().end_t_s - 1e-6);
    record_.days = summarize_days(tz, first, last, record_.episodes, record_.gaps, rules);
  }
  return std::move(record_);
}

}  // namespace insoled::core
