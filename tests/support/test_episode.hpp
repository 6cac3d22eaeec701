#pragma once
// An episode as the tests store, export and send it: classifier "ann", the rest as given. The
// default confidence is a binary fraction, so it survives every writer and reader exactly.

#include "core/daily/episode.hpp"

namespace insoled::test {

inline core::episode test_episode(core::state st, double start_t_s, double end_t_s, long steps = 0,
                                  double mean_confidence = 0.875, double gap_s = 0, bool cut_short = false) {
  return core::episode{.st = st,
                       .start_t_s = start_t_s,
                       .end_t_s = end_t_s,
                       .steps = steps,
                       .classifier = "ann",
                       .mean_confidence = mean_confidence,
                       .gap_s = gap_s,
                       .cut_short = cut_short};
}

}  // namespace insoled::test
