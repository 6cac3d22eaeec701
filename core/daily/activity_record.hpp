#pragma once
// A whole stream's record in memory: the episodes, gaps and daily summaries of a run of classified
// samples. `insoled summarize` uses it over a recording; the daemon uses the same episode builder
// through db::episode_recorder and keeps the record in the database instead.

#include <string>
#include <vector>

#include "core/classify/classified_sample.hpp"
#include "core/daily/daily_summary.hpp"
#include "core/daily/episode_builder.hpp"
#include "core/daily/time_zone.hpp"

namespace insoled::core {

struct activity_record {
  std::vector<episode> episodes;    // sorted, back to back or separated by gaps
  std::vector<gap> gaps;            // sorted; those inside an episode are its holes
  std::vector<daily_summary> days;  // every local day from the first episode's to the last's
};

class record_builder {
 public:
  explicit record_builder(episode_rules rules = {}, std::string classifier = {})
      : builder_(rules, std::move(classifier)) {}

  // REQUIRES: samples in time order (see episode_builder::push).
  void push(const classified_sample& s) { take(builder_.push(s)); }
  // Ends the stream and summarizes the days it touched in `tz`. Call once.
  activity_record finish(const time_zone& tz, const summary_rules& rules = {});

 private:
  void take(const builder_step& s);

  episode_builder builder_;
  activity_record record_;
};

}  // namespace insoled::core
