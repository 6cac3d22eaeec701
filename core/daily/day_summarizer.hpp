#pragma once
// Daily summaries from stored episodes and gaps, per local calendar day of a time zone.

#include <span>
#include <vector>

#include "core/daily/civil_date.hpp"
#include "core/daily/daily_summary.hpp"
#include "core/daily/episode.hpp"
#include "core/daily/time_zone.hpp"

namespace insoled::core {

// REQUIRES: episodes sorted by start_t_s and not overlapping; gaps sorted by start_t_s. They must
// hold everything that overlaps the day, and the episode ending at its start (for sit_to_stand).
// Gaps lying inside an episode are its holes; the others are ignored (they are not covered anyway).
daily_summary summarize_day(const time_zone& tz, civil_date day, std::span<const episode> episodes,
                            std::span<const gap> gaps, const summary_rules& rules = {});

// Every day from first to last, inclusive.
std::vector<daily_summary> summarize_days(const time_zone& tz, civil_date first, civil_date last,
                                          std::span<const episode> episodes, std::span<const gap> gaps,
                                          const summary_rules& rules = {});

}  // namespace insoled::core
